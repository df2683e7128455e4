// Settling runs (settling.hpp).
#include "ejecta/core/settling.hpp"

#include "ejecta/core/interrupt.hpp"

#include <cmath>
#include <filesystem>

#include "ejecta/core/io/sinks.hpp"
#include "ejecta/core/problems.hpp"
#include "ejecta/core/scenario.hpp"
#include "ejecta/core/scheduler.hpp"
#include "ejecta/sdk/constants.hpp"
#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/format.hpp"
#include "ejecta/sdk/log.hpp"

namespace ejecta::core {

namespace field = sdk::field;

SettledBody settle_body(Simulation& main, std::size_t b, const io::RunContext& context) {
  const Scenario& scenario = main.scenario();
  const BodySpec& body = scenario.bodies[b];
  Scenario sub = scenario;
  BodySpec alone = body;
  alone.position.setZero();
  alone.velocity.setZero();
  alone.relax = 0;
  sub.bodies = {alone};
  sub.impact.reset();
  sub.analyses.clear();
  sub.reference_body = 0;
  // The clock: the body's gravity time (G rho_bar)^-1/2 (seed A1) or its sound-crossing time
  // 2R / c_s at the mean density and the body's internal energy.
  double clock = 1.0 / std::sqrt(sdk::constants::G * body.density);
  std::string clock_name = "gravity";
  if (body.relax_sound_clock) {
    double p = 0, c = 0;
    main.eos()[body.material]->evaluate_one(body.density, body.internal_energy, p, c);
    if (!(c > 0)) {
      ProblemList problems;
      problems.add(body.where, "bodies." + body.name + ".relax_clock: the sound speed at the mean density is " +
                                   format_real(c) + " m/s; use relax_clock: gravity");
      problems.add_source(scenario.source.string(), scenario.source_text);
      throw ScenarioError(problems);
    }
    clock = 2.0 * body.radius / c;
    clock_name = "sound-crossing";
  }
  const double duration = body.relax * clock, tau = body.relax_damping * clock;
  sub.run.set("end_time", duration);
  sub.run.set("checkpoint_every", std::int64_t{0});
  sub.run.set("max_steps", std::int64_t{1000000000});  // run.max_steps is the main run's
  sub.output.set("directory", (main.output_dir() / "relax" / body.name).string());
  sub.output.set("snapshot_every", sdk::ParamValue{});
  sub.source = scenario.source;
  sdk::log::info("body " + body.name + ": settling alone for " + format_real(body.relax) + " " + clock_name +
                 " times (" + sdk::format_number(duration) + " s), damping time " + sdk::format_number(tau) + " s -> " +
                 sub.output.string("directory"));

  Simulation sim(std::move(sub), main.loader());
  std::filesystem::create_directories(sim.output_dir());
  io::RunContext ctx = context;
  ctx.command_line += (ctx.command_line.empty() ? "" : " ") + std::string("(settling of bodies.") + body.name + ")";
  io::Sinks sinks = io::attach_sinks(sim, ctx);
  Scheduler scheduler(sim);
  scheduler.set_damping(tau);
  const RunResult r = scheduler.run();
  if (r.signal != 0)
    throw RunInterrupted(r.signal, "interrupted by " + signal_name(r.signal) + " while bodies." + body.name +
                                       " was settling (relax): a settling run is not continued from a checkpoint; "
                                       "run the scenario again");

  const auto& st = sim.store();
  const auto x = st.vec3(field::position.name);
  const auto v = st.vec3(field::velocity.name);
  const auto m = st.real(field::mass.name);
  SettledBody out;
  double mass = 0, ek = 0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < st.size(); ++i) {
    mass += m[i];
    com += m[i] * x[i];
    ek += 0.5 * m[i] * v[i].squaredNorm();
  }
  com /= mass;
  for (std::size_t i = 0; i < st.size(); ++i) out.positions.push_back(x[i] - com);
  for (const auto& f : st.fields())
    if (f.type == sdk::FieldType::real && f.name != field::mass.name) {
      const auto values = st.real(f.name);
      out.reals[f.name].assign(values.begin(), values.end());
    }
  const double v_esc = std::sqrt(2.0 * sdk::constants::G * mass / body.radius);
  sdk::log::info("body " + body.name + ": settled after " + std::to_string(r.last.step) + " steps; v_rms / v_esc = " +
                 sdk::format_number(std::sqrt(2.0 * ek / mass) / v_esc) + " at the end (velocities then set to zero)");
  return out;
}

}  // namespace ejecta::core
