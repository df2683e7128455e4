#include <cstdio>

#include "ejecta/core/io/checkpoint.hpp"
#include "ejecta/core/io/sinks.hpp"
#include "ejecta/core/simulation.hpp"
#include "ejecta/sdk/log.hpp"

namespace ejecta::io {

CheckpointSink::CheckpointSink(core::Simulation& sim) : sim_(sim) {
  // Subscribed after the other sinks, so their additions to the state are in (attach_sinks).
  sim_.bus().subscribe<core::CheckpointDue>([this](const core::CheckpointDue& e) {
    char name[64];
    std::snprintf(name, sizeof name, "checkpoint_%08lld.h5", static_cast<long long>(e.step.step));
    const auto path = sim_.output_dir() / name;
    write_checkpoint(path, sim_.store(), e.state);
    written_.push_back(path);
    const auto keep = static_cast<std::size_t>(sim_.scenario().run.integer("checkpoint_keep"));
    while (written_.size() > keep) {
      std::error_code ec;
      std::filesystem::remove(written_.front(), ec);
      written_.erase(written_.begin());
    }
    sdk::log::info("checkpoint " + path.string() + " (step " + std::to_string(e.step.step) + ")");
  });
}

}  // namespace ejecta::io
