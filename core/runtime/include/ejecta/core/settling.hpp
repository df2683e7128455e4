#pragma once
// Settling (bodies.NAME.relax), the initial-conditions stage's last part: a body alone, at rest
// at the origin, with the scene's physics and timestep criteria, its velocities damped with
// tau = relax_damping clock times, for `relax` clock times (the body's gravity time
// (G rho_bar)^-1/2, seed A1, or its sound-crossing time 2R / c_s). Each runs as a Simulation of
// its own, driven by a Scheduler, with its own sinks into <output>/relax/NAME, so the settling
// can be inspected. The Scheduler runs it before the main run's first step; the Simulation only
// receives the settled states (Simulation::build_initial_conditions), so it knows nothing of
// schedulers or sinks.
#include <cstddef>

#include "ejecta/core/io/run_context.hpp"
#include "ejecta/core/simulation.hpp"

namespace ejecta::core {

// The settled state of body b of `main`'s scenario; its run's output goes to
// main.output_dir()/relax/NAME, its progress and manifest as `context` says.
SettledBody settle_body(Simulation& main, std::size_t b, const io::RunContext& context);

}  // namespace ejecta::core
