// `ejecta sizes MODEL`: a size distribution (kind "size-distribution": segmented-power-law with
// preset isd, ...) at given radii: N(r), the fraction of bodies larger (seed C3), F(r) = 1 - N
// (C10) and M_c(r), the fraction of the mass in smaller bodies (C9). --sample N draws N radii
// with the inverse-CDF sampler (C13), in parallel and reproducibly (core/size_sample.hpp), and
// writes the empirical cumulative distribution as DIR/sizes.csv and DIR/sizes.png (the seed's
// Figure S2).
//
// Parameters from --preset and --set as in a scenario (core::resolve_parameters). Exit codes:
// 0 ok, 1 runtime failure, 2 bad input.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <omp.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli_values.hpp"
#include "commands.hpp"
#include "ejecta/core/limits.hpp"
#include "ejecta/core/plugin_loader.hpp"
#include "ejecta/tools/size_sample.hpp"
#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/size_distribution.hpp"
#include "ejecta/sdk/units.hpp"

namespace ejecta::cli {

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

constexpr std::size_t kMaxRadii = 100000;
constexpr double kMaxSample = 2e8;  // 1.6 GB of radii
constexpr std::size_t kCurvePoints = 200;

struct SizesArgs {
  std::string model, preset, radius, sample, scale_to, above, out = ".";
  std::vector<std::string> sets;
  std::uint64_t seed = 1;
  int threads = 0;
  bool json = false, no_plot = false;
};

using LoadedSizes = LoadedComponent<sdk::SizeDistribution>;

// --radius "1km,10 km,1e5": each a length, >= 0.
std::vector<double> parse_radii(const std::string& text) {
  std::vector<double> r;
  for (const auto& part : split(text, ',')) {
    if (trim(part).empty()) throw sdk::InputError("--radius: an empty value in '" + text + "' (give R1,R2,...)");
    const double v = parse_value("--radius", part, sdk::dim::length);
    if (!(v >= 0.0)) throw sdk::InputError("--radius: a radius must be >= 0, got '" + trim(part) + "'");
    r.push_back(v);
  }
  if (r.size() > kMaxRadii) throw sdk::InputError("--radius: at most " + std::to_string(kMaxRadii) + " radii");
  return r;
}

// The distribution's power-law segments over r_min..hi, found from its N(r) (presets included).
std::vector<core::PowerLawSegment> segments(const sdk::SizeDistribution& d, double hi) {
  const double r_min = d.r_min();
  if (!(r_min > 0.0)) return {};
  return core::power_law_segments(d, r_min, std::max(hi, 1e4 * r_min));
}

// Without --radius: 1, 2, 5, 10, ... 10^4 times r_min (1 km for r_min = 0), with the breaks.
std::vector<double> default_radii(const LoadedSizes& l) {
  const double r_min = l.component->r_min();
  const double base = r_min > 0.0 ? r_min : 1000.0;
  std::vector<double> r;
  for (int decade = 0; decade <= 4; ++decade)
    for (double f : {1.0, 2.0, 5.0})
      if (decade < 4 || f == 1.0) r.push_back(base * f * std::pow(10.0, decade));
  for (double b : core::segment_breaks(segments(*l.component, r.back())))
    if (b > r.front() && b < r.back()) r.push_back(std::round(b * 1e6) / 1e6);
  std::sort(r.begin(), r.end());
  r.erase(std::unique(r.begin(), r.end()), r.end());
  return r;
}

std::size_t parse_count(const std::string& option, const std::string& raw, double max) {
  const std::string text = trim(raw);
  double v = 0.0;
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || ptr != text.data() + text.size() || !(v >= 1.0) || v > max ||
      v != std::floor(v))
    throw sdk::InputError(option + ": expected a whole number from 1 to " + number(max) + " (such as 10000000 or 1e7), got '" +
                          text + "'");
  return static_cast<std::size_t>(v);
}

std::string km(double r) { return number(r / 1e3) + " km"; }

struct Row {
  double radius, n, f, m_c;
};

std::vector<Row> table(const sdk::SizeDistribution& d, const std::vector<double>& radii) {
  const std::size_t n = radii.size();
  std::vector<double> larger(n, std::nan("")), mass(n);
  if (d.r_min() > 0.0) d.fraction_larger(radii, larger);
  d.mass_fraction_smaller(radii, mass);
  std::vector<Row> rows(n);
  for (std::size_t i = 0; i < n; ++i) rows[i] = {radii[i], larger[i], 1.0 - larger[i], mass[i]};
  return rows;
}

json nullable(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

void print_table(const std::vector<Row>& rows, bool numbers_defined) {
  std::printf("  %-14s %-16s %-16s %s\n", "radius", "N(r) larger", "F(r) = 1 - N", "M_c(r) smaller");
  for (const auto& r : rows)
    std::printf("  %-14s %-16s %-16s %s\n", km(r.radius).c_str(), numbers_defined ? number(r.n).c_str() : "n/a",
                numbers_defined ? number(r.f).c_str() : "n/a", number(r.m_c).c_str());
  if (!numbers_defined) std::printf("  (r_min = 0: the r_min -> 0 limit, where only the mass fractions are defined)\n");
  std::fflush(stdout);
}

int run_sizes(const SizesArgs& a) {
  core::Registry registry;
  core::PluginLoader loader(registry);
  if (trim(a.model).empty()) {
    std::vector<std::string> known = loader.known_names("size-distribution");
    throw sdk::InputError("ejecta sizes: give the size distribution (" +
                          (known.empty() ? std::string("none found on the plugin path") : "known: " + core::join(known)) +
                          ")");
  }
  const LoadedSizes l = load_component<sdk::SizeDistribution>(loader, a.model, a.preset, a.sets,
                                                               "r_min=1km or 'indices=[2.5, 3.5]'");
  const sdk::SizeDistribution& d = *l.component;
  const double r_min = d.r_min();
  const bool sampling = !a.sample.empty();

  // Every input is checked before anything is drawn or written.
  std::vector<double> radii;
  if (!a.radius.empty()) radii = parse_radii(a.radius);
  else if (!sampling) radii = default_radii(l);
  std::size_t n = 0;
  std::optional<std::pair<double, double>> scale_to;
  if (sampling) {
    n = parse_count("--sample", a.sample, kMaxSample);
    if (a.scale_to.empty() != a.above.empty())
      throw sdk::InputError("ejecta sizes: --scale-to COUNT and --above R go together (the number of bodies larger than "
                            "R is made COUNT)");
    if (!a.scale_to.empty()) {
      const double count = parse_value("--scale-to", a.scale_to, sdk::dim::none);
      if (!(count > 0.0)) throw sdk::InputError("--scale-to: the count must be > 0, got '" + trim(a.scale_to) + "'");
      const double above = parse_value("--above", a.above, sdk::dim::length);
      if (!(above > 0.0)) throw sdk::InputError("--above: a radius must be > 0, got '" + trim(a.above) + "'");
      scale_to = std::make_pair(count, above);
    }
    if (!(r_min > 0.0))
      throw sdk::InputError("--sample: " + l.label +
                            " has r_min = 0 (the r_min -> 0 limit): only its mass fractions are defined; set r_min > 0 "
                            "to draw radii (--set r_min=1km)");
    if (a.threads < 0) throw sdk::InputError("--threads: expected 0 (all cores) or more, got " + std::to_string(a.threads));
  }

  json out{{"model", a.model}, {"parameters", parameters_json(l.params)}, {"r_min", r_min}};
  const std::vector<Row> rows = table(d, radii);
  const bool numbers_defined = r_min > 0.0;
  if (!radii.empty()) {
    if (a.json) {
      json list = json::array();
      for (const auto& r : rows)
        list.push_back({{"radius", r.radius},
                        {"fraction_larger", nullable(r.n)},
                        {"cdf", nullable(r.f)},
                        {"mass_fraction_smaller", nullable(r.m_c)}});
      out["radii"] = list;
    } else {
      std::cout << l.label << ": r_min = " << (r_min > 0.0 ? km(r_min) : "0 (the r_min -> 0 limit)") << "\n";
      print_table(rows, numbers_defined);
    }
  }
  if (!sampling) {
    if (a.json) std::cout << out.dump(2) << "\n";
    else print_parameters(l.params, l.entry->info.schema, "the distribution's own defaults");
    std::cout.flush();
    return kOk;
  }

  if (a.threads > 0) omp_set_num_threads(a.threads);  // the curve's counting loops too
  const int threads = omp_get_max_threads();
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<double> sample = core::sample_radii(d, n, a.seed, threads);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const core::CumulativeCurve curve = core::cumulative_curve(sample, d, scale_to, kCurvePoints);

  // The counts above r_min and each break: sampled, and expected (n N(r)).
  const std::vector<core::PowerLawSegment> law = segments(d, curve.radius.back());
  const std::vector<double> marks = core::segment_breaks(law);
  std::vector<double> at{r_min};
  at.insert(at.end(), marks.begin(), marks.end());
  std::vector<double> expected(at.size());
  d.fraction_larger(at, expected);
  json above = json::array();
  std::vector<std::size_t> counts(at.size());
  for (std::size_t i = 0; i < at.size(); ++i) {
    counts[i] = core::count_at_least(sample, at[i]);
    above.push_back({{"radius", at[i]}, {"count", counts[i]}, {"expected", expected[i] * static_cast<double>(n)}});
  }
  const std::string label = core::power_law_label(law);
  if (!a.json) {
    std::cout << "sampled " << n << " radii from " << l.label << " in " << number(seconds) << " s (" << threads
              << (threads == 1 ? " thread" : " threads") << ", seed " << a.seed << ")\n";
    if (!label.empty()) std::cout << "  law: " << label << ", r_min = " << km(r_min) << "\n";
    std::cout << "  largest radius: " << km(curve.largest) << "\n" << std::flush;
    for (std::size_t i = 0; i < at.size(); ++i)
      std::printf("  r >= %-12s %12zu sampled, %s expected\n", km(at[i]).c_str(), counts[i],
                  number(expected[i] * static_cast<double>(n)).c_str());
    std::fflush(stdout);
    if (scale_to) {
      double f_above = 0.0;
      d.fraction_larger(std::span<const double>(&scale_to->second, 1), std::span<double>(&f_above, 1));
      std::cout << "  scale factor: " << number(curve.scale) << " (" << number(scale_to->first) << " bodies with r > "
                << km(scale_to->second) << "; the sample is expected to hold " << number(f_above * static_cast<double>(n))
                << " of them)\n";
    } else {
      std::cout << "  scale factor: 1 (raw counts)\n";
    }
  }

  const fs::path dir = a.out;
  fs::create_directories(dir);
  const fs::path csv = dir / "sizes.csv", png = dir / "sizes.png";
  core::write_cumulative_csv(csv, curve);
  if (!a.json) std::cout << "wrote " << csv.string() << " (" << curve.radius.size() << " rows)\n" << std::flush;
  if (!a.no_plot) {
    core::CumulativePlotLabels labels;
    labels.title = "Cumulative size distribution of " + number(static_cast<double>(n)) + " sampled radii, r_min = " +
                   km(r_min) + "\n" + l.label +
                   (scale_to ? ", scaled to " + number(scale_to->first) + " bodies with r > " + km(scale_to->second) : "");
    labels.sample_label = "sample of " + number(static_cast<double>(n)) + " radii (seed " + std::to_string(a.seed) + ")";
    labels.analytic_label = label.empty() ? "analytic N(r)" : "analytic N(r): " + label;
    labels.marks = marks;
    core::write_cumulative_plot(png, curve, labels);  // throws (exit 1) after the CSV when matplotlib is missing
    if (!a.json) std::cout << "wrote " << png.string() << "\n";
  }

  if (a.json) {
    out["sample"] = {{"n", n},
                     {"seed", a.seed},
                     {"threads", threads},
                     {"seconds", seconds},
                     {"largest", curve.largest},
                     {"scale", curve.scale},
                     {"scale_to", scale_to ? json{{"count", scale_to->first}, {"above", scale_to->second}} : json(nullptr)},
                     {"above", above},
                     {"csv", csv.string()},
                     {"png", a.no_plot ? json(nullptr) : json(png.string())},
                     {"rows", curve.radius.size()}};
    std::cout << out.dump(2) << "\n";
  }
  std::cout.flush();
  return kOk;
}

}  // namespace

Subcommand add_sizes_command(CLI::App& app) {
  auto a = std::make_shared<SizesArgs>();
  auto* cmd = app.add_subcommand(
      "sizes", "Evaluate a size distribution (N(r), F(r), M_c(r)) or draw a sample and its cumulative curve (--sample)");
  cmd->footer(
      "Examples:\n"
      "  ejecta sizes segmented-power-law --preset isd\n"
      "  ejecta sizes segmented-power-law --preset isd --set r_min=0 --radius 1km,10km --json\n"
      "  ejecta sizes segmented-power-law --preset isd --sample 1e7 --scale-to 800 --above 1100km --out fig-s2\n"
      "Radii take units (\"1km\", \"7.5 km\"); a bare number is in metres. Columns: N(r), the fraction of\n"
      "bodies larger than r (seed C3); F(r) = 1 - N (C10); M_c(r), the fraction of the mass in smaller\n"
      "bodies (C9). With r_min = 0 (the r_min -> 0 limit) only M_c is defined. Default radii: 1, 2, 5,\n"
      "... 10^4 times r_min (1 km for r_min = 0) and the break radii.\n"
      "--sample n draws n radii by the inverse CDF (C13) in blocks of 65536, block b from random\n"
      "stream b of --seed, so the sample is the same whatever --threads. It writes DIR/sizes.csv:\n"
      "radius [m], count (sampled radii >= radius, scaled) and analytic (n N(radius), scaled) on 200\n"
      "log-spaced radii from r_min to the largest sample (or --above), and DIR/sizes.png (log-log;\n"
      "needs python3-matplotlib; --no-plot skips it). --scale-to COUNT --above R multiplies both\n"
      "by COUNT / (n N(R)): the population then holds COUNT bodies larger than R on average (the\n"
      "seed's Figure S2: 10^7 radii, r_min = 1 km, 800 bodies larger than 1100 km).");
  cmd->add_option("model", a->model, "Size distribution (kind size-distribution: segmented-power-law)");
  cmd->add_option("--preset", a->preset, "Parameter preset (the distribution's `preset`), e.g. isd");
  cmd->add_option("--set", a->sets, "Set a parameter: --set r_min=0, --set 'breaks=[7.5 km, 100 km]' (repeatable)")
      ->allow_extra_args(false);
  cmd->add_option("--radius", a->radius, "Radii to evaluate at, comma-separated: 1km,10km,100km");
  cmd->add_flag("--json", a->json, "Print the result as one JSON object (SI units)");
  auto* sample = cmd->add_option("--sample", a->sample, "Draw N radii (1e7 for the seed's Figure S2)");
  cmd->add_option("--seed", a->seed, "Random seed (default 1)")->needs(sample);
  cmd->add_option("--out", a->out, "Folder for sizes.csv and sizes.png (default: the current folder)")->needs(sample);
  cmd->add_option("--scale-to", a->scale_to, "Scale the counts so that COUNT bodies are larger than --above")
      ->needs(sample);
  cmd->add_option("--above", a->above, "The radius of --scale-to (\"1100 km\")")->needs(sample);
  cmd->add_option("--threads", a->threads, "OpenMP threads for the sampling (default 0: all cores)")->needs(sample)->check(CLI::Range(0, core::kMaxThreads));
  cmd->add_flag("--no-plot", a->no_plot, "Write sizes.csv only")->needs(sample);
  return {cmd, [a] { return run_sizes(*a); }};
}

}  // namespace ejecta::cli
