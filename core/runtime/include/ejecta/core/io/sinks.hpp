#pragma once
// The sinks that subscribe to a run's I/O bus. Each owns one kind of output; attach_sinks()
// subscribes the standard set. All files are written atomically (atomic_file.hpp).
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "ejecta/core/events.hpp"
#include "ejecta/core/io/analysis_output.hpp"
#include "ejecta/core/io/run_context.hpp"
#include "ejecta/core/io/snapshot.hpp"

namespace ejecta::core {
class Simulation;
}

namespace ejecta::io {

// snapshot_NNNN.h5 + .xmf on SnapshotDue, and snapshots.xmf (the run as a time series).
class SnapshotSink {
 public:
  explicit SnapshotSink(core::Simulation& sim);
 private:
  core::Simulation& sim_;
  std::vector<SnapshotRecord> written_;
  bool series_whole_ = false;  // snapshots.xmf written whole by this run: later snapshots append
};

// diagnostics.csv: step,time,dt,e_kin,e_int,e_pot,e_tot,px,py,pz,lx,ly,lz,limited_by, then one
// column per analysis value. Rows are kept in memory and the file is rewritten atomically at
// every snapshot, checkpoint and the end, and at most every 10 s of wall time.
class DiagnosticsSink {
 public:
  explicit DiagnosticsSink(core::Simulation& sim);
  std::string csv() const;
 private:
  void flush(bool force);
  core::Simulation& sim_;
  std::vector<std::string> rows_;
  std::vector<std::string> analysis_columns_;
  std::vector<std::vector<std::pair<std::size_t, double>>> analysis_rows_;  // per row
  std::int64_t every_ = 1;
  std::int64_t last_row_step_ = -1;  // the step of rows_.back()
  double last_flush_ = -1e300;
};

// <output>/analysis/<pass>.json, .csv and table files (analysis_output.hpp) on AnalysisDone;
// the records travel in checkpoints, so a continued run's files hold the whole run.
class AnalysisSink {
 public:
  explicit AnalysisSink(core::Simulation& sim);
 private:
  AnalysisOutput& output(const std::string& pass);
  core::Simulation& sim_;
  std::vector<std::unique_ptr<AnalysisOutput>> outputs_;
  std::vector<std::string> passes_;
};

// checkpoint_SSSSSSSS.h5 on CheckpointDue, keeping the latest `checkpoint_keep`.
class CheckpointSink {
 public:
  explicit CheckpointSink(core::Simulation& sim);
 private:
  core::Simulation& sim_;
  std::vector<std::filesystem::path> written_;
};

// One progress line every output.progress_interval seconds: step, t, dt, criterion, ETA.
// On a terminal the line is rewritten in place; otherwise plain lines.
class ProgressSink {
 public:
  ProgressSink(core::Simulation& sim, bool enabled);
 private:
  core::Simulation& sim_;
  bool enabled_, tty_;
  double last_print_ = -1e300;
  double start_time_ = -1;  // simulated time of the first step this process saw
};

// manifest.json at the start and the end: version, git revision, scenario, plugins and
// components with versions, allocated fields, approximations, threads, timings.
class ManifestSink {
 public:
  ManifestSink(core::Simulation& sim, RunContext context);
  void write(const std::string& status, const core::RunEnded* end) const;
  // For a failure the scheduler did not report (one before its first step, or a sink that could
  // not write then): records it, at the last completed step, unless the manifest already holds
  // how the run ended. The scheduler's own report names the failing step; a second write here
  // would overwrite it.
  void record_failure(const std::string& reason) const;
 private:
  core::Simulation& sim_;
  RunContext ctx_;
  sdk::StepInfo last_;          // the last completed step (its number is the manifest's "steps")
  mutable bool ended_ = false;  // an end (finished or failed) is in manifest.json
  std::int64_t particle_updates_ = 0;
  double own_step_updates_ = 0;  // StepEnded::own_step_updates, summed
};

struct Sinks {
  std::unique_ptr<SnapshotSink> snapshots;
  std::unique_ptr<DiagnosticsSink> diagnostics;
  std::unique_ptr<AnalysisSink> analysis;
  std::unique_ptr<CheckpointSink> checkpoints;
  std::unique_ptr<ProgressSink> progress;
  std::unique_ptr<ManifestSink> manifest;
};
Sinks attach_sinks(core::Simulation& sim, const RunContext& context);

}  // namespace ejecta::io
