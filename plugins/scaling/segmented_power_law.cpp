#include "segmented_power_law.hpp"

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>
#include <utility>

#include "ejecta/sdk/declarations.hpp"
#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/format.hpp"
#include "ejecta/sdk/units.hpp"

namespace ejecta::plugins::scaling {
namespace {

constexpr const char* kLabel = "size-distribution.segmented-power-law";
// Arrays longer than this are split over OpenMP threads.
constexpr std::ptrdiff_t kParallelFrom = 16384;

[[noreturn]] void fail(const std::string& what) { throw sdk::InputError(std::string(kLabel) + ": " + what); }

std::string list_text(const std::vector<double>& v, double scale = 1.0, const char* unit = "") {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + sdk::format_number(v[i] * scale) + unit;
  return s + "]";
}

// integral from lo to hi of u^(e - 1) du for e = 3 - a: the mass integral of one segment (C7 generalised). e = 0 is
// the logarithm (an index of exactly 4); expm1 keeps e near 0 accurate; lo = 0 needs e > 0 (the
// r_min -> 0 limit); hi = inf needs e < 0 and gives lo^e / -e.
double segment_integral(double lo, double hi, double e) {
  if (e == 0.0) return std::log(hi / lo);
  if (lo == 0.0) return std::pow(hi, e) / e;
  return std::pow(lo, e) * std::expm1(e * std::log(hi / lo)) / e;
}

// The segment holding r: the last one starting at or below it (a handful of segments: a scan).
template <class Segment>
inline std::size_t find_segment(const Segment* seg, std::size_t count, double r) {
  std::size_t j = 0;
  while (j + 1 < count && seg[j + 1].start <= r) ++j;
  return j;
}

void check_lengths(std::size_t in, std::size_t out, const char* call) {
  if (in != out)
    throw sdk::RuntimeError(std::string(kLabel) + ": " + call + "() needs spans of equal length");
}

// As the scenario gives them: indices and breaks unset mean the preset's.
struct SegmentedParameters {
  std::string preset = "none";
  std::optional<std::vector<double>> indices, breaks;
  double r_min = 1000.0;
};

const sdk::Declarations<SegmentedParameters>& declarations() {
  static const sdk::Declarations<SegmentedParameters> d = [] {
    using P = SegmentedParameters;
    sdk::Declarations<P> d;
    d.choice("preset", &P::preset, {"none", "isd"},
             "isd: the Iapetus Scaled Distribution of Charnoz et al. (2009), the seed's C1: differential "
             "indices 2.5, 3.5, 4.5 with breaks at 7.5 km and 100 km; none: give indices (and breaks). "
             "indices or breaks given override the preset's");
    d.real_list("indices", &P::indices, sdk::dim::none,
                "The differential indices q_i of dN/dr ~ r^-q_i, from the smallest radii up, one more "
                "than the breaks; the cumulative N(r) ~ r^-(q_i - 1) on each segment, continuous at the "
                "breaks (the seed's C2). Each > 1; the last > 4 (else the total mass diverges); with "
                "r_min = 0 the first < 4. Default: the preset's")
        .min(1.0, true)
        .finite();
    d.real_list("breaks", &P::breaks, sdk::dim::length,
                "The radii where the index changes, increasing, all above r_min; default: the preset's "
                "(none without a preset: a single power law)")
        .positive()
        .finite();
    d.real("r_min", &P::r_min, sdk::dim::length,
           "The smallest radius: N(r) = 1 below it (C3). 0 is the seed's r_min -> 0 limit, which "
           "defines the mass distribution only (C9): numbers, samples and <r^3> then refuse")
        .min(0.0)
        .finite();
    return d;
  }();
  return d;
}

SegmentedPowerLawOptions options_from(const sdk::Parameters& p) {
  const SegmentedParameters given = declarations().read(p);
  SegmentedPowerLawOptions o;
  const bool isd = given.preset == "isd";
  if (isd) o = SegmentedPowerLaw::isd();
  if (given.indices) o.indices = *given.indices;
  else if (!isd)
    fail("no preset chosen and 'indices' missing (give the differential indices q_i of dN/dr ~ r^-q_i, "
         "e.g. indices: [2.5, 3.5, 4.5] with breaks: [7.5 km, 100 km], or choose preset: isd)");
  if (given.breaks) o.breaks = *given.breaks;
  o.r_min = given.r_min;
  return o;
}

}  // namespace

SegmentedPowerLawOptions SegmentedPowerLaw::isd(double r_min) {
  return {{2.5, 3.5, 4.5}, {7.5e3, 100e3}, r_min};  // C1
}

sdk::ParameterSchema SegmentedPowerLaw::schema() { return declarations().schema(); }

SegmentedPowerLaw::SegmentedPowerLaw(const sdk::Parameters& parameters) : SegmentedPowerLaw(options_from(parameters)) {}

SegmentedPowerLaw::SegmentedPowerLaw(SegmentedPowerLawOptions options) : options_(std::move(options)) {
  const std::vector<double>& q = options_.indices;
  const std::vector<double>& br = options_.breaks;
  const double r_min = options_.r_min;
  if (q.empty()) fail("indices: at least one index is needed");
  if (br.size() + 1 != q.size())
    fail("indices " + list_text(q) + " and breaks " + list_text(br, 1e-3, " km") +
         ": there must be one more index than breaks, got " + std::to_string(q.size()) + " indices and " +
         std::to_string(br.size()) + " breaks");
  // Each index > 1, each break > 0 and r_min >= 0, all finite, are declared ranges; these checks
  // relate the values to one another.
  for (std::size_t i = 1; i < br.size(); ++i)
    if (!(br[i] > br[i - 1])) fail("breaks must increase, got " + list_text(br, 1e-3, " km"));
  if (!br.empty() && !(r_min < br.front()))
    fail("r_min must be below the first break " + sdk::format_number(br.front()) + " m, got " + sdk::format_number(r_min) + " m");
  if (!(q.back() > 4.0))
    fail("indices: the last index must be > 4, got " + sdk::format_number(q.back()) +
         ": with dN/dr ~ r^-q, q <= 4, the total mass diverges (the mass distribution is undefined)");
  if (r_min == 0.0 && !(q.front() < 4.0))
    fail("r_min = 0 (the r_min -> 0 limit) needs a first index < 4, got " + sdk::format_number(q.front()) +
         ": the mass in small bodies diverges");

  // C2, C3: N = n_start (r / start)^-a on each segment, n_start = 1 at r_min, continuous at the
  // breaks (the scale-free form of c_{i+1} = c_i r_i^(a_{i+1} - a_i); it needs no km).
  r_ref_ = br.empty() ? r_min : br.front();
  const std::size_t n = q.size();
  segments_.resize(n);
  double n_start = 1.0, k = 1.0, mass = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    Segment& s = segments_[i];
    s.a = q[i] - 1.0;
    s.start = i == 0 ? r_min : br[i - 1];
    s.inv_a = -1.0 / s.a;
    if (i > 0) {
      n_start *= std::pow(br[i - 1] / segments_[i - 1].start, -segments_[i - 1].a);
      k *= std::pow(br[i - 1] / r_ref_, s.a - segments_[i - 1].a);  // c_{i+1} = c_i r_i^(a_{i+1} - a_i)
    }
    s.n_start = r_min > 0.0 ? n_start : 0.0;
    s.k = k;
    s.lo = s.start / r_ref_;
    if (i > 0) {
      const Segment& p = segments_[i - 1];
      mass += p.a * p.k * segment_integral(p.lo, s.lo, 3.0 - p.a);  // C7, one branch each
    }
    s.mass_start = mass;
  }
  const Segment& last = segments_.back();
  const double inf = std::numeric_limits<double>::infinity();
  mass_total_ = last.mass_start + last.a * last.k * segment_integral(last.lo, inf, 3.0 - last.a);  // C8
}

void SegmentedPowerLaw::require_numbers(const char* what) const {
  if (options_.r_min == 0.0)
    fail(std::string(what) + " is undefined with r_min = 0 (the r_min -> 0 limit defines the mass "
                             "distribution only): give r_min > 0");
}

double SegmentedPowerLaw::mass_below_scaled(std::size_t i, double u) const {
  const Segment& s = segments_[i];
  return s.mass_start + s.a * s.k * segment_integral(s.lo, u, 3.0 - s.a);
}

double SegmentedPowerLaw::fraction_larger(double radius) const {
  double f = 0.0;
  fraction_larger({&radius, 1}, {&f, 1});
  return f;
}

double SegmentedPowerLaw::mass_fraction_smaller(double radius) const {
  double f = 0.0;
  mass_fraction_smaller({&radius, 1}, {&f, 1});
  return f;
}

double SegmentedPowerLaw::sample(double uniform) const {
  double r = 0.0;
  sample({&uniform, 1}, {&r, 1});
  return r;
}

void SegmentedPowerLaw::fraction_larger(std::span<const double> radius, std::span<double> fraction) const {
  check_lengths(radius.size(), fraction.size(), "fraction_larger");
  require_numbers("N(r), the fraction of bodies larger than r,");
  const auto n = static_cast<std::ptrdiff_t>(radius.size());
  for (std::ptrdiff_t i = 0; i < n; ++i)
    if (std::isnan(radius[i])) fail("fraction_larger: radius " + std::to_string(i) + " is NaN");
  const Segment* seg = segments_.data();
  const std::size_t count = segments_.size();
  const double r_min = options_.r_min;
#pragma omp parallel for schedule(static) if (n > kParallelFrom)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    const double r = radius[i];
    const std::size_t j = find_segment(seg, count, r);
    // C3: 1 below r_min, else n_start (r / start)^-a on the segment.
    fraction[i] = r <= r_min ? 1.0 : seg[j].n_start * std::pow(r / seg[j].start, -seg[j].a);
  }
}

void SegmentedPowerLaw::mass_fraction_smaller(std::span<const double> radius, std::span<double> fraction) const {
  check_lengths(radius.size(), fraction.size(), "mass_fraction_smaller");
  const auto n = static_cast<std::ptrdiff_t>(radius.size());
  for (std::ptrdiff_t i = 0; i < n; ++i)
    if (std::isnan(radius[i])) fail("mass_fraction_smaller: radius " + std::to_string(i) + " is NaN");
  const Segment* seg = segments_.data();
  const std::size_t count = segments_.size();
  const double r_min = options_.r_min, inv_ref = 1.0 / r_ref_, inv_total = 1.0 / mass_total_;
#pragma omp parallel for schedule(static) if (n > kParallelFrom)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    const double r = radius[i];
    const std::size_t j = find_segment(seg, count, r);
    // C9 generalised: 0 below r_min, else the mass below r over the total (C8).
    fraction[i] = r <= r_min ? 0.0 : mass_below_scaled(j, r * inv_ref) * inv_total;
  }
}

void SegmentedPowerLaw::sample(std::span<const double> uniform, std::span<double> radius) const {
  check_lengths(uniform.size(), radius.size(), "sample");
  require_numbers("sampling");
  const auto n = static_cast<std::ptrdiff_t>(uniform.size());
  for (std::ptrdiff_t i = 0; i < n; ++i)
    if (!(uniform[i] >= 0.0 && uniform[i] < 1.0))
      fail("sample: uniform deviate " + std::to_string(i) + " must be in [0, 1), got " + sdk::format_number(uniform[i]));
  const Segment* seg = segments_.data();
  const std::size_t count = segments_.size();
#pragma omp parallel for schedule(static) if (n > kParallelFrom)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    // C13: with y = 1 - x = N(r), the segment is the last whose N(start) >= y, and there
    // r = start (y / N(start))^(-1/a); x = 0 gives y = 1, r = r_min.
    const double y = 1.0 - uniform[i];
    std::size_t j = 0;
    while (j + 1 < count && seg[j + 1].n_start >= y) ++j;
    radius[i] = seg[j].start * std::pow(y / seg[j].n_start, seg[j].inv_a);
  }
}

double SegmentedPowerLaw::mean_cube_radius() const {
  require_numbers("<r^3>, the mean cube radius,");
  // N = u_min^a_1 k_i u^-a_i in r_ref units (1 at u_min), so <r^3> = r_ref^3 u_min^a_1 (total mass).
  const Segment& first = segments_.front();
  return r_ref_ * r_ref_ * r_ref_ * std::pow(first.lo, first.a) * mass_total_;
}

}  // namespace ejecta::plugins::scaling
