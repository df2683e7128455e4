#pragma once
// Samples of a size distribution and their cumulative curve, as in the seed's Figure S2 (an
// empirical CDF of 10^7 ISD radii, r_min = 1 km, scaled to 800 bodies larger than 1100 km):
// shared by `ejecta sizes --sample` and the bombardment Monte Carlo (`ejecta mc`).
//
// Reproducibility: radius i is drawn from block i / kSampleBlock, and block b draws its uniform
// deviates from core::random_stream(seed, b) in order, so a sample depends on (seed, n) alone,
// whatever the thread count.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "ejecta/sdk/size_distribution.hpp"

namespace ejecta::core {

inline constexpr std::size_t kSampleBlock = std::size_t{1} << 16;  // radii per random stream

// n radii [m] from `dist` by its inverse-CDF sampler (one sample() call per block of
// kSampleBlock), blocks spread over `threads` OpenMP threads (<= 0: OpenMP's default). Throws
// sdk::InputError when the distribution cannot be sampled (r_min = 0: the r_min -> 0 limit).
std::vector<double> sample_radii(const sdk::SizeDistribution& dist, std::size_t n, std::uint64_t seed,
                                 int threads = 0);

// How many of `radii` are >= r (any order).
std::size_t count_at_least(std::span<const double> radii, double r);

// The cumulative number curve of a sample on a log grid: count[i] = (number of sampled radii
// >= radius[i]) * scale and analytic[i] = n N(radius[i]) * scale, N being the distribution's
// fraction_larger. Without scaling, scale = 1 (raw counts). With scale_to = (COUNT, ABOVE),
// scale = COUNT / (n N(ABOVE)): the expected number of bodies larger than ABOVE in the
// population is COUNT (a sample of 10^7 ISD radii rarely reaches 1100 km, so the sampled
// count there cannot set the scale; the seed's Figure S2 is normalised this way).
struct CumulativeCurve {
  std::vector<double> radius;    // [m], increasing: `points` log-spaced from r_min to the largest
                                 // sample (or ABOVE if larger), ABOVE itself included
  std::vector<double> count;     // sampled number with radius >= radius[i], scaled
  std::vector<double> analytic;  // n N(radius[i]), scaled
  double scale = 1.0;
  std::size_t samples = 0;        // n
  double largest = 0.0;           // the largest sampled radius [m]
  std::optional<std::pair<double, double>> scaled_to;  // (COUNT, ABOVE [m]) when scaled
};

// Throws sdk::InputError for an empty sample, points < 2, COUNT <= 0, or N(ABOVE) = 0.
CumulativeCurve cumulative_curve(std::span<const double> radii, const sdk::SizeDistribution& dist,
                                 std::optional<std::pair<double, double>> scale_to_count_above,
                                 std::size_t points = 200);

// The curve as CSV: a header "radius,count,analytic" (radius in m), then one row per grid
// point, each value in the shortest form that reads back exactly. Written atomically.
void write_cumulative_csv(const std::filesystem::path& path, const CumulativeCurve& curve);

// The power-law segments of a distribution's N(r) over [lo, hi], found from N itself (any
// distribution, presets included): N(r) is sampled at `points` log-spaced radii, runs of equal
// log-log slope (within 1e-6) are segments, and each break is where the power laws of two
// neighbouring segments meet. Empty when N is not a segmented power law there (more than 16
// segments, or a segment shorter than two grid cells), or lo <= 0.
struct PowerLawSegment {
  double start = 0.0, end = 0.0;  // [m]: lo, the breaks, hi
  double index = 0.0;             // a: N(r) ∝ r^-a (the differential index of dN/dr is a + 1)
};
std::vector<PowerLawSegment> power_law_segments(const sdk::SizeDistribution& dist, double lo, double hi,
                                                std::size_t points = 1000);
// The radii where the segments meet.
std::vector<double> segment_breaks(const std::vector<PowerLawSegment>& segments);
// "dN/dr ∝ r^-2.5 (r < 7.5 km), r^-3.5 (7.5-100 km), r^-4.5 (r > 100 km)"; "" for no segments.
std::string power_law_label(const std::vector<PowerLawSegment>& segments);

struct CumulativePlotLabels {
  std::string title;
  std::string sample_label;    // "": "sample of N radii"
  std::string analytic_label;  // "": "analytic N(r)"
  std::vector<double> marks;   // radii [m] drawn as faint vertical dotted lines (the break radii)
};

// Log-log plot of the curve (radius in km): the sample with markers, the analytic curve dashed.
// Needs matplotlib (core::write_line_plot: sdk::RuntimeError when missing); write the CSV first.
void write_cumulative_plot(const std::filesystem::path& png, const CumulativeCurve& curve,
                           const CumulativePlotLabels& labels);
inline void write_cumulative_plot(const std::filesystem::path& png, const CumulativeCurve& curve,
                                  const std::string& title) {
  write_cumulative_plot(png, curve, CumulativePlotLabels{title, {}, {}, {}});
}

}  // namespace ejecta::core
