#pragma once
// Analysis passes (kind "analysis"): measurements of the state, such as the bound mass of the
// seed's question. A scenario names them in its `analysis:` section, keyed by name, each with a
// cadence (`at: start|end|both`, `every_steps: N`, `every_time: T`); `ejecta analyze SNAPSHOT
// --pass NAME` runs one on any snapshot. The core writes what a pass returns: its values into
// the diagnostics series (a column "<pass>.<value>") and <output>/analysis/<pass>.json and .csv,
// each table into <output>/analysis/<pass>.<table>.NNNN.csv, and each warning into the log.
#include <map>
#include <string>
#include <vector>

#include "ejecta/sdk/component.hpp"
#include "ejecta/sdk/units.hpp"

namespace ejecta::sdk {

struct AnalysisValue {
  std::string name;  // snake_case, becomes a diagnostics column "<pass>.<name>"
  double value = 0.0;
  Dimension dimension;
};

// A table of numbers (fragment masses, radial bins), one row per entry; SI units, named by
// `dimensions` (one per column) in the CSV header.
struct AnalysisTable {
  std::string name;  // snake_case: the file is <pass>.<name>.NNNN.csv
  std::vector<std::string> columns;
  std::vector<Dimension> dimensions;
  std::vector<std::vector<double>> rows;
};

struct AnalysisResult {
  std::vector<AnalysisValue> values;
  std::vector<AnalysisTable> tables;
  std::vector<std::string> warnings;  // logged at warning level and kept in <pass>.json
};

// What a pass is told besides the store.
struct AnalysisContext {
  StepInfo step;
  SceneInfo scene;
};

// Values a pass carries across a checkpoint (a reference state, a count).
using AnalysisState = std::map<std::string, double>;

class EJECTA_API Analysis : public Component {
 public:
  static constexpr const char* kind = "analysis";
  ~Analysis() override;
  // The initial state (t = 0), once, before the first analyse(): a pass that measures change
  // since the start (conservation) records its reference here. A run calls it after setup;
  // `ejecta analyze` with the run's first snapshot.
  virtual void begin(const ParticleStore& /*store*/, const AnalysisContext& /*context*/) {}
  // Measures the state. The pass may write the fields it declared (a "bound" flag that the
  // next snapshot carries) and nothing else.
  virtual AnalysisResult analyse(ParticleStore& store, const AnalysisContext& context) = 0;
  // The names of the values analyse() returns, so that a scenario naming one (a stop condition)
  // is checked before anything runs. Empty: not declared, not checked.
  virtual std::vector<std::string> value_names() const { return {}; }
  // State carried through a checkpoint, restored before the continued run's first analyse().
  virtual AnalysisState save() const { return {}; }
  virtual void restore(const AnalysisState& /*state*/) {}
};

}  // namespace ejecta::sdk
