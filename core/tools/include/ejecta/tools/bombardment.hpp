#pragma once
// The bombardment Monte Carlo (`ejecta mc SCENARIO`): many random histories of impacts on each
// target, drawn from an impactor size distribution (the seed's Appendix C), impact speed and
// angle distributions, and judged by an outcome model (Appendix B, or a Q*_D power law). For
// each target it reports the fraction of runs with at least one impact above 1, 2, 3 x Q*
// (the seed's Figure S1) and the distribution of the number of such impacts.
//
// A bombardment scenario is a YAML file of its own kind, told apart by its `bombardment:`
// section; it is validated like a simulation scenario (every problem with file:line:column,
// did-you-mean, units) before anything runs, and written back as resolved.yaml.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "ejecta/core/scenario.hpp"
#include "ejecta/sdk/scaling.hpp"
#include "ejecta/sdk/size_distribution.hpp"

namespace ejecta::core {

// A distribution of one impact parameter (speed or angle). Angles are radians inside.
struct ParameterDistribution {
  enum class Kind { fixed, uniform, normal, rayleigh, isotropic };
  Kind kind = Kind::fixed;
  double value = 0.0;           // fixed
  double min = 0.0, max = 0.0;  // uniform: [min, max]; normal: truncated to [min, max]
  double mean = 0.0, sigma = 0.0;  // normal; rayleigh: sigma (mean = sigma sqrt(pi/2))
  // One draw. Normal draws outside [min, max] are drawn again (a truncated normal);
  // isotropic: the impact angle of isotropic impactors on a sphere, dP = sin(2 theta) d theta
  // on [0, 90 deg] (Shoemaker 1962), theta = asin(sqrt(u)).
  double draw(std::mt19937_64& g) const;
  double largest() const;  // the largest value a draw can take (+inf for rayleigh, unbounded normal)
  std::string describe(const char* unit, double scale) const;  // "rayleigh, mean 27 km/s"
};

struct BombardmentTarget {
  std::string name;
  double radius = 0.0, density = 0.0, mass = 0.0;
  // Mean number of impactors with r > r_min in one run, and how it was given.
  double mean_impactors = 0.0;
  std::string impactors_from;  // "impactors", "delivered_mass", "impactors.per_area"
  ParameterDistribution speed;
};

struct BombardmentScenario {
  std::filesystem::path source;
  std::vector<std::string> plugin_paths;
  std::int64_t runs = 1000;
  std::uint64_t seed = 1;
  int threads = 0;                 // 0: OpenMP's default (all cores)
  std::vector<double> thresholds;  // multiples of Q* that count (1, 2, 3)
  bool poisson = true;             // the number of impactors of a run: Poisson, or the mean rounded
  std::vector<BombardmentTarget> targets;
  double impactor_density = 0.0;
  ComponentChoice size_distribution, outcome;
  ParameterDistribution angle;
  std::filesystem::path output;
  bool plots = true;
  std::int64_t size_samples = 0;      // Figure S2: radii drawn (0: no figure)
  double scale_to = 0.0, scale_above = 0.0;  // Figure S2: scaled to `scale_to` bodies above
  std::string resolved_yaml;
};

// Which loader a file is for: a bombardment scenario has a top-level `bombardment:` key. A file
// that cannot be read or is not valid YAML is `unknown`: either loader reports why.
enum class ScenarioKind { simulation, bombardment, unknown };
ScenarioKind scenario_kind_of_text(const std::string& text);
ScenarioKind scenario_kind(const std::filesystem::path& file);
inline bool is_bombardment_file(const std::filesystem::path& file) {
  return scenario_kind(file) == ScenarioKind::bombardment;
}

// Throws ScenarioError listing every problem, as load_scenario does. The loader's search path
// gains the scenario's plugin_paths; the size distribution and the outcome model are made
// (their own checks run) but not kept: make them with make_bombardment_components().
BombardmentScenario load_bombardment(const std::filesystem::path& file, const ScenarioOptions& options,
                                     PluginLoader& loader);
BombardmentScenario load_bombardment_text(const std::string& text, const std::string& display_name,
                                          const ScenarioOptions& options, PluginLoader& loader);

// The schemas of the bombardment scenario's sections (for validation and docs/reference.md).
const std::vector<CoreSection>& bombardment_sections();

struct BombardmentComponents {
  std::shared_ptr<sdk::SizeDistribution> sizes;
  std::shared_ptr<sdk::OutcomeModel> outcome;
};
BombardmentComponents make_bombardment_components(const BombardmentScenario& s, PluginLoader& loader);

// What one target went through, over all runs.
struct TargetOutcome {
  std::string name;
  std::int64_t runs = 0;
  double mean_impactors = 0.0;        // the input mean
  double impactors_drawn = 0.0;       // mean over runs of the number drawn
  // For each threshold k: the number of runs with at least one impact with q >= k q*, and the
  // histogram of the number of such impacts per run (index = count; the last bin holds all
  // larger counts and is flagged by `histogram_overflow`).
  std::vector<std::int64_t> runs_with_one;
  std::vector<std::vector<std::int64_t>> histogram;
  std::vector<double> mean_count;     // mean number per run of impacts with q >= k q*
  std::int64_t histogram_overflow = 0;  // the first count that falls in the last bin
  // The most severe impact of each run (largest q / q*): its median over runs and its largest.
  double median_max_ratio = 0.0, max_ratio = 0.0;
  double min_remnant_fraction = 1.0;  // smallest M_tr / (M + m) of any impact in any run
  double wall_seconds = 0.0;
  double probability(std::size_t k) const { return runs ? double(runs_with_one[k]) / double(runs) : 0.0; }
  // The binomial standard error of probability(k): sqrt(P (1 - P) / runs).
  double standard_error(std::size_t k) const;
};

struct BombardmentResult {
  std::vector<TargetOutcome> targets;
  std::vector<std::string> regimes;   // the outcome model's regime names
  std::vector<std::vector<std::int64_t>> regime_counts;  // per target, impacts per regime
  double wall_seconds = 0.0;
  int threads = 1;
};

// Runs every target's runs (OpenMP over runs; run k of target t draws from random stream
// (seed, t * 2^32 + k), so the result does not depend on the thread count). `progress` is
// called now and then from the calling thread with (runs done, runs in all).
// Refuses (sdk::InputError, with the estimate) a run count whose tallies cannot fit in the
// memory available now; run_bombardment checks it first, and `ejecta mc` before it writes.
void check_bombardment_memory(const BombardmentScenario& s, const BombardmentComponents& c);

BombardmentResult run_bombardment(const BombardmentScenario& s, const BombardmentComponents& c,
                                  const std::function<void(std::int64_t, std::int64_t)>& progress = {});

// The per-target table (Markdown): P(>= k Q*) with its standard error, the mean counts.
std::string bombardment_markdown(const BombardmentScenario& s, const BombardmentResult& r);

// Writes <output>/mc.json, mc_summary.csv, mc_summary.md, mc_counts.csv and, with plots on,
// figure_s1.png and impacts.png (and Figure S2's sizes.csv/figure_s2.png when size_samples > 0).
// Returns the files written.
std::vector<std::filesystem::path> write_bombardment_outputs(const BombardmentScenario& s,
                                                             const BombardmentComponents& c,
                                                             const BombardmentResult& r,
                                                             const std::string& command_line);

}  // namespace ejecta::core
