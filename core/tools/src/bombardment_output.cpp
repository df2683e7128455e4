// What `ejecta mc` writes (bombardment.hpp): the per-target summary as JSON, CSV and Markdown,
// the histograms of the number of disruptive impacts, and the figures (the seed's S1 and S2).
// Every file is written atomically; the tables come before the figures, so a missing
// matplotlib loses no numbers.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "ejecta/tools/bombardment.hpp"
#include "ejecta/core/io/atomic_file.hpp"
#include "ejecta/tools/plot.hpp"
#include "ejecta/tools/size_sample.hpp"
#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/format.hpp"
#include "ejecta/sdk/log.hpp"
#include "ejecta/sdk/sdk_build.hpp"

namespace ejecta::core {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string threshold_label(double k) { return sdk::format_number(k, 4) + "x"; }

json params_json(const sdk::Parameters& p) {
  json o = json::object();
  for (const auto& entry : p.values()) {
    const std::string& k = entry.first;  // not a structured binding: clang 14 cannot capture one
    std::visit(
        [&](const auto& x) {
          using T = std::decay_t<decltype(x)>;
          if constexpr (std::is_same_v<T, std::monostate>) o[k] = nullptr;
          else if constexpr (std::is_same_v<T, Eigen::Vector3d>) o[k] = json::array({x[0], x[1], x[2]});
          else o[k] = x;
        },
        entry.second);
  }
  return o;
}

json summary_json(const BombardmentScenario& s, const BombardmentComponents& c, const BombardmentResult& r,
                  const std::string& command_line) {
  json targets = json::array();
  for (std::size_t t = 0; t < r.targets.size(); ++t) {
    const TargetOutcome& o = r.targets[t];
    const BombardmentTarget& in = s.targets[t];
    json per_k = json::array();
    for (std::size_t k = 0; k < s.thresholds.size(); ++k)
      per_k.push_back({{"threshold", s.thresholds[k]},
                       {"probability", o.probability(k)},
                       {"standard_error", o.standard_error(k)},
                       {"runs_with_one", o.runs_with_one[k]},
                       {"mean_count", o.mean_count[k]},
                       {"histogram", o.histogram[k]}});
    json regimes = json::object();
    for (std::size_t j = 0; j < r.regimes.size(); ++j) regimes[r.regimes[j]] = r.regime_counts[t][j];
    targets.push_back({{"name", o.name},
                       {"radius", in.radius},
                       {"density", in.density},
                       {"mass", in.mass},
                       {"mean_impactors", in.mean_impactors},
                       {"impactors_from", in.impactors_from},
                       {"impactors_drawn_mean", o.impactors_drawn},
                       {"speed", in.speed.describe("km/s", 1e3)},
                       {"thresholds", per_k},
                       {"median_max_ratio", o.median_max_ratio},
                       {"max_ratio", o.max_ratio},
                       {"min_remnant_fraction", o.min_remnant_fraction},
                       {"histogram_overflow_at", o.histogram_overflow},
                       {"regimes", regimes},
                       {"cpu_seconds", o.wall_seconds * r.threads}});
  }
  return json{{"ejecta", EJECTA_VERSION_STRING},
              {"scenario", s.source.string()},
              {"command", command_line},
              {"runs", s.runs},
              {"seed", s.seed},
              {"threads", r.threads},
              {"impactor_count", s.poisson ? "poisson" : "fixed"},
              {"thresholds", s.thresholds},
              {"outcome", {{"model", s.outcome.name}, {"parameters", params_json(s.outcome.params)}}},
              {"size_distribution",
               {{"model", s.size_distribution.name},
                {"parameters", params_json(s.size_distribution.params)},
                {"r_min", c.sizes->r_min()},
                {"mean_cube_radius", c.sizes->mean_cube_radius()}}},
              {"impactor_density", s.impactor_density},
              {"angle", s.angle.describe("deg", 3.14159265358979323846 / 180.0)},
              {"targets", targets},
              {"wall_seconds", r.wall_seconds}};
}

std::string summary_csv(const BombardmentScenario& s, const BombardmentResult& r) {
  std::ostringstream out;
  out << "target,radius_m,density_kg_m3,mass_kg,mean_impactors";
  for (double k : s.thresholds) {
    const std::string g = sdk::format_number(k, 4);
    out << ",p_" << g << ",se_" << g << ",mean_count_" << g;
  }
  out << ",median_max_ratio,max_ratio,min_remnant_fraction\n";
  for (std::size_t t = 0; t < r.targets.size(); ++t) {
    const TargetOutcome& o = r.targets[t];
    out << o.name << "," << sdk::format_number(s.targets[t].radius, sdk::round_trip) << ","
        << sdk::format_number(s.targets[t].density, sdk::round_trip) << ","
        << sdk::format_number(s.targets[t].mass, sdk::round_trip) << ","
        << sdk::format_number(o.mean_impactors, sdk::round_trip);
    for (std::size_t k = 0; k < s.thresholds.size(); ++k)
      out << "," << sdk::format_number(o.probability(k), sdk::round_trip) << ","
          << sdk::format_number(o.standard_error(k), sdk::round_trip) << ","
          << sdk::format_number(o.mean_count[k], sdk::round_trip);
    out << "," << sdk::format_number(o.median_max_ratio, sdk::round_trip) << ","
        << sdk::format_number(o.max_ratio, sdk::round_trip) << ","
        << sdk::format_number(o.min_remnant_fraction, sdk::round_trip) << "\n";
  }
  return out.str();
}

}  // namespace

std::string bombardment_markdown(const BombardmentScenario& s, const BombardmentResult& r) {
  std::ostringstream out;
  out << "| target | R (km) | rho (kg/m^3) | mean impactors |";
  for (double k : s.thresholds) out << " P(>= " << threshold_label(k) << " Q*) |";
  for (double k : s.thresholds) out << " mean n(>= " << threshold_label(k) << ") |";
  out << " median max q/Q* |\n|---|---:|---:|---:|";
  for (std::size_t k = 0; k < 2 * s.thresholds.size(); ++k) out << "---:|";
  out << "---:|\n";
  for (std::size_t t = 0; t < r.targets.size(); ++t) {
    const TargetOutcome& o = r.targets[t];
    out << "| " << o.name << " | " << sdk::format_number(s.targets[t].radius / 1e3, 4) << " | "
        << sdk::format_number(s.targets[t].density, 4) << " | " << sdk::format_number(o.mean_impactors, 4) << " |";
    for (std::size_t k = 0; k < s.thresholds.size(); ++k)
      out << " " << fixed(o.probability(k), 3) << " ± " << fixed(o.standard_error(k), 3) << " |";
    for (std::size_t k = 0; k < s.thresholds.size(); ++k) out << " " << sdk::format_number(o.mean_count[k], 4) << " |";
    out << " " << sdk::format_number(o.median_max_ratio, 4) << " |\n";
  }
  return out.str();
}

namespace {

std::string counts_csv(const BombardmentScenario& s, const BombardmentResult& r) {
  std::ostringstream out;
  out << "target,threshold,count,runs,fraction\n";
  for (const TargetOutcome& o : r.targets)
    for (std::size_t k = 0; k < s.thresholds.size(); ++k)
      for (std::size_t n = 0; n < o.histogram[k].size(); ++n) {
        if (o.histogram[k][n] == 0) continue;
        const bool last = o.histogram_overflow > 0 && n + 1 == o.histogram[k].size();
        out << o.name << "," << sdk::format_number(s.thresholds[k], sdk::round_trip) << "," << (last ? ">=" : "") << n
            << "," << o.histogram[k][n] << ","
            << sdk::format_number(double(o.histogram[k][n]) / double(o.runs), sdk::round_trip) << "\n";
      }
  return out.str();
}

// Figure S1: P(at least one impact >= k Q*) against the target's radius, one line per k.
void figure_s1(const fs::path& png, const BombardmentScenario& s, const BombardmentResult& r) {
  PlotSpec spec;
  spec.title = "Fraction of runs with at least one impact above k Q* (" + s.outcome.name + ", " +
               std::to_string(s.runs) + " runs per target)";
  spec.xlabel = "target radius [km]";
  spec.ylabel = "P (fraction of runs)";
  spec.xscale = AxisScale::log;
  std::vector<std::size_t> order(r.targets.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](auto a, auto b) { return s.targets[a].radius < s.targets[b].radius; });
  for (std::size_t k = 0; k < s.thresholds.size(); ++k) {
    LineSeries line;
    line.label = "k = " + sdk::format_number(s.thresholds[k], 4);
    line.markers = true;
    for (std::size_t i : order) {
      line.x.push_back(s.targets[i].radius / 1e3);
      line.y.push_back(r.targets[i].probability(k));
    }
    spec.series.push_back(std::move(line));
  }
  write_line_plot(png, spec);
}

// The distribution of the number of impacts above the first threshold, one line per target.
void impacts_figure(const fs::path& png, const BombardmentScenario& s, const BombardmentResult& r) {
  PlotSpec spec;
  spec.title = "Number of impacts above " + threshold_label(s.thresholds.front()) + " Q* per run";
  spec.xlabel = "impacts per run";
  spec.ylabel = "fraction of runs";
  // Linear while the counts are small (a few per run), logarithmic beyond 1 when they spread.
  std::size_t widest = 0;
  for (const TargetOutcome& o : r.targets) widest = std::max(widest, o.histogram.front().size());
  if (widest > 50) {
    spec.xscale = AxisScale::symlog;
    spec.x_linthresh = 1.0;
  }
  spec.colormap = "viridis";
  for (const TargetOutcome& o : r.targets) {
    LineSeries line;
    line.label = o.name;
    line.markers = true;
    const auto& h = o.histogram.front();
    for (std::size_t n = 0; n < h.size(); ++n) {
      if (h[n] == 0) continue;
      line.x.push_back(double(n));
      line.y.push_back(double(h[n]) / double(o.runs));
    }
    spec.series.push_back(std::move(line));
  }
  write_line_plot(png, spec);
}

}  // namespace

std::vector<fs::path> write_bombardment_outputs(const BombardmentScenario& s, const BombardmentComponents& c,
                                                const BombardmentResult& r, const std::string& command_line) {
  std::vector<fs::path> files;
  fs::create_directories(s.output);
  auto text = [&](const char* name, const std::string& content) {
    io::write_text_atomic(s.output / name, content);
    files.push_back(s.output / name);
  };
  text("mc.json", summary_json(s, c, r, command_line).dump(2) + "\n");
  text("mc_summary.csv", summary_csv(s, r));
  text("mc_summary.md", bombardment_markdown(s, r));
  text("mc_counts.csv", counts_csv(s, r));

  // Figure S2: the sampled cumulative size distribution, reproducible from the same seed.
  std::optional<CumulativeCurve> curve;
  if (s.size_samples > 0) {
    std::optional<std::pair<double, double>> scale;
    if (s.scale_to > 0) scale = std::make_pair(s.scale_to, s.scale_above);
    curve = cumulative_curve(sample_radii(*c.sizes, static_cast<std::size_t>(s.size_samples), s.seed, r.threads), *c.sizes,
                             scale, 200);
    write_cumulative_csv(s.output / "sizes.csv", *curve);
    files.push_back(s.output / "sizes.csv");
  }
  if (s.plots) {
    // The tables are written: a missing matplotlib costs the figures only, with a warning.
    try {
      figure_s1(s.output / "figure_s1.png", s, r);
      files.push_back(s.output / "figure_s1.png");
      impacts_figure(s.output / "impacts.png", s, r);
      files.push_back(s.output / "impacts.png");
      if (curve) {
        CumulativePlotLabels labels;
        labels.title = "Cumulative number of impactors, " + std::to_string(s.size_samples) + " radii sampled (" +
                       s.size_distribution.name + ")";
        const auto law = power_law_segments(*c.sizes, c.sizes->r_min(), std::max(curve->radius.back(), 1e4 * c.sizes->r_min()));
        if (const std::string label = power_law_label(law); !label.empty()) labels.analytic_label = "analytic N(r): " + label;
        labels.marks = segment_breaks(law);
        write_cumulative_plot(s.output / "figure_s2.png", *curve, labels);
        files.push_back(s.output / "figure_s2.png");
      }
    } catch (const sdk::RuntimeError& e) {
      sdk::log::warn(std::string("figures not written: ") + e.what());
    }
  }
  return files;
}

}  // namespace ejecta::core
