#include <algorithm>

#include "ejecta/core/io/sinks.hpp"
#include "ejecta/core/simulation.hpp"
#include "ejecta/sdk/log.hpp"
#include "ejecta/sdk/sdk_build.hpp"

namespace ejecta::io {

namespace {
// A cube holding every particle with a 5 % margin, and the shift that puts it at [0, L]^3:
// yt's SWIFT frontend takes the domain as [0, BoxSize] and drops particles outside it.
void fit_box(const sdk::ParticleStore& store, SnapshotInfo& info) {
  const auto x = store.get(sdk::field::position);
  if (x.n == 0) {
    info.box_size = 1.0;
    return;
  }
  double lo[3] = {x.x[0], x.y[0], x.z[0]}, hi[3] = {x.x[0], x.y[0], x.z[0]};
  const double* c[3] = {x.x, x.y, x.z};
  for (int k = 0; k < 3; ++k)
    for (std::size_t i = 0; i < x.n; ++i) {
      lo[k] = std::min(lo[k], c[k][i]);
      hi[k] = std::max(hi[k], c[k][i]);
    }
  double side = 0;
  for (int k = 0; k < 3; ++k) side = std::max(side, hi[k] - lo[k]);
  side = side > 0 ? 1.05 * side : 1.0;
  info.box_size = side;
  for (int k = 0; k < 3; ++k) info.shift[k] = 0.5 * side - 0.5 * (lo[k] + hi[k]);
}
}  // namespace

std::string code_version();  // manifest_sink.cpp

SnapshotSink::SnapshotSink(core::Simulation& sim) : sim_(sim) {
  sim_.bus().subscribe<core::Restored>([this](const core::Restored& e) {
    // Snapshots written before the checkpoint stay in the time series.
    written_.clear();
    const auto& ints = e.state.integers;
    const auto n = ints.count("snapshot_index") ? ints.at("snapshot_index") : 0;
    for (std::int64_t k = 0; k < n; ++k) {
      const auto key = "snapshot_time." + std::to_string(k);
      if (e.state.reals.count(key)) written_.push_back({snapshot_file_name(k), e.state.reals.at(key)});
    }
  });
  sim_.bus().subscribe<core::CheckpointDue>([this](const core::CheckpointDue& e) {
    for (std::size_t k = 0; k < written_.size(); ++k)
      e.state.reals["snapshot_time." + std::to_string(k)] = written_[k].time;
  });
  sim_.bus().subscribe<core::SnapshotDue>([this](const core::SnapshotDue& e) {
    const std::string name = snapshot_file_name(e.index);
    SnapshotInfo info;
    info.time = e.step.time;
    info.step = e.step.step;
    info.index = e.index;
    info.code_version = code_version();
    info.scenario_yaml = sim_.scenario().resolved_yaml;
    info.scene = sim_.scene();
    fit_box(sim_.store(), info);
    write_snapshot(sim_.output_dir() / name, sim_.store(), info);
    // Keep the series in index order; a restart may rewrite an index, and then (and at the
    // first snapshot of a run or a continuation) the file is written whole, else appended to.
    const bool rewound = static_cast<std::size_t>(e.index) < written_.size();
    if (rewound) written_.resize(static_cast<std::size_t>(e.index));
    written_.push_back({name, e.step.time});
    const std::filesystem::path series = sim_.output_dir() / "snapshots.xmf";
    if (rewound || !series_whole_) write_time_series_xdmf(series, written_, sim_.store());
    else append_time_series_xdmf(series, written_, sim_.store());
    series_whole_ = true;
    sdk::log::debug("wrote " + name);
  });
}

}  // namespace ejecta::io
