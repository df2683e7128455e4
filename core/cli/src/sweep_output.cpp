// The tables, JSON and plots of `ejecta sweep` (sweep_output.hpp).
#include "sweep_output.hpp"

#include <algorithm>
#include <map>
#include <sstream>

#include "ejecta/tools/plot.hpp"
#include "ejecta/core/scenario.hpp"
#include "ejecta/sdk/error.hpp"
#include "sweep_pareto.hpp"

namespace ejecta::cli::sweep {

namespace {

std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string md_cell(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : c == '\n' ? std::string(" ") : std::string(1, c);
  return out;
}

std::string num(double v) { return std::isfinite(v) ? core::format_real(v) : std::string(); }
json jnum(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

std::string key_name(const std::string& key) {
  const auto dot = key.rfind('.');
  return dot == std::string::npos ? key : key.substr(dot + 1);
}

// The verify metrics tabulated in their own columns: every one seen but the tabulated value.
std::vector<std::string> verify_columns(const Sweep& s) {
  std::vector<std::string> out;
  for (const auto& m : s.verify_metrics)
    if (!(s.value.from_verify() && m == s.value.value)) out.push_back(m);
  return out;
}

std::optional<double> verify_metric(const Run& r, const std::string& name) {
  for (const auto& [n, v] : r.verify)
    if (n == name) return v;
  return std::nullopt;
}

std::vector<const Run*> grid_runs(const Sweep& s) {
  std::vector<const Run*> out;
  for (const auto& r : s.runs)
    if (!r.extra) out.push_back(&r);
  return out;
}

std::string run_cell(const Run& r) { return r.extra ? std::string("ref") : std::to_string(r.index); }

std::string pareto_cell(const Run& r) {
  if (r.is_reference) return "reference";
  return r.pareto ? "yes" : "";
}

}  // namespace

// ---- the crossing ---------------------------------------------------------------------------

Crossing find_crossing(const std::vector<Run>& runs, double threshold) {
  std::vector<const Run*> ok;
  for (const auto& r : runs)
    if (!r.extra && r.ok && std::isfinite(r.value) && std::isfinite(r.x)) ok.push_back(&r);
  std::stable_sort(ok.begin(), ok.end(), [](const Run* a, const Run* b) { return a->x < b->x; });
  Crossing c;
  c.measured = ok.size();
  if (ok.empty()) return c;
  c.x_min = ok.front()->x;
  c.x_max = ok.back()->x;
  c.all_above = std::all_of(ok.begin(), ok.end(), [&](const Run* r) { return r->value >= threshold; });
  for (std::size_t i = 0; i + 1 < ok.size(); ++i) {
    const Run& a = *ok[i];
    const Run& b = *ok[i + 1];
    if ((a.value >= threshold) == (b.value >= threshold)) continue;
    c.found = true;
    c.falling = a.value >= threshold;
    c.lo = &a;
    c.hi = &b;
    c.x_lo = a.x;
    c.x_hi = b.x;
    c.x = a.x + (threshold - a.value) * (b.x - a.x) / (b.value - a.value);
    break;
  }
  return c;
}

std::string crossing_sentence(const Crossing& c, const std::string& value, double threshold, const std::string& key,
                              const XAxis& axis, std::size_t runs) {
  const std::string thr = fmt("%.4g", threshold);
  if (c.measured < 2)
    return value + ": too few runs measured for a crossing of " + thr + " (" + std::to_string(c.measured) + " of " +
           std::to_string(runs) + ")";
  if (axis.by_index) {
    if (!c.found)
      return value + " stays " + (c.all_above ? "above " : "below ") + thr + " over all " +
             std::to_string(c.measured) + " measured runs of " + key;
    return value + " crosses " + thr + " between " + c.lo->name + " (" + key + " = " + c.lo->texts.front() +
           ") and " + c.hi->name + " (" + key + " = " + c.hi->texts.front() + "), " +
           (c.falling ? "from above to below" : "from below to above") + "; " + key +
           " is not a number, so the runs are placed by index (crossing at index " + fmt("%.4g", c.x) + ")";
  }
  if (!c.found)
    return value + " stays " + (c.all_above ? "above " : "below ") + thr + " over " + key + " = " +
           axis.number(c.x_min) + " to " + axis.text(c.x_max);
  return value + " crosses " + thr + " at " + key + " = " + axis.text(c.x) + " (between " + axis.number(c.x_lo) +
         " and " + axis.text(c.x_hi) + "), " + (c.falling ? "from above to below" : "from below to above");
}

// ---- labels ---------------------------------------------------------------------------------

std::string error_label(const Sweep& s) {
  if (s.error_name == "reference_error") return "|" + s.value.value + " - reference|";
  if (s.error_name == "energy_drift") return "energy drift |E(end) - E(0)| / (|E_kin| + |E_int| + |E_pot|)(0)";
  if (s.error_name == "value") return s.value.text();
  if (s.error_name.rfind("verify.", 0) == 0) return s.error_name.substr(7) + " (verify " + s.verify_problem + ")";
  return s.error_name;
}

std::string cost_label(const Sweep& s) {
  return s.cost_name == "wall_s" ? "wall time per run [s]" : "CPU time per run (user + system) [s]";
}

std::string settings_text(const Sweep& s, const Run& r, const std::string& separator) {
  std::map<std::string, int> uses;
  for (const auto& v : s.varies) ++uses[key_name(v.key)];
  std::string out;
  for (std::size_t j = 0; j < s.varies.size() && j < r.texts.size(); ++j) {
    const std::string name = uses[key_name(s.varies[j].key)] > 1 ? s.varies[j].key : key_name(s.varies[j].key);
    out += (j ? separator : "") + name + " = " + r.texts[j];
  }
  return out;
}

std::vector<const Run*> pareto_runs(const Sweep& s) {
  std::vector<const Run*> out;
  for (const auto& r : s.runs)
    if (r.pareto) out.push_back(&r);
  std::stable_sort(out.begin(), out.end(), [](const Run* a, const Run* b) {
    return a->cost != b->cost ? a->cost < b->cost : a->error < b->error;
  });
  return out;
}

// ---- sweep.csv ------------------------------------------------------------------------------

std::string csv_text(const Sweep& s) {
  // Full precision, SI; empty cells where a run gave no value.
  const auto verify_cols = verify_columns(s);
  std::ostringstream out;
  out << "run";
  for (const auto& v : s.varies) out << "," << csv_cell(v.key) << "," << csv_cell(v.key + "_si");
  out << "," << csv_cell(s.value.value);
  if (!s.reference.empty()) out << ",reference,reference_error";
  out << ",energy_drift";
  for (const auto& m : verify_cols) out << "," << csv_cell("verify." + m);
  out << ",error,pareto,steps,wall_s,cpu_s,max_rss_mib,status";
  for (const auto& e : s.extras) out << "," << e;
  out << "\n";
  for (const auto& r : s.runs) {
    out << run_cell(r);
    for (std::size_t j = 0; j < s.varies.size(); ++j)
      out << "," << csv_cell(r.texts[j]) << "," << (s.axes[j].by_index ? "" : num(r.xs[j]));
    out << "," << (r.ok ? num(r.value) : "");
    if (!s.reference.empty()) out << "," << (r.is_reference ? 1 : 0) << "," << num(r.reference_error);
    out << "," << num(r.energy_drift);
    for (const auto& m : verify_cols) out << "," << num(verify_metric(r, m).value_or(kNaN));
    out << "," << num(r.error) << "," << (r.is_reference || !r.ok ? "" : r.pareto ? "1" : "0") << ","
        << (r.steps >= 0 ? std::to_string(r.steps) : "") << "," << num(r.wall_s) << "," << num(r.cpu_s)
        << "," << fmt("%.1f", r.max_rss_mib) << "," << csv_cell(r.status);
    for (const auto& e : s.extras) out << "," << (r.extras.count(e) ? num(r.extras.at(e)) : "");
    out << "\n";
  }
  return out.str();
}

// ---- sweep.md -------------------------------------------------------------------------------

std::string markdown_text(const Sweep& s) {
  std::ostringstream md;
  std::string keys;
  for (std::size_t j = 0; j < s.varies.size(); ++j) keys += (j ? " × `" : "`") + s.varies[j].key + "`";
  md << "# Sweep: " << s.scenario << ", " << keys << "\n\n";
  md << "```\n" << s.command_line << "\n```\n\n";
  const auto grid = grid_runs(s);
  md << "`" << s.value.text() << "`"
     << (s.value_unit.empty() || s.value_unit == "1" ? "" : " [" + s.value_unit + "]")
     << (s.value.from_verify() ? " from `ejecta verify " + s.verify_problem + "`" : " at the end of each run")
     << ", against ";
  if (s.single_key()) {
    md << "`" << s.varies.front().key << "`";
  } else {
    md << "the grid of ";
    for (std::size_t j = 0; j < s.varies.size(); ++j)
      md << (j ? " × " : "") << "`" << s.varies[j].key << "` (" << s.varies[j].values.size() << ")";
  }
  md << ": " << grid.size() << " runs in " << s.out_dir.string() << "/run_NN/ (console output in run_NN.log)";
  if (s.reference_run) {
    md << "; the reference run (";
    for (std::size_t j = 0; j < s.reference.size(); ++j)
      md << (j ? ", " : "") << s.reference[j].key << " = " << s.reference[j].value;
    md << (s.reference_run->extra ? ") in " + s.reference_run->dir.string() + "/"
                                  : ") is " + s.reference_run->name);
  }
  md << ".\n\n";
  md << "Cost: wall time of each run process as the sweep measured it, and its CPU time (user + system, from "
        "wait4); peak RSS is its ru_maxrss. Energy drift: |E_tot(end) - E_tot(0)| / (|E_kin(0)| + |E_int(0)| + "
        "|E_pot(0)|) from diagnostics.csv.";
  if (!s.reference.empty()) md << " Error vs reference: |" << s.value.value << " - " << s.value.value << "(reference)|.";
  md << " Pareto-optimal: no other run is both cheaper (" << (s.cost_name == "wall_s" ? "wall" : "CPU")
     << " time) and more accurate (" << error_label(s) << ").\n\n";

  const auto verify_cols = verify_columns(s);
  // The check's thresholded metrics (its information-only ones are in sweep.csv and sweep.json).
  std::vector<std::string> shown_verify;
  for (const auto& m : verify_cols)
    if (std::find(s.verify_shown.begin(), s.verify_shown.end(), m) != s.verify_shown.end()) shown_verify.push_back(m);
  md << "| run |";
  for (const auto& v : s.varies) md << " " << md_cell(v.key) << " |";
  if (s.single_key()) md << " " << md_cell(s.varies.front().key) << " [" << (s.axes.front().si_unit.empty() ? "SI" : s.axes.front().si_unit) << "] |";
  md << " " << md_cell(s.value.value) << " |";
  if (!s.reference.empty()) md << " error vs reference |";
  md << " energy drift |";
  for (const auto& m : shown_verify) md << " verify." << md_cell(m) << " |";
  for (const auto& e : s.extras) md << " " << e << " |";
  md << " steps | wall [s] | CPU [s] | peak RSS [MiB] | Pareto | status |\n|---:|";
  for (std::size_t j = 0; j < s.varies.size(); ++j) md << "---|";
  if (s.single_key()) md << "---:|";
  md << "---:|";
  if (!s.reference.empty()) md << "---:|";
  md << "---:|";
  for (std::size_t i = 0; i < shown_verify.size() + s.extras.size(); ++i) md << "---:|";
  md << "---:|---:|---:|---:|---|---|\n";
  for (const auto& r : s.runs) {
    md << "| " << r.name << " |";
    for (std::size_t j = 0; j < s.varies.size(); ++j) md << " " << md_cell(r.texts[j]) << " |";
    if (s.single_key()) md << " " << (s.axes.front().by_index ? "" : fmt("%.6g", r.xs.front())) << " |";
    md << " " << (r.ok ? fmt("%.6g", r.value) : "") << " |";
    if (!s.reference.empty()) md << " " << fmt("%.3g", r.reference_error) << " |";
    md << " " << fmt("%.2e", r.energy_drift) << " |";
    for (const auto& m : shown_verify) md << " " << fmt("%.4g", verify_metric(r, m).value_or(kNaN)) << " |";
    for (const auto& e : s.extras) md << " " << (r.extras.count(e) ? fmt("%.6g", r.extras.at(e)) : "") << " |";
    md << " " << (r.steps >= 0 ? std::to_string(r.steps) : "") << " | " << fmt("%.1f", r.wall_s) << " | "
       << fmt("%.1f", r.cpu_s) << " | " << fmt("%.0f", r.max_rss_mib) << " | " << pareto_cell(r) << " | "
       << md_cell(r.status) << " |\n";
  }
  const auto front = pareto_runs(s);
  md << "\n**Pareto-optimal settings** (" << (s.cost_name == "wall_s" ? "wall" : "CPU") << " time against "
     << error_label(s) << ", cheapest first):";
  if (front.empty()) md << " none (no run gave both a cost and an error).";
  md << "\n\n";
  for (const Run* r : front)
    md << "- " << r->name << ": " << md_cell(settings_text(s, *r)) << " — " << (s.cost_name == "wall_s" ? "wall " : "CPU ")
       << seconds_text(r->cost) << ", error " << fmt("%.3g", r->error) << "\n";
  if (s.reference_run && s.reference_run->ok)
    md << "\nThe reference run (" << s.reference_run->name << ") took " << (s.cost_name == "wall_s" ? "wall " : "CPU ")
       << seconds_text(s.reference_run->cost) << "; its error is 0 by definition, so it is not rated.\n";
  md << "\n" << s.sentence << ".\n";
  if (s.single_key() && s.axes.front().by_index)
    md << "\nThe values of `" << s.varies.front().key
       << "` are not numbers: the crossing and the plot place the runs by index.\n";
  return md.str();
}

// ---- sweep.json -----------------------------------------------------------------------------

json sweep_json(const Sweep& s) {
  const XAxis& a0 = s.axes.front();
  json keys = json::array();
  for (std::size_t j = 0; j < s.varies.size(); ++j)
    keys.push_back({{"key", s.varies[j].key},
                    {"values", s.varies[j].values},
                    {"key_si_unit", s.axes[j].si_unit},
                    {"shown_unit", s.axes[j].by_index ? "" : s.axes[j].unit},
                    {"by_index", s.axes[j].by_index}});
  json j{{"scenario", s.scenario},
         {"command_line", s.command_line},
         {"key", s.varies.front().key},
         {"key_si_unit", a0.si_unit},
         {"shown_unit", a0.by_index ? "" : a0.unit},
         {"by_index", a0.by_index},
         {"keys", keys},
         {"pass", s.value.pass},
         {"value", s.value.value},
         {"value_unit", s.value_unit},
         {"verify", s.verify_problem.empty() ? json(nullptr) : json(s.verify_problem)},
         {"reference", nullptr},
         {"cost", s.cost_name},
         {"error", s.error_name},
         {"error_label", error_label(s)},
         {"runs", json::array()}};
  if (!s.reference.empty()) {
    json settings = json::object();
    for (const auto& r : s.reference) settings[r.key] = r.value;
    j["reference"] = {{"settings", settings},
                      {"run", s.reference_run ? json(s.reference_run->name) : json(nullptr)},
                      {"in_grid", s.reference_run ? json(!s.reference_run->extra) : json(nullptr)},
                      {"value", s.reference_run && s.reference_run->ok ? json(s.reference_run->value) : json(nullptr)}};
  }
  for (const auto& r : s.runs) {
    json e{{"run", r.extra ? json("ref") : json(r.index)}, {"name", r.name}, {"dir", r.dir.string()},
           {"log", r.log.string()}};
    json settings = json::object();
    for (std::size_t k = 0; k < s.varies.size(); ++k) settings[s.varies[k].key] = r.texts[k];
    e["settings"] = settings;
    for (std::size_t k = 0; k < s.varies.size(); ++k) {
      e[s.varies[k].key] = r.texts[k];
      e[s.varies[k].key + "_si"] = s.axes[k].by_index ? json(nullptr) : jnum(r.xs[k]);
    }
    e[s.value.value] = r.ok ? jnum(r.value) : json(nullptr);
    for (const auto& ex : s.extras) e[ex] = r.extras.count(ex) ? json(r.extras.at(ex)) : json(nullptr);
    e["reference"] = r.is_reference;
    e["reference_error"] = jnum(r.reference_error);
    e["energy_drift"] = jnum(r.energy_drift);
    if (!s.verify_problem.empty()) {
      json v = json::object();
      for (const auto& [name, value] : r.verify) v[name] = jnum(value);
      e["verify"] = v;
      e["verify_status"] = r.verify_status.empty() ? json("ok") : json(r.verify_status);
    }
    e["error"] = jnum(r.error);
    e["pareto"] = r.pareto;
    e["steps"] = r.steps >= 0 ? json(r.steps) : json(nullptr);
    e["wall_s"] = jnum(r.wall_s);
    e["cpu_s"] = jnum(r.cpu_s);
    e["max_rss_mib"] = jnum(r.max_rss_mib);
    e["exit_code"] = r.exit_code;
    e["status"] = r.status;
    e["timings_s"] = r.timings;
    j["runs"].push_back(e);
  }
  json front = json::array();
  for (const Run* r : pareto_runs(s)) front.push_back(r->name);
  j["pareto"] = front;
  const Crossing& c = s.crossing;
  j["crossing"] = {{"value", c.found ? json(c.x) : json(nullptr)},
                   {"between", c.found ? json::array({c.x_lo, c.x_hi}) : json(nullptr)},
                   {"threshold", s.threshold},
                   {"direction", c.found ? json(c.falling ? "falling" : "rising") : json(nullptr)},
                   {"text", s.sentence}};
  if (!s.single_key()) j["crossing"] = nullptr;
  return j;
}

// ---- the plots ------------------------------------------------------------------------------

void write_value_plot(const fs::path& png, const Sweep& s) {
  const XAxis& axis = s.axes.front();
  auto shown = [&](double x) { return axis.by_index ? x : axis.shown(x); };
  // One series per combination of the other keys, in grid order.
  std::vector<std::string> group_names;
  std::map<std::string, std::vector<const Run*>> groups;
  for (const Run* r : grid_runs(s)) {
    if (!r->ok || !std::isfinite(r->x)) continue;
    std::string name;
    for (std::size_t j = 1; j < s.varies.size(); ++j) {
      const auto dot = s.varies[j].key.rfind('.');
      name += (j > 1 ? ", " : "") + s.varies[j].key.substr(dot == std::string::npos ? 0 : dot + 1) + " = " + r->texts[j];
    }
    if (!groups.count(name)) group_names.push_back(name);
    groups[name].push_back(r);
  }
  if (group_names.empty()) throw sdk::RuntimeError("no run gave a value to plot");
  const std::string& value = s.value.text();
  core::PlotSpec plot;
  plot.title = value + " against " + s.varies.front().key + ": " + fs::path(s.scenario).filename().string();
  plot.xlabel = axis.label(s.varies.front().key);
  plot.ylabel = value + (s.value_unit.empty() || s.value_unit == "1" ? "" : " [" + s.value_unit + "]");
  double x_lo = HUGE_VAL, x_hi = -HUGE_VAL, y_lo = HUGE_VAL, y_hi = -HUGE_VAL;
  for (const auto& name : group_names) {
    auto runs = groups[name];
    std::stable_sort(runs.begin(), runs.end(), [](const Run* a, const Run* b) { return a->x < b->x; });
    core::LineSeries data;
    data.label = name.empty() ? value : name;
    data.markers = true;
    data.marker_size = 5;
    for (const Run* r : runs) {
      data.x.push_back(shown(r->x));
      data.y.push_back(r->value);
      x_lo = std::min(x_lo, data.x.back()), x_hi = std::max(x_hi, data.x.back());
      y_lo = std::min(y_lo, r->value), y_hi = std::max(y_hi, r->value);
    }
    plot.series.push_back(std::move(data));
  }
  if (s.reference_run && s.reference_run->ok) {
    // Its value dashed across the plot and, where its first key is a number, a star there.
    const Run& rr = *s.reference_run;
    const bool placed = !axis.by_index && !rr.xs.empty() && std::isfinite(rr.xs.front());
    if (placed) x_lo = std::min(x_lo, shown(rr.xs.front())), x_hi = std::max(x_hi, shown(rr.xs.front()));
    core::LineSeries ref;
    ref.label = "reference (" + settings_text(s, rr) + "): " + fmt("%.4g", rr.value);
    ref.linestyle = "--";
    ref.color = "0.4";
    ref.x = {x_lo, x_hi};
    ref.y = {rr.value, rr.value};
    plot.series.push_back(ref);
    if (placed) {
      core::LineSeries star;
      star.markers = true;
      star.marker = "*";
      star.marker_size = 14;
      star.linestyle = "none";
      star.color = "0.4";
      star.x = {shown(rr.xs.front())};
      star.y = {rr.value};
      plot.series.push_back(star);
    }
  }
  if (s.single_key()) {
    core::LineSeries level;
    level.label = "threshold " + fmt("%.4g", s.threshold);
    level.linestyle = "--";
    level.color = "0.5";
    level.x = {x_lo, x_hi};
    level.y = {s.threshold, s.threshold};
    plot.series.push_back(level);
    const Crossing& c = s.crossing;
    if (c.found) {
      // A dotted vertical line through the data's range (the marker alone is too small to
      // find), with a marker where it meets the threshold.
      core::LineSeries drop;
      drop.label = "crossing at " + (axis.by_index ? "index " + fmt("%.4g", c.x) : axis.text(c.x));
      drop.linestyle = ":";
      drop.color = "tab:red";
      drop.x = {shown(c.x), shown(c.x)};
      drop.y = {std::min(y_lo, s.threshold), std::max(y_hi, s.threshold)};
      core::LineSeries mark;
      mark.markers = true;
      mark.color = "tab:red";
      mark.x = {shown(c.x)};
      mark.y = {s.threshold};
      plot.series.push_back(drop);
      plot.series.push_back(mark);
    }
  }
  core::write_line_plot(png, plot);
}

void write_pareto_plot(const fs::path& png, const Sweep& s) {
  std::vector<const Run*> rated;
  for (const auto& r : s.runs)
    if (!r.is_reference && r.ok && std::isfinite(r.cost) && r.cost > 0 && std::isfinite(r.error)) rated.push_back(&r);
  if (rated.empty()) throw sdk::RuntimeError("no run gave both a cost and an error to plot");
  // Logarithmic axes where the values span a decade or more (a zero error: symlog), else linear:
  // a narrow range on a log axis gets unreadable ticks.
  double c_lo = HUGE_VAL, c_hi = 0.0, e_lo = HUGE_VAL, e_hi = 0.0;
  for (const Run* r : rated) {
    c_lo = std::min(c_lo, r->cost), c_hi = std::max(c_hi, r->cost);
    if (r->error > 0) e_lo = std::min(e_lo, r->error);
    e_hi = std::max(e_hi, r->error);
  }
  const bool any_zero = std::any_of(rated.begin(), rated.end(), [](const Run* r) { return !(r->error > 0); });
  core::PlotSpec plot;
  plot.title = "Cost against error: " + fs::path(s.scenario).filename().string() + " (" +
               std::to_string(rated.size()) + " settings; Pareto-optimal in red)";
  plot.xlabel = cost_label(s);
  plot.ylabel = error_label(s);
  plot.xscale = c_hi >= 10.0 * c_lo ? core::AxisScale::log : core::AxisScale::linear;
  plot.yscale = !(e_hi >= 10.0 * e_lo) ? core::AxisScale::linear
                : any_zero             ? core::AxisScale::symlog
                                       : core::AxisScale::log;
  plot.width_px = 1300;
  plot.height_px = 850;
  core::LineSeries others;
  others.label = "other settings (see sweep.md)";
  others.markers = true;
  others.marker_size = 6;
  others.linestyle = "none";
  others.color = "0.55";
  for (const Run* r : rated)
    if (!r->pareto) {
      others.x.push_back(r->cost);
      others.y.push_back(r->error);
    }
  const auto front = pareto_runs(s);
  core::LineSeries stairs;  // the front as a staircase: cheaper settings are worse up to the next one
  stairs.linestyle = "--";
  stairs.color = "tab:red";
  core::LineSeries optimal;
  optimal.label = "Pareto-optimal";
  optimal.markers = true;
  optimal.marker = "D";
  optimal.marker_size = 8;
  optimal.linestyle = "none";
  optimal.color = "tab:red";
  for (std::size_t k = 0; k < front.size(); ++k) {
    if (k > 0) {
      stairs.x.push_back(front[k]->cost);
      stairs.y.push_back(front[k - 1]->error);
    }
    stairs.x.push_back(front[k]->cost);
    stairs.y.push_back(front[k]->error);
    optimal.x.push_back(front[k]->cost);
    optimal.y.push_back(front[k]->error);
    optimal.point_labels.push_back(front[k]->name + ": " + settings_text(s, *front[k]));
  }
  if (!others.x.empty()) plot.series.push_back(others);
  if (stairs.x.size() > 1) plot.series.push_back(stairs);
  plot.series.push_back(optimal);
  if (s.reference_run && s.reference_run->ok && std::isfinite(s.reference_run->cost)) {
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    for (const Run* r : rated) lo = std::min(lo, r->error), hi = std::max(hi, r->error);
    core::LineSeries ref;
    ref.label = "reference run (" + settings_text(s, *s.reference_run) + "): " + seconds_text(s.reference_run->cost);
    ref.linestyle = ":";
    ref.color = "0.3";
    ref.x = {s.reference_run->cost, s.reference_run->cost};
    ref.y = {lo, hi};
    plot.series.push_back(ref);
  }
  core::write_line_plot(png, plot);
}

}  // namespace ejecta::cli::sweep
