// Reproducible parallel samples of a size distribution and their cumulative curve (the seed's
// Figure S2); see size_sample.hpp.
#include "ejecta/tools/size_sample.hpp"

#include <omp.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>

#include "ejecta/core/io/atomic_file.hpp"
#include "ejecta/tools/plot.hpp"
#include "ejecta/tools/random_streams.hpp"
#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/format.hpp"

namespace ejecta::core {

namespace {

}  // namespace

std::vector<double> sample_radii(const sdk::SizeDistribution& dist, std::size_t n, std::uint64_t seed, int threads) {
  if (!(dist.r_min() > 0.0))
    throw sdk::InputError(
        "the size distribution has r_min = 0 (the r_min -> 0 limit): only its mass fractions are defined; set r_min > "
        "0 to draw radii");
  std::vector<double> radii(n);
  const std::size_t blocks = (n + kSampleBlock - 1) / kSampleBlock;
  const int nthreads = threads > 0 ? threads : omp_get_max_threads();
  std::exception_ptr failure;
#pragma omp parallel num_threads(nthreads)
  {
    // Each block on one thread: a parallel loop inside sample() gets a team of one here (a
    // team of one outer thread is not an active region, so it would otherwise fork its own).
    omp_set_num_threads(1);
    std::vector<double> uniform(kSampleBlock);
#pragma omp for schedule(dynamic, 1)
    for (std::size_t b = 0; b < blocks; ++b) {
      const std::size_t begin = b * kSampleBlock, len = std::min(kSampleBlock, n - begin);
      std::mt19937_64 g = random_stream(seed, b);
      for (std::size_t i = 0; i < len; ++i) uniform[i] = uniform01(g);
      try {
        dist.sample(std::span<const double>(uniform.data(), len), std::span<double>(radii.data() + begin, len));
      } catch (...) {
#pragma omp critical(ejecta_sample_radii_failure)
        if (!failure) failure = std::current_exception();
      }
    }
  }
  if (failure) std::rethrow_exception(failure);
  return radii;
}

std::size_t count_at_least(std::span<const double> radii, double r) {
  std::size_t c = 0;
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(radii.size());
#pragma omp parallel for reduction(+ : c) schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i)
    if (radii[static_cast<std::size_t>(i)] >= r) ++c;
  return c;
}

CumulativeCurve cumulative_curve(std::span<const double> radii, const sdk::SizeDistribution& dist,
                                 std::optional<std::pair<double, double>> scale_to, std::size_t points) {
  if (radii.empty()) throw sdk::InputError("cumulative curve: the sample is empty");
  if (points < 2) throw sdk::InputError("cumulative curve: at least 2 grid points are needed");
  CumulativeCurve c;
  c.samples = radii.size();
  double lo = HUGE_VAL, hi = 0.0;
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(radii.size());
#pragma omp parallel for reduction(min : lo) reduction(max : hi) schedule(static)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    const double r = radii[static_cast<std::size_t>(i)];
    lo = std::min(lo, r);
    hi = std::max(hi, r);
  }
  if (!(lo > 0.0) || !std::isfinite(hi))
    throw sdk::InputError("cumulative curve: every sampled radius must be finite and > 0");
  c.largest = hi;
  if (dist.r_min() > 0.0) lo = std::min(lo, dist.r_min());
  if (scale_to) {
    const auto [count, above] = *scale_to;
    if (!(count > 0.0) || !std::isfinite(count))
      throw sdk::InputError("cumulative curve: the count to scale to must be > 0, got " + sdk::format_number(count));
    if (!(above > 0.0) || !std::isfinite(above))
      throw sdk::InputError("cumulative curve: the radius to scale above must be > 0, got " +
                            sdk::format_number(above));
    lo = std::min(lo, above);
    hi = std::max(hi, above);
  }
  if (!(hi > lo)) hi = lo * 1.0000001;  // a sample of one value: a tiny grid around it

  // The grid: `points` log-spaced radii from lo to hi, with ABOVE itself.
  std::vector<double>& grid = c.radius;
  grid.resize(points);
  const double llo = std::log(lo), lhi = std::log(hi);
  for (std::size_t i = 0; i < points; ++i)
    grid[i] = std::exp(llo + (lhi - llo) * static_cast<double>(i) / static_cast<double>(points - 1));
  grid.front() = lo;
  grid.back() = hi;
  if (scale_to) {
    const double above = scale_to->second;
    const auto at = std::lower_bound(grid.begin(), grid.end(), above);
    if (at == grid.end() || *at != above) grid.insert(at, above);
  }
  const std::size_t m = grid.size();

  // hist[k]: the samples with exactly k grid points <= r; count at grid[i] = sum over k > i.
  std::vector<std::size_t> hist(m + 1, 0);
#pragma omp parallel
  {
    std::vector<std::size_t> local(m + 1, 0);
#pragma omp for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      const double r = radii[static_cast<std::size_t>(i)];
      ++local[static_cast<std::size_t>(std::upper_bound(grid.begin(), grid.end(), r) - grid.begin())];
    }
#pragma omp critical(ejecta_cumulative_curve)
    for (std::size_t k = 0; k <= m; ++k) hist[k] += local[k];
  }
  std::vector<double> raw(m);
  std::size_t above_count = hist[m];
  for (std::size_t i = m; i-- > 0;) {
    raw[i] = static_cast<double>(above_count);
    above_count += hist[i];
  }

  std::vector<double> fraction(m);
  dist.fraction_larger(grid, fraction);
  const double total = static_cast<double>(c.samples);
  if (scale_to) {
    double f_above = 0.0;
    const double above = scale_to->second;
    dist.fraction_larger(std::span<const double>(&above, 1), std::span<double>(&f_above, 1));
    if (!(f_above > 0.0) || !std::isfinite(f_above))
      throw sdk::InputError("cumulative curve: the distribution has no bodies larger than " +
                            sdk::format_number(above / 1e3) + " km (N = " + sdk::format_number(f_above) +
                            "), so it cannot be scaled to a count above it");
    c.scale = scale_to->first / (total * f_above);
    c.scaled_to = scale_to;
  }
  c.count.resize(m);
  c.analytic.resize(m);
  for (std::size_t i = 0; i < m; ++i) {
    c.count[i] = raw[i] * c.scale;
    c.analytic[i] = total * fraction[i] * c.scale;
  }
  return c;
}

std::vector<PowerLawSegment> power_law_segments(const sdk::SizeDistribution& dist, double lo, double hi,
                                                std::size_t points) {
  constexpr std::size_t kMaxSegments = 16;
  constexpr double kSlopeTolerance = 1e-6;
  if (!(lo > 0.0) || !(hi > lo) || !std::isfinite(hi) || points < 8) return {};
  std::vector<double> r(points), n(points);
  const double llo = std::log(lo), lhi = std::log(hi);
  for (std::size_t i = 0; i < points; ++i)
    r[i] = std::exp(llo + (lhi - llo) * static_cast<double>(i) / static_cast<double>(points - 1));
  r.front() = lo;
  r.back() = hi;
  dist.fraction_larger(r, n);
  std::vector<double> lr(points), ln(points), slope(points - 1);
  for (std::size_t i = 0; i < points; ++i) {
    if (!(n[i] > 0.0) || !std::isfinite(n[i])) return {};
    lr[i] = std::log(r[i]);
    ln[i] = std::log(n[i]);
  }
  for (std::size_t i = 0; i + 1 < points; ++i) slope[i] = -(ln[i + 1] - ln[i]) / (lr[i + 1] - lr[i]);

  // Runs of equal slope; a cell holding a break has a slope between its neighbours' and is
  // left out of both runs.
  struct Run {
    std::size_t first, last;  // cells
  };
  std::vector<Run> runs;
  int single = 0;  // cells in a row that belong to no run
  for (std::size_t i = 0; i < slope.size();) {
    std::size_t j = i;
    while (j + 1 < slope.size() &&
           std::abs(slope[j + 1] - slope[i]) <= kSlopeTolerance * std::max(1.0, std::abs(slope[i])))
      ++j;
    if (j > i) {
      runs.push_back({i, j});
      single = 0;
    } else if (++single > 1) {
      return {};  // N curves here: no power law
    }
    i = j + 1;
  }
  if (runs.empty() || runs.size() > kMaxSegments) return {};
  std::vector<PowerLawSegment> out;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const Run& run = runs[k];
    PowerLawSegment seg;
    seg.index = slope[run.first];
    seg.start = k == 0 ? lo : out.back().end;
    if (k + 1 < runs.size()) {
      // ln N = c - a ln r on each side; the break is where they meet.
      const Run& next = runs[k + 1];
      const double a1 = slope[run.first], a2 = slope[next.first];
      const double c1 = ln[run.first] + a1 * lr[run.first], c2 = ln[next.first] + a2 * lr[next.first];
      seg.end = a1 != a2 ? std::exp((c2 - c1) / (a2 - a1)) : r[next.first];
    } else {
      seg.end = hi;
    }
    out.push_back(seg);
  }
  return out;
}

void write_cumulative_csv(const std::filesystem::path& path, const CumulativeCurve& curve) {
  std::string text = "radius,count,analytic\n";
  for (std::size_t i = 0; i < curve.radius.size(); ++i)
    text += sdk::format_number(curve.radius[i], sdk::round_trip) + "," +
            sdk::format_number(curve.count[i], sdk::round_trip) + "," +
            sdk::format_number(curve.analytic[i], sdk::round_trip) + "\n";
  io::write_text_atomic(path, text);
}

void write_cumulative_plot(const std::filesystem::path& png, const CumulativeCurve& curve,
                           const CumulativePlotLabels& labels) {
  PlotSpec spec;
  spec.title = labels.title;
  spec.xlabel = "radius r [km]";
  spec.ylabel = curve.scaled_to ? "number of bodies with radius \u2265 r (scaled)" : "number of sampled radii \u2265 r";
  spec.xscale = AxisScale::log;
  spec.yscale = AxisScale::log;
  std::vector<double> km(curve.radius.size());
  for (std::size_t i = 0; i < km.size(); ++i) km[i] = curve.radius[i] / 1e3;

  // Each series made whole (aggregate initialisation): assigning short literals to the
  // strings of a default-made LineSeries trips a false -Wrestrict in GCC 12 at -O3.
  const std::string sample_label =
      labels.sample_label.empty() ? "sample of " + sdk::format_number(static_cast<double>(curve.samples)) + " radii"
                                  : labels.sample_label;
  const std::string analytic_label = labels.analytic_label.empty() ? "analytic N(r)" : labels.analytic_label;
  double ymin = HUGE_VAL, ymax = 0.0;
  for (const auto* ys : {&curve.count, &curve.analytic})
    for (double y : *ys)
      if (y > 0.0 && std::isfinite(y)) ymin = std::min(ymin, y), ymax = std::max(ymax, y);
  // No sampled radius beyond the largest: a gap, not a drop to the axis.
  std::vector<double> count = curve.count;
  for (double& y : count)
    if (!(y > 0.0)) y = std::nan("");
  spec.series.push_back(LineSeries{sample_label, km, count, true, "-", "tab:blue"});
  spec.series.push_back(LineSeries{analytic_label, km, curve.analytic, false, "--", "tab:red"});
  if (ymin <= ymax)
    for (double r : labels.marks) {
      if (!(r > 0.0) || r < curve.radius.front() || r > curve.radius.back()) continue;
      spec.series.push_back(LineSeries{"", {r / 1e3, r / 1e3}, {ymin, ymax}, false, ":", "0.6"});
    }
  if (curve.scaled_to) {
    const auto [count, above] = *curve.scaled_to;
    spec.series.push_back(
        LineSeries{sdk::format_number(count) + " bodies with r > " + sdk::format_number(above / 1e3) + " km",
                   {above / 1e3},
                   {count},
                   true,
                   "none",
                   "black"});
  }
  write_line_plot(png, spec);
}

std::vector<double> segment_breaks(const std::vector<PowerLawSegment>& s) {
  std::vector<double> b;
  for (std::size_t i = 0; i + 1 < s.size(); ++i) b.push_back(s[i].end);
  return b;
}

std::string power_law_label(const std::vector<PowerLawSegment>& s) {
  if (s.empty()) return "";
  std::string out = "dN/dr \u221d ";
  for (std::size_t i = 0; i < s.size(); ++i) {
    out += (i ? ", r^-" : "r^-") + sdk::format_number(std::round((s[i].index + 1.0) * 1e6) / 1e6, 9);
    if (s.size() == 1) break;
    const std::string a = sdk::format_number(s[i].start / 1e3, 9), b = sdk::format_number(s[i].end / 1e3, 9);
    if (i == 0) out += " (r < " + b + " km)";
    else if (i + 1 == s.size()) out += " (r > " + a + " km)";
    else out += " (" + a + "-" + b + " km)";
  }
  return out;
}

}  // namespace ejecta::core
