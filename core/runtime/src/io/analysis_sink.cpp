#include <algorithm>

#include "ejecta/core/io/sinks.hpp"
#include "ejecta/core/simulation.hpp"

namespace ejecta::io {

AnalysisSink::AnalysisSink(core::Simulation& sim) : sim_(sim) {
  sim_.bus().subscribe<core::AnalysisDone>(
      [this](const core::AnalysisDone& e) { output(e.pass).add(e.step, e.result); });
  sim_.bus().subscribe<core::CheckpointDue>([this](const core::CheckpointDue& e) {
    for (std::size_t k = 0; k < passes_.size(); ++k)
      e.state.texts["analysis_records." + passes_[k]] = outputs_[k]->state_json();
  });
  sim_.bus().subscribe<core::Restored>([this](const core::Restored& e) {
    const std::string prefix = "analysis_records.";
    for (auto it = e.state.texts.lower_bound(prefix); it != e.state.texts.end() && it->first.starts_with(prefix); ++it)
      output(it->first.substr(prefix.size())).restore(it->second);
  });
}

AnalysisOutput& AnalysisSink::output(const std::string& pass) {
  const auto it = std::find(passes_.begin(), passes_.end(), pass);
  if (it != passes_.end()) return *outputs_[static_cast<std::size_t>(it - passes_.begin())];
  passes_.push_back(pass);
  outputs_.push_back(std::make_unique<AnalysisOutput>(sim_.output_dir() / "analysis", pass));
  return *outputs_.back();
}

}  // namespace ejecta::io
