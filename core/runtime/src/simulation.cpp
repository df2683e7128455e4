#include "ejecta/core/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "ejecta/core/initial_conditions.hpp"
#include "ejecta/core/limits.hpp"
#include "ejecta/core/plugin_loader.hpp"
#include "ejecta/core/problems.hpp"
#include "ejecta/core/suggest.hpp"
#include "ejecta/sdk/constants.hpp"
#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/format.hpp"
#include "ejecta/sdk/log.hpp"

namespace ejecta::core {

namespace {
// Throws the problems found after loading, quoting the scenario's lines with a caret as the
// loader does.
[[noreturn]] void throw_with_source(ProblemList& problems, const Scenario& s) {
  problems.add_source(s.source.string(), s.source_text);
  throw ScenarioError(problems);
}
[[noreturn]] void throw_at(const SourceLocation& where, std::string message, const Scenario& s) {
  ProblemList problems;
  problems.add(where, std::move(message));
  throw_with_source(problems, s);
}
}  // namespace

namespace field = sdk::field;

namespace {
UsedComponent used(const Registry& reg, const std::string& kind, const std::string& name) {
  const RegistryEntry& e = reg.require(kind, name);
  return {kind, name, e.info.version, e.library ? e.library->path.string() : "core"};
}
}  // namespace

Simulation::Simulation(Scenario scenario, PluginLoader& loader) : loader_(loader) {
  // The initial-conditions stage's first part (initial_conditions.hpp): materials, densities,
  // structures, scene units, the impact geometry. A settling run gets a scenario already
  // resolved, and fresh EOS instances (components keep spans into their own store).
  eos_ = create_materials(scenario, loader_);
  scenario_ = resolve_bodies(scenario, eos_, loader_);
  output_dir_ = scenario_.output.string("directory");
  tree_leaf_size_ = static_cast<int>(scenario_.run.integer("tree_leaf_size"));
  tree_rebuild_every_ = scenario_.run.integer("tree_rebuild_every");
  morton_resort_ = scenario_.run.boolean("morton_resort");
  Registry& reg = loader_.registry();
  // Only what the scene names is created, and only the fields someone declares are allocated.
  store_.declare(field::position);
  store_.declare(field::velocity);
  store_.declare(field::acceleration);
  store_.declare(field::mass);
  store_.declare(field::id);
  store_.declare(field::body);
  if (!scenario_.materials.empty()) {
    store_.declare(field::material);
    store_.declare(field::internal_energy);
  }
  for (std::size_t k = 0; k < scenario_.materials.size(); ++k) {
    eos_[k]->declare_fields(store_);
    used_.push_back(used(reg, "eos", scenario_.materials[k].eos.name));
  }
  if (scenario_.gravity) {
    gravity_ = reg.create<sdk::Gravity>(scenario_.gravity->name, scenario_.gravity->params);
    // Kernel-consistent softening by default: the hydro kernel, or the cubic spline in a scene
    // without hydro.
    const std::string law = scenario_.softening_law();
    sdk::GravityBindings bind;
    if (law != "plummer") {
      loader_.ensure("kernel", law);
      bind.softening_kernel = reg.create<sdk::Kernel>(law, sdk::Parameters{})->table();
      if (law != scenario_.hydro_kernel || !scenario_.hydro) used_.push_back(used(reg, "kernel", law));
    }
    try {
      gravity_->bind(bind);
    } catch (const sdk::InputError& e) {
      throw sdk::InputError(scenario_.source.string() + ": error: " + e.what() + "; nothing was run");
    }
    gravity_->declare_fields(store_);
    used_.push_back(used(reg, "gravity", scenario_.gravity->name));
  }
  if (scenario_.hydro) {
    loader_.ensure("kernel", scenario_.hydro_kernel);
    auto kernel = reg.create<sdk::Kernel>(scenario_.hydro_kernel, sdk::Parameters{});
    used_.push_back(used(reg, "kernel", scenario_.hydro_kernel));
    hydro_ = reg.create<sdk::Hydro>(scenario_.hydro->name, scenario_.hydro->params);
    sdk::HydroBindings bind{kernel->table(), {}, {}};
    for (std::size_t k = 0; k < scenario_.materials.size(); ++k) {
      bind.eos.push_back(eos_[k]);
      bind.material_names.push_back(scenario_.materials[k].name);
    }
    hydro_->bind(std::move(bind));
    hydro_->declare_fields(store_);
    used_.push_back(used(reg, "hydro", scenario_.hydro->name));
  }
  for (const auto& c : scenario_.timestep_criteria) {
    auto crit = reg.create<sdk::TimestepCriterion>(c.name, c.params);
    crit->declare_fields(store_);
    criteria_.push_back({c.name, crit});
    used_.push_back(used(reg, "timestep", c.name));
  }
  ProblemList stop_problems;
  for (const auto& a : scenario_.analyses) {
    auto pass = reg.create<sdk::Analysis>(a.pass.name, a.pass.params);
    pass->declare_fields(store_);
    // A stop condition must name a value the pass gives (when the pass declares them).
    if (const auto names = pass->value_names();
        !a.stop_when_steady.empty() && !names.empty() &&
        std::find(names.begin(), names.end(), a.stop_when_steady) == names.end())
      stop_problems.add(a.where, "analysis." + a.pass.name + ".stop_when_steady: " +
                                     unknown_name(a.pass.name + " value", a.stop_when_steady, names));
    analyses_.push_back({a, pass});
    used_.push_back(used(reg, "analysis", a.pass.name));
  }
  if (!stop_problems.empty()) {
    throw_with_source(stop_problems, scenario_);
  }
  for (const auto& b : scenario_.bodies) {
    placers_.push_back(reg.create<sdk::Placer>(b.placer.name, b.placer.params));
    used_.push_back(used(reg, "placer", b.placer.name));
  }

  // Every field is declared now: components check that what they read exists, so a scene
  // that cannot run is refused before anything is written.
  try {
    for (const auto& e : eos_) e->check_fields(store_);
    if (gravity_) gravity_->check_fields(store_);
    if (hydro_) hydro_->check_fields(store_);
    for (const auto& c : criteria_) c.criterion->check_fields(store_);
    for (const auto& a : analyses_) a.pass->check_fields(store_);
  } catch (const sdk::InputError& e) {
    throw sdk::InputError(scenario_.source.string() + ": error: " + e.what() + "; nothing was run");
  }

  scene_.end_time = scenario_.run.real("end_time");
  scene_.domain = scenario_.domain;
  for (const auto& b : scenario_.bodies) scene_.total_mass += b.mass();
  if (scenario_.reference_body >= 0) {
    const BodySpec& ref = scenario_.bodies[scenario_.reference_body];
    scene_.mean_density = ref.density;
    scene_.radius = ref.radius;
    scene_.target_body = scenario_.reference_body;
    scene_.target_mass = ref.mass();
  }
  if (!scenario_.run.has("restart")) {
    check_scene_memory();
    place_bodies();
  }
}

Simulation::~Simulation() = default;

void Simulation::check_scene_memory() const {
  // Nodes each body will have, from what its placer is asked for: a count, or nodes_across
  // over a sphere ((pi/6) n^3 of a lattice) or a box (its volume over the spacing along its
  // longest edge, cubed). A matched impactor has the target's node mass.
  const auto& bodies = scenario_.bodies;
  std::vector<double> nodes(bodies.size(), 0.0);
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const BodySpec& body = bodies[b];
    const double n = static_cast<double>(body.nodes_across);
    if (body.count > 0) nodes[b] = static_cast<double>(body.count);
    else if (n > 0 && body.shape == sdk::BodyShape::box) {
      const double d = body.size.maxCoeff() / n;
      nodes[b] = d > 0 ? body.size.x() / d * (body.size.y() / d) * (body.size.z() / d) : 0.0;
    } else if (n > 0) {
      nodes[b] = sdk::constants::pi / 6.0 * n * n * n;
    }
  }
  const auto& impact = scenario_.impact;
  if (impact && impact->match_node_mass && nodes[impact->target] > 0)
    nodes[impact->impactor] = bodies[impact->impactor].mass() / (bodies[impact->target].mass() / nodes[impact->target]);
  double total = 0;
  for (double n : nodes) total += n;
  if (!(total < 1.8e19)) total = 1.8e19;  // keeps the byte count in range; far past any machine
  const auto bytes = static_cast<std::uint64_t>(total) * kMinBytesPerNode;
  char how[160];
  std::snprintf(how, sizeof how, "about %.3g nodes x %llu bytes, its fields and tree alone", total,
                static_cast<unsigned long long>(kMinBytesPerNode));
  // Located at the body with the most nodes, the one to shrink.
  const auto largest = static_cast<std::size_t>(std::max_element(nodes.begin(), nodes.end()) - nodes.begin());
  try {
    check_memory(bytes, "the scene", how,
                 "lower bodies." + bodies[largest].name + ".nodes_across (or count)");
  } catch (const sdk::InputError& e) {
    throw_at(bodies[largest].where, "bodies." + bodies[largest].name + ": " + e.what(), scenario_);
  }
}

namespace {

sdk::PlacementRequest request_for(const BodySpec& body) {
  sdk::PlacementRequest req;
  req.radius = body.radius;
  req.shape = body.shape;
  req.size = body.size;
  req.count = body.count;
  req.nodes_across = body.nodes_across;
  req.seed = body.seed;
  return req;
}

}  // namespace

void Simulation::place_bodies() {
  PhaseTimer timer(timings_, "initial_conditions");
  placements_.assign(scenario_.bodies.size(), {});
  const std::optional<ImpactSpec>& impact = scenario_.impact;
  auto place = [&](std::size_t b) {
    BodySpec& body = scenario_.bodies[b];
    sdk::Placement placed = placers_[b]->place(request_for(body));
    if (placed.positions.empty())
      throw_at(body.where, "bodies." + body.name + ": placer '" + body.placer.name + "' placed no nodes", scenario_);
    return placed;
  };
  for (std::size_t b = 0; b < scenario_.bodies.size(); ++b)
    if (!(impact && impact->match_node_mass && static_cast<int>(b) == impact->impactor)) placements_[b] = place(b);
  if (impact) {
    // The seed: "the number of nodes in the impactors is chosen to match the mass-per-node with
    // the target as closely as possible". A placer's count is approximate, so ask again with a
    // corrected count until the node mass is as close as the placer allows.
    BodySpec& target = scenario_.bodies[impact->target];
    BodySpec& impactor = scenario_.bodies[impact->impactor];
    const double m_target = target.mass() / static_cast<double>(placements_[impact->target].positions.size());
    auto ratio = [&](const sdk::Placement& p) {
      const double r = impactor.mass() / static_cast<double>(p.positions.size()) / m_target;
      return std::max(r, 1.0 / r);
    };
    if (impact->match_node_mass) {
      const auto want = std::max<std::int64_t>(1, std::llround(impactor.mass() / m_target));
      std::int64_t ask = want, best_ask = want;
      sdk::Placement best;
      for (int attempt = 0; attempt < 6; ++attempt) {
        impactor.count = ask;
        sdk::Placement p = place(impact->impactor);
        const auto got = static_cast<std::int64_t>(p.positions.size());
        if (best.positions.empty() || ratio(p) < ratio(best)) {
          best = std::move(p);
          best_ask = ask;
        }
        if (got == want) break;
        const std::int64_t next = std::max<std::int64_t>(1, ask + (want - got));
        if (next == ask) break;
        ask = next;
      }
      impactor.count = best_ask;  // the request that gave `best`: a settling run re-places the same nodes
      placements_[impact->impactor] = std::move(best);
    }
    const auto& pi = placements_[impact->impactor];
    const double m_impactor = impactor.mass() / static_cast<double>(pi.positions.size());
    const double r = ratio(pi);
    char line[320];
    std::snprintf(line, sizeof line,
                  "impact: impactor %s %zu nodes of %.6g kg, target %s %zu nodes of %.6g kg: node-mass ratio %.4f%s",
                  impactor.name.c_str(), pi.positions.size(), m_impactor, target.name.c_str(),
                  placements_[impact->target].positions.size(), m_target, m_impactor / m_target,
                  impact->match_node_mass ? " (count matched)" : "");
    impact_report_ = line;  // logged when the nodes go into the store, once run.log is open
    impact_node_mass_ratio_ = m_impactor / m_target;
    if (r > impact->node_mass_ratio_limit) {
      ProblemList problems;
      std::snprintf(line, sizeof line,
                    "impact: the impactor's node mass is %.4g times the target's (%zu nodes of %.6g kg against %zu of "
                    "%.6g kg); the limit is node_mass_ratio_limit = %.4g",
                    m_impactor / m_target, pi.positions.size(), m_impactor, placements_[impact->target].positions.size(),
                    m_target, impact->node_mass_ratio_limit);
      problems.add(impact->where, std::string(line) +
                                      (impact->match_node_mass
                                           ? "; the placer '" + impactor.placer.name + "' cannot reach a closer count at this size"
                                           : "; remove bodies." + impactor.name + ".nodes_across/count to match it "
                                             "automatically, or raise impact.node_mass_ratio_limit"));
      throw_with_source(problems, scenario_);
    }
  }
  for (std::size_t b = 0; b < scenario_.bodies.size(); ++b) {
    const BodySpec& body = scenario_.bodies[b];
    // A profiled sphere: the placer filled it uniformly; move the equal-mass nodes radially so
    // that they follow the profile (radial_profile.hpp), before the body's offset is added.
    if (body.profile != ProfileKind::uniform) remap_radially(body.density_profile(), placements_[b].positions);
  }
}

void Simulation::build_initial_conditions(std::vector<SettledBody> settled) {
  if (placements_.empty()) place_bodies();
  settled.resize(scenario_.bodies.size());
  PhaseTimer timer(timings_, "initial_conditions");
  if (!impact_report_.empty()) sdk::log::info(impact_report_);
  std::size_t total = 0;
  scene_.spacing = std::numeric_limits<double>::infinity();
  for (std::size_t b = 0; b < scenario_.bodies.size(); ++b) {
    total += placements_[b].positions.size();
    // The scene spacing (softening, h_max, diagnostics) stays the placer's lattice spacing, also
    // for a profiled body: the mean spacing of its nodes, the local spacing (m/rho)^(1/3) where
    // rho(r) equals the mean density (docs/scenarios.md, "Density profiles").
    scene_.spacing = std::min(scene_.spacing, placements_[b].spacing);
  }
  store_.resize(total);
  auto x = store_.get(field::position);
  auto v = store_.get(field::velocity);
  auto m = store_.get(field::mass);
  auto id = store_.get(field::id);
  auto body_id = store_.get(field::body);
  const bool has_material = store_.has(field::material);
  const bool has_density = store_.has(field::density);
  const auto material = has_material ? store_.get(field::material) : std::span<std::int64_t>{};
  const auto internal_energy = has_material ? store_.get(field::internal_energy) : std::span<double>{};
  const auto density = has_density ? store_.get(field::density) : std::span<double>{};
  std::size_t i = 0;
  for (std::size_t b = 0; b < scenario_.bodies.size(); ++b) {
    const BodySpec& body = scenario_.bodies[b];
    const auto& pos = settled[b].positions.empty() ? placements_[b].positions : settled[b].positions;
    const double node_mass = body.mass() / static_cast<double>(pos.size());
    const sdk::Domain& dom = scenario_.domain;
    const bool profiled = body.profile != ProfileKind::uniform;
    const DensityProfile profile = profiled ? body.density_profile() : DensityProfile(ProfileKind::uniform, 1.0, 1.0);
    double local_lo = std::numeric_limits<double>::infinity(), local_hi = 0.0;  // (m / rho)^(1/3)
    for (const auto& p : pos) {
      const Eigen::Vector3d at = p + body.position;
      x.set(i, {dom.wrap(at.x(), 0), dom.wrap(at.y(), 1), dom.wrap(at.z(), 2)});
      v.set(i, body.velocity);
      m[i] = node_mass;
      id[i] = static_cast<std::int64_t>(i) + 1;  // stable: body order, then placer order
      body_id[i] = static_cast<std::int64_t>(b);
      if (has_material) {
        material[i] = body.material;
        internal_energy[i] = body.internal_energy;
      }
      // The density the profile gives the node (capped at the cusp, DensityProfile::node_density):
      // continuity density integrates from it, summation density starts its iteration there.
      const double rho = profiled ? profile.node_density(p.norm(), pos.size()) : body.density;
      if (has_density) density[i] = rho;
      if (profiled) {
        local_lo = std::min(local_lo, std::cbrt(node_mass / rho));
        local_hi = std::max(local_hi, std::cbrt(node_mass / rho));
      }
      ++i;
    }
    // A settled body keeps the state its settling run ended in (density, internal energy,
    // smoothing length, ...), not the profile's.
    for (const auto& [name, values] : settled[b].reals)
      if (store_.has(name) && store_.spec(name).type == sdk::FieldType::real && values.size() == pos.size())
        std::copy(values.begin(), values.end(), store_.real(name).begin() + static_cast<std::ptrdiff_t>(i - pos.size()));
    if (body.blast_energy > 0) deposit_blast(body, i - pos.size(), i);
    sdk::log::info("body " + body.name + ": " + std::to_string(pos.size()) + " nodes (" + body.placer.name +
                   "), node spacing " + std::to_string(placements_[b].spacing) + " m");
    if (profiled)
      sdk::log::info("body " + body.name + ": " + std::string(profile_name(body.profile)) +
                     " density profile, nodes moved radially; local spacing (m/rho)^(1/3) from " + sdk::format_number(local_lo) +
                     " m (centre) to " + sdk::format_number(local_hi) + " m (surface); central density " +
                     sdk::format_number(profile.node_density(0.0, pos.size())) + " kg/m^3, surface " +
                     sdk::format_number(profile.density(body.radius)) + " kg/m^3");
  }
}

// The Sedov-Taylor point explosion: blast_energy shared by mass among the body's nodes within
// blast_radius of its centre (or given to the node nearest the centre), as internal energy.
void Simulation::deposit_blast(const BodySpec& body, std::size_t first, std::size_t end) {
  auto x = store_.get(field::position);
  auto m = store_.get(field::mass);
  auto u = store_.get(field::internal_energy);
  const sdk::Domain& dom = scenario_.domain;
  auto dist2 = [&](std::size_t i) {
    double dx = x.x[i] - body.position.x(), dy = x.y[i] - body.position.y(), dz = x.z[i] - body.position.z();
    dom.nearest_image(dx, dy, dz);
    return dx * dx + dy * dy + dz * dz;
  };
  std::vector<std::size_t> hot;
  if (body.blast_radius > 0) {
    for (std::size_t i = first; i < end; ++i)
      if (dist2(i) <= body.blast_radius * body.blast_radius) hot.push_back(i);
  } else {
    std::size_t best = first;
    for (std::size_t i = first; i < end; ++i)
      if (dist2(i) < dist2(best)) best = i;
    hot.push_back(best);
  }
  if (hot.empty())
    throw_at(body.where, "bodies." + body.name + ".blast_radius: no node lies within " + format_real(body.blast_radius) +
                 " m of the body's centre; raise it above the node spacing or leave it unset",
             scenario_);
  double mass = 0;
  for (std::size_t i : hot) mass += m[i];
  for (std::size_t i : hot) u[i] += body.blast_energy / mass;
  sdk::log::info("body " + body.name + ": blast of " + format_real(body.blast_energy) + " J in " +
                 std::to_string(hot.size()) + " nodes");
}

void Simulation::setup_components() {
  if (!std::isfinite(scene_.spacing)) scene_.spacing = 0;
  rates_use_index_ = (gravity_ && gravity_->uses_index()) || (hydro_ && hydro_->uses_index());
  passes_use_index_ = std::any_of(analyses_.begin(), analyses_.end(),
                                  [](const ScheduledAnalysis& a) { return a.pass && a.pass->uses_index(); });
  for (auto& e : eos_) e->setup(store_, scene_);
  if (gravity_) gravity_->setup(store_, scene_);
  if (hydro_) {
    hydro_->setup(store_, scene_);
    hydro_->constrain(store_);
  }
  for (auto& c : criteria_) c.criterion->setup(store_, scene_);
  for (auto& a : analyses_) a.pass->setup(store_, scene_);
}

namespace {
bool all_finite(sdk::ConstVec3Span x) {
  bool finite = true;
#pragma omp parallel for schedule(static) reduction(&& : finite) if (x.n >= 4096)
  for (std::size_t i = 0; i < x.n; ++i) finite = finite && std::isfinite(x.x[i] + x.y[i] + x.z[i]);
  return finite;
}
}  // namespace

const sdk::Octree* Simulation::update_index(std::int64_t step) {
  if (!rates_use_index_ && !passes_use_index_) return nullptr;
  PhaseTimer timer(timings_, "index");
  const sdk::ConstVec3Span x = std::as_const(store_).get(field::position);
  if (!all_finite(x)) return nullptr;
  if (!index_matches_store_ || index_.size() != x.n || step % tree_rebuild_every_ == 0) {
    index_.build(x, tree_leaf_size_);
    ++index_builds_;
    index_matches_store_ = true;
    // Locality: consecutive tree places whose particles lie far apart in the store. Far means
    // more than two leaves' worth: a Morton-sorted store keeps a leaf and its siblings together.
    const auto order = index_.order();
    std::size_t far = 0;
    for (std::size_t k = 1; k < order.size(); ++k) {
      const std::int64_t d = static_cast<std::int64_t>(order[k]) - static_cast<std::int64_t>(order[k - 1]);
      far += d > 32 || d < -32;
    }
    resort_pending_ = morton_resort_ && order.size() > 1 && 5 * far > order.size() - 1;
  } else {
    index_.refit(x);
    ++index_refits_;
  }
  return &index_;
}

const sdk::Octree* Simulation::index_now() {
  if (!passes_use_index_) return nullptr;
  const sdk::ConstVec3Span x = std::as_const(store_).get(field::position);
  // Without rates that keep it current, the index is built for the passes each time.
  if (!rates_use_index_ || !index_matches_store_ || index_.size() != x.n) return update_index(0);
  PhaseTimer timer(timings_, "index");
  if (!all_finite(x)) return nullptr;
  index_.refit(x);
  ++index_refits_;
  return &index_;
}

bool Simulation::resort_if_decayed() {
  if (!resort_pending_ || store_.size() < 2 || !all_finite(std::as_const(store_).get(field::position))) return false;
  PhaseTimer timer(timings_, "index");
  // The order of the positions as they are now (not of the last build, which a refit may have
  // aged): a restart that re-sorts here gives the same store as the run that was not stopped.
  index_.build(std::as_const(store_).get(field::position), tree_leaf_size_);
  ++index_builds_;
  ++resorts_;
  const auto order = index_.order();
  store_.permute(std::vector<std::size_t>(order.begin(), order.end()));  // place k <- particle order[k]
  resort_pending_ = false;
  index_matches_store_ = false;
  return true;
}

void Simulation::compute_rates(const sdk::StepInfo& at) {
  sdk::StepInfo step = at;
  if (rates_use_index_) {
    step.tree = update_index(at.step);
    // A position is not finite: no component can search; the guard, which runs next, stops
    // the run naming the particle.
    if (!step.tree) return;
  }
  const sdk::Vec3Span a = rate_fields_.get(store_).acceleration;
  if (step.all_active()) {
    std::fill_n(a.x, a.n, 0.0);
    std::fill_n(a.y, a.n, 0.0);
    std::fill_n(a.z, a.n, 0.0);
  } else {  // individual time steps: the others keep the accelerations of their last kick
    for (const std::uint32_t i : step.active) a.x[i] = a.y[i] = a.z[i] = 0.0;
  }
  if (gravity_) {
    PhaseTimer timer(timings_, "gravity");
    gravity_->compute(store_, step);
  }
  if (hydro_) {
    PhaseTimer timer(timings_, "hydro");
    hydro_->compute(store_, step);
  }
}

Totals Simulation::totals() const {
  Totals t;
  const TotalsFields& f = totals_fields_.get(store_);
  const sdk::ConstVec3Span x = f.position, v = f.velocity;
  const std::span<const double> m = f.mass;
  const double* u = f.internal_energy.empty() ? nullptr : f.internal_energy.data();
  const double* phi = f.potential.empty() ? nullptr : f.potential.data();
  for (std::size_t i = 0; i < store_.size(); ++i) {
    const double vx = v.x[i], vy = v.y[i], vz = v.z[i];
    t.e_kin += 0.5 * m[i] * (vx * vx + vy * vy + vz * vz);
    if (u) t.e_int += m[i] * u[i];
    if (phi) t.e_pot += 0.5 * m[i] * phi[i];  // each pair counted twice in the sum of phi
    t.p[0] += m[i] * vx;
    t.p[1] += m[i] * vy;
    t.p[2] += m[i] * vz;
    t.l[0] += m[i] * (x.y[i] * vz - x.z[i] * vy);
    t.l[1] += m[i] * (x.z[i] * vx - x.x[i] * vz);
    t.l[2] += m[i] * (x.x[i] * vy - x.y[i] * vx);
  }
  return t;
}

double Simulation::length_scale() const {
  if (hydro_) return hydro_->smoothing_length();
  if (gravity_) return gravity_->softening_length();
  return scene_.spacing;
}

std::vector<std::string> Simulation::approximations() const {
  std::vector<std::string> out;
  auto add = [&](const std::string& what, const sdk::Component& c) {
    if (auto a = c.approximations(); !a.empty()) out.push_back(what + ": " + a);
  };
  if (gravity_) add("gravity." + scenario_.gravity->name, *gravity_);
  if (hydro_) add("hydro." + scenario_.hydro->name, *hydro_);
  for (const auto& c : criteria_) add("timestep." + c.name, *c.criterion);
  for (std::size_t k = 0; k < scenario_.materials.size(); ++k)
    add("eos." + scenario_.materials[k].eos.name + " (material " + scenario_.materials[k].name + ")", *eos_[k]);
  for (const auto& a : analyses_)
    if (a.pass) add("analysis." + a.spec.pass.name, *a.pass);
  if (tree_rebuild_every_ > 1 && (rates_use_index_ || passes_use_index_))
    out.push_back("spatial index: rebuilt every " + std::to_string(tree_rebuild_every_) +
                  " steps (refitted in between)");
  return out;
}

}  // namespace ejecta::core
