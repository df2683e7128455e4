#include <algorithm>
#include <chrono>
#include <cstdio>
#include <sstream>

#include "ejecta/core/io/atomic_file.hpp"
#include "ejecta/core/io/sinks.hpp"
#include "ejecta/core/scenario.hpp"
#include "ejecta/core/simulation.hpp"

namespace ejecta::io {

namespace {
// active: particles whose rates were computed in the step; bin_min, bin_max: the time bins in
// use after it (individual steps; 0 with global steps).
const char* kHeader = "step,time,dt,e_kin,e_int,e_pot,e_tot,px,py,pz,lx,ly,lz,limited_by,active,bin_min,bin_max";

double wall_now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

DiagnosticsSink::DiagnosticsSink(core::Simulation& sim) : sim_(sim) {
  every_ = sim_.scenario().output.integer("diagnostics_every");
  sim_.bus().subscribe<core::StepEnded>([this](const core::StepEnded& e) {
    if (e.step.step % every_ != 0 && e.step.step != 0) return;
    const auto& t = e.totals;
    std::ostringstream row;
    row << e.step.step;
    for (double v : {e.step.time, e.step.dt, t.e_kin, t.e_int, t.e_pot, t.e_tot(), t.p[0], t.p[1], t.p[2], t.l[0],
                     t.l[1], t.l[2]})
      row << ',' << core::format_real(v);
    row << ',' << e.limited_by << ',' << e.active << ',' << e.bin_min << ',' << e.bin_max;
    rows_.push_back(row.str());
    last_row_step_ = e.step.step;
    analysis_rows_.emplace_back();
    flush(false);
  });
  sim_.bus().subscribe<core::AnalysisDone>([this](const core::AnalysisDone& e) {
    // A pass that ran on a step without a row (diagnostics_every > 1) is in analysis/PASS.csv only.
    if (rows_.empty() || e.step.step != last_row_step_) return;
    for (const auto& v : e.result.values) {
      const std::string col = e.pass + "." + v.name;
      auto it = std::find(analysis_columns_.begin(), analysis_columns_.end(), col);
      const std::size_t k = static_cast<std::size_t>(it - analysis_columns_.begin());
      if (it == analysis_columns_.end()) analysis_columns_.push_back(col);
      analysis_rows_.back().push_back({k, v.value});
    }
  });
  sim_.bus().subscribe<core::Restored>([this](const core::Restored& e) {
    // Rows up to the checkpoint come back from the checkpoint, so the file reads as if the
    // run had never stopped.
    rows_.clear();
    analysis_rows_.clear();
    analysis_columns_.clear();
    auto it = e.state.texts.find("diagnostics_rows");
    if (it == e.state.texts.end()) return;
    std::istringstream in(it->second);
    for (std::string line; std::getline(in, line);)
      if (!line.empty()) {
        rows_.push_back(line);
        analysis_rows_.emplace_back();
      }
    if (!rows_.empty()) last_row_step_ = std::stoll(rows_.back().substr(0, rows_.back().find(',')));
    if (auto cols = e.state.texts.find("diagnostics_analysis"); cols != e.state.texts.end()) {
      std::istringstream cin(cols->second);
      std::string line;
      if (std::getline(cin, line)) {
        std::istringstream names(line);
        for (std::string c; std::getline(names, c, ',');) analysis_columns_.push_back(c);
      }
      std::size_t r = 0;
      while (std::getline(cin, line) && r < analysis_rows_.size()) {
        std::istringstream cells(line);
        for (std::string cell; std::getline(cells, cell, ' ');) {
          const auto colon = cell.find(':');
          if (colon == std::string::npos) continue;
          analysis_rows_[r].push_back({std::stoul(cell.substr(0, colon)), std::stod(cell.substr(colon + 1))});
        }
        ++r;
      }
    }
  });
  sim_.bus().subscribe<core::CheckpointDue>([this](const core::CheckpointDue& e) {
    std::string rows;
    for (const auto& r : rows_) rows += r + "\n";
    e.state.texts["diagnostics_rows"] = rows;
    std::ostringstream cols;
    for (std::size_t k = 0; k < analysis_columns_.size(); ++k) cols << (k ? "," : "") << analysis_columns_[k];
    cols << "\n";
    for (const auto& r : analysis_rows_) {
      for (const auto& [k, v] : r) cols << k << ':' << core::format_real(v) << ' ';
      cols << "\n";
    }
    e.state.texts["diagnostics_analysis"] = cols.str();
    flush(true);
  });
  sim_.bus().subscribe<core::SnapshotDue>([this](const core::SnapshotDue&) { flush(true); });
  sim_.bus().subscribe<core::RunEnded>([this](const core::RunEnded&) { flush(true); });
}

std::string DiagnosticsSink::csv() const {
  std::ostringstream out;
  out << kHeader;
  for (const auto& c : analysis_columns_) out << ',' << c;
  out << '\n';
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    out << rows_[r];
    std::vector<std::string> cells(analysis_columns_.size());
    for (const auto& [k, v] : analysis_rows_[r]) cells[k] = core::format_real(v);
    for (const auto& c : cells) out << ',' << c;
    out << '\n';
  }
  return out.str();
}

void DiagnosticsSink::flush(bool force) {
  const double now = wall_now();
  if (!force && now - last_flush_ < 10.0) return;
  last_flush_ = now;
  write_text_atomic(sim_.output_dir() / "diagnostics.csv", csv());
}

}  // namespace ejecta::io
