#pragma once
// The files of one analysis pass (sdk/analysis.hpp), in one folder (a run's <output>/analysis,
// or `ejecta analyze --out`):
//   <pass>.json                 {"pass", "units": {value: SI unit}, "records": [ one per run:
//                               {"step", "time", <value>: number ..., "warnings": [...],
//                               "tables": {table: file}} ]}
//   <pass>.csv                  step,time,<value>... one row per run of the pass
//   <pass>.<table>.NNNN.csv     each table of run NNNN (0, 1, ...), header "column [unit]"
// Every file is rewritten atomically after each run, so a reader never sees half of one.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "ejecta/sdk/analysis.hpp"

namespace ejecta::io {

// One run's record as <pass>.json holds it, for a result written nowhere (table files null).
std::string analysis_record(const sdk::StepInfo& step, const sdk::AnalysisResult& result);

class AnalysisOutput {
 public:
  AnalysisOutput(std::filesystem::path dir, std::string pass);
  ~AnalysisOutput();
  // Records one run of the pass and rewrites the files; returns the run's record as JSON text.
  std::string add(const sdk::StepInfo& step, const sdk::AnalysisResult& result);
  // The whole <pass>.json document (kept in checkpoints, so a continued run appends), and back.
  std::string state_json() const;
  void restore(const std::string& state_json);

 private:
  struct Document;  // the <pass>.json document (units, records), held as JSON
  void write() const;
  std::filesystem::path dir_;
  std::string pass_;
  std::unique_ptr<Document> doc_;
};

}  // namespace ejecta::io
