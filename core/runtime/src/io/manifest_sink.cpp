#include <nlohmann/json.hpp>
#include <omp.h>

#include "ejecta/core/io/atomic_file.hpp"
#include "ejecta/core/io/sinks.hpp"
#include "ejecta/core/plugin_loader.hpp"
#include "ejecta/core/simulation.hpp"
#include "ejecta/sdk/abi.hpp"
#include "ejecta/sdk/octree.hpp"
#include "ejecta/sdk/sdk_build.hpp"

namespace ejecta::io {

std::string code_version() { return std::string("ejecta " EJECTA_VERSION_STRING " (git " EJECTA_GIT_REVISION ")"); }

ManifestSink::ManifestSink(core::Simulation& sim, RunContext context) : sim_(sim), ctx_(std::move(context)) {
  sim_.bus().subscribe<core::RunStarted>([this](const core::RunStarted& e) {
    write(e.restarted ? "running (restarted)" : "running", nullptr);
  });
  sim_.bus().subscribe<core::StepEnded>([this](const core::StepEnded& e) {
    last_ = e.step;
    if (e.step.step > 0) particle_updates_ += e.active, own_step_updates_ += e.own_step_updates;
  });
  sim_.bus().subscribe<core::RunEnded>([this](const core::RunEnded& e) {
    write(e.interrupted ? "interrupted" : e.ok ? "finished" : "failed", &e);
  });
}

void ManifestSink::write(const std::string& status, const core::RunEnded* end) const {
  using json = nlohmann::json;
  json j;
  j["code"] = "ejecta";
  j["version"] = EJECTA_VERSION_STRING;
  j["git_revision"] = EJECTA_GIT_REVISION;
  j["plugin_abi"] = std::to_string(EJECTA_ABI_MAJOR) + "." + std::to_string(EJECTA_ABI_MINOR);
  j["build_fingerprint"] = EJECTA_BUILD_FINGERPRINT;
  j["status"] = status;
  j["command_line"] = ctx_.command_line;
  j["scenario"] = ctx_.scenario_path;
  j["resolved_scenario"] = "resolved.yaml";
  j["threads"] = ctx_.threads > 0 ? ctx_.threads : omp_get_max_threads();
  j["particles"] = sim_.store().size();
  // What the initial conditions made of each body (not on a restart: nothing was placed).
  const auto& placements = sim_.placements();
  const auto& sc = sim_.scenario();
  if (placements.size() == sc.bodies.size()) {
    j["bodies"] = json::array();
    for (std::size_t b = 0; b < sc.bodies.size(); ++b) {
      const core::BodySpec& body = sc.bodies[b];
      const auto n = placements[b].positions.size();
      json e = {{"name", body.name}, {"placer", body.placer.name}, {"nodes", n},
                {"node_mass", n ? body.mass() / static_cast<double>(n) : 0.0}, {"mass", body.mass()},
                {"spacing", placements[b].spacing}, {"hydrostatic", core::hydrostatic_name(body.hydrostatic)},
                {"relax", body.relax}};
      if (body.structure) e["central_pressure"] = body.structure->central_pressure;
      j["bodies"].push_back(e);
    }
    if (sc.impact)
      j["impact"] = {{"target", sc.bodies[sc.impact->target].name}, {"impactor", sc.bodies[sc.impact->impactor].name},
                     {"node_mass_ratio", sim_.impact_node_mass_ratio()}, {"count_matched", sc.impact->match_node_mass}};
  }
  j["components"] = json::array();
  for (const auto& c : sim_.used_components())
    j["components"].push_back({{"kind", c.kind}, {"name", c.name}, {"version", c.version}, {"library", c.library}});
  // Every plugin library the process loaded: a scene loads only those whose components it
  // names (a Sod tube loads no gravity library, an N-body run no EOS).
  j["libraries"] = json::array();
  for (const auto& lib : sim_.loader().loaded())
    j["libraries"].push_back({{"path", lib->path.string()}, {"plugin", lib->plugin_name}, {"version", lib->plugin_version}});
  j["fields"] = json::array();
  for (const auto& f : sim_.store().fields())
    j["fields"].push_back({{"name", f.name}, {"dataset", f.output_name},
                           {"bytes", sim_.store().size() * sizeof(double) * static_cast<std::size_t>(sdk::components(f.type))}});
  j["memory_bytes"] = sim_.store().bytes();
  j["approximations"] = sim_.approximations();
  if (!ctx_.restart_from.empty()) {
    // What the continuation changed, each allowed key with both values (restart_check.hpp).
    json changed = json::array();
    for (const auto& [key, before, now] : ctx_.restart_changes)
      changed.push_back({{"key", key}, {"checkpoint", before}, {"now", now}});
    j["restart"] = {{"from", ctx_.restart_from}, {"changed", changed}};
  }
  j["timings_s"] = sim_.timings();
  j["steps"] = last_.step;
  j["timesteps"] = sim_.scenario().run.string("timesteps");
  // Particles whose rates were computed, summed over this process's steps (a restarted run
  // counts from its restart).
  j["particle_updates"] = particle_updates_;
  // Global steps: the updates had every particle taken its own step (no power-of-two rounding,
  // no limiter), and how many times fewer that is: the most individual steps could buy.
  if (sim_.scenario().run.string("timesteps") == "global" && own_step_updates_ > 0)
    j["own_steps_bound"] = {{"particle_updates", own_step_updates_},
                            {"fewer_updates", static_cast<double>(particle_updates_) / own_step_updates_}};
  // The one spatial index: how often it was built and refitted, how often the store was
  // re-sorted into its Morton order, and every tree this process built (the index's builds
  // and any a component made of its own, which should be none).
  j["spatial_index"] = {{"builds", sim_.index_builds()},
                        {"refits", sim_.index_refits()},
                        {"store_resorts", sim_.resorts()},
                        {"trees_built_by_process", sdk::Octree::builds()}};
  if (end) {
    j["end"] = {{"step", end->step.step}, {"time", end->step.time}, {"reason", end->reason}};
  }
  write_text_atomic(sim_.output_dir() / "manifest.json", j.dump(2) + "\n");
  if (end) ended_ = true;
}

void ManifestSink::record_failure(const std::string& reason) const {
  if (ended_) return;
  const core::RunEnded ended{sim_, last_, reason, false};
  write("failed", &ended);
}

Sinks attach_sinks(core::Simulation& sim, const RunContext& context) {
  Sinks s;
  s.snapshots = std::make_unique<SnapshotSink>(sim);
  s.diagnostics = std::make_unique<DiagnosticsSink>(sim);
  s.analysis = std::make_unique<AnalysisSink>(sim);
  s.progress = std::make_unique<ProgressSink>(sim, context.progress);
  s.manifest = std::make_unique<ManifestSink>(sim, context);
  s.checkpoints = std::make_unique<CheckpointSink>(sim);  // last: sees what the others added
  return s;
}

}  // namespace ejecta::io
