#pragma once
// The outputs of `ejecta sweep` (sweep_command.cpp): sweep.csv, sweep.md, sweep.json, sweep.png
// (the value against the first key) and pareto.png (cost against error, the Pareto-optimal
// settings marked and labelled), and the threshold crossing of a one-key sweep.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "sweep_grid.hpp"
#include "sweep_runs.hpp"
#include "table_text.hpp"

namespace ejecta::cli::sweep {

// How a key's values are shown: in the unit the user wrote when every value has the same one
// (with the same SI factor in every variant: "t_grav" changes with the target's density), else
// in SI with the unit of the dimension.
struct XAxis {
  bool by_index = false;  // the key's values are not numbers: placed by their index in the list
  std::string unit;       // shown unit ("km/s"); "" for a plain number
  double factor = 1.0;    // SI per shown unit
  std::string si_unit;    // the key's SI unit ("m s^-1"); "" when unknown or dimensionless
  double shown(double si) const { return si / factor; }
  std::string number(double si) const { return fmt("%.4g", shown(si)); }
  std::string text(double si) const { return number(si) + (unit.empty() ? "" : " " + unit); }
  std::string label(const std::string& key) const {
    if (by_index) return key + " (index in the list)";
    return unit.empty() ? key : key + " [" + unit + "]";
  }
};

struct Crossing {
  bool found = false, falling = false;
  double x = kNaN, x_lo = kNaN, x_hi = kNaN;
  const Run* lo = nullptr;
  const Run* hi = nullptr;
  std::size_t measured = 0;
  bool all_above = false;  // no crossing: every measured value >= threshold
  double x_min = kNaN, x_max = kNaN;
};

// The grid runs sorted by x, the first adjacent pair whose values lie on either side of the
// threshold (>= on one side, < on the other), linearly interpolated. The extra reference run
// is left out.
Crossing find_crossing(const std::vector<Run>& runs, double threshold);
std::string crossing_sentence(const Crossing& c, const std::string& value, double threshold, const std::string& key,
                              const XAxis& axis, std::size_t runs);

// Everything the outputs show.
struct Sweep {
  std::string scenario, command_line;
  fs::path out_dir;
  std::vector<Vary> varies;
  std::vector<XAxis> axes;  // one per varied key
  ValueName value;
  std::string value_unit;
  std::vector<std::string> extras;          // extra value columns present in some run
  std::string verify_problem;               // "": none
  std::vector<std::string> verify_metrics;  // names seen in some run, in the check's order
  std::vector<std::string> verify_shown;    // those with a column in sweep.md (the thresholded ones)
  std::vector<ReferenceSetting> reference;  // empty: no reference run
  const Run* reference_run = nullptr;
  std::string error_name;                   // reference_error, energy_drift, value, verify.METRIC
  std::string cost_name;                    // cpu_s or wall_s
  double threshold = 0.5;
  Crossing crossing;                        // a one-key sweep only
  std::string sentence;                     // the crossing's, or the grid's summary
  std::vector<Run> runs;                    // the grid, then the extra reference run if any
  bool single_key() const { return varies.size() == 1; }
};

// "reference_error" -> "|bound_fraction - reference|", for headers and axis labels.
std::string error_label(const Sweep& s);
std::string cost_label(const Sweep& s);
// "nodes_across = 16, theta = 0.5": the run's settings, each key by its last name part (the
// whole key when two keys share it).
std::string settings_text(const Sweep& s, const Run& r, const std::string& separator = ", ");
// The Pareto-optimal runs, cheapest first.
std::vector<const Run*> pareto_runs(const Sweep& s);

std::string csv_text(const Sweep& s);
std::string markdown_text(const Sweep& s);
json sweep_json(const Sweep& s);
// VALUE against the first key: one line per combination of the other keys' values; a one-key
// sweep also shows the threshold dashed and the crossing dotted. Throws sdk::RuntimeError when
// no run gave a value (or matplotlib is missing).
void write_value_plot(const fs::path& png, const Sweep& s);
// Cost (log) against error (log, symlog when an error is 0): every run, the Pareto front as a
// red staircase with its settings written beside each point, the reference run's cost dotted.
void write_pareto_plot(const fs::path& png, const Sweep& s);

}  // namespace ejecta::cli::sweep
