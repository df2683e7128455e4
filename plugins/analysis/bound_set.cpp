#include "bound_set.hpp"

#include <algorithm>

#include "tree_potential.hpp"

namespace ejecta::plugins::analysis {

namespace {

// Marks particles with e_i < 0 in the frame v_ref; returns how many changed.
std::size_t classify(const sdk::ConstVec3Span& v, const std::vector<double>& phi, const Eigen::Vector3d& v_ref,
                     std::vector<std::uint8_t>& bound) {
  std::size_t changed = 0;
  for (std::size_t i = 0; i < phi.size(); ++i) {
    const double dx = v.x[i] - v_ref.x(), dy = v.y[i] - v_ref.y(), dz = v.z[i] - v_ref.z();
    const std::uint8_t b = 0.5 * (dx * dx + dy * dy + dz * dz) + phi[i] < 0.0 ? 1 : 0;
    changed += b != bound[i];
    bound[i] = b;
  }
  return changed;
}

void summarise(const sdk::ConstVec3Span& x, const sdk::ConstVec3Span& v, std::span<const double> m, BoundSet& s) {
  s.mass = 0;
  s.count = 0;
  Eigen::Vector3d mx(0, 0, 0), mv(0, 0, 0);
  for (std::size_t i = 0; i < m.size(); ++i)
    if (s.bound[i]) {
      s.mass += m[i];
      ++s.count;
      mx += m[i] * x[i];
      mv += m[i] * v[i];
    }
  if (s.mass > 0) {
    s.centre = mx / s.mass;
    s.velocity = mv / s.mass;
  }
}

}  // namespace

BoundSet find_bound(const PassFields& f, const BoundOptions& o, const sdk::Octree* tree) {
  BoundSet s;
  const std::size_t n = f.n;
  s.bound.assign(n, 0);
  if (n == 0) return s;
  const auto x = f.x;
  const auto v = f.v;
  const auto m = f.m;
  std::vector<double> fixed;  // a uniform softening, for stores without smoothing lengths
  std::span<const double> eps;
  if (f.has_h) {
    eps = f.h;
  } else if (o.softening > 0) {
    fixed.assign(n, o.softening);
    eps = fixed;
  }
  PotentialRequest req{x, m, eps, {}, o.theta, o.G, tree};
  std::vector<double> phi = tree_potential(req);
  s.frame_particle = static_cast<std::size_t>(std::min_element(phi.begin(), phi.end()) - phi.begin());
  classify(v, phi, v[s.frame_particle], s.bound);
  summarise(x, v, m, s);
  s.seed_mass = s.mass;
  if (!o.iterate) return s;

  s.converged = false;
  std::vector<std::uint32_t> members;
  for (int it = 0; it < o.max_iterations && s.count > 0; ++it) {
    members.clear();
    for (std::size_t i = 0; i < n; ++i)
      if (s.bound[i]) members.push_back(static_cast<std::uint32_t>(i));
    req.sources = members;
    phi = tree_potential(req);
    ++s.iterations;
    const std::size_t changed = classify(v, phi, s.velocity, s.bound);
    summarise(x, v, m, s);
    if (changed == 0) {
      s.converged = true;
      break;
    }
  }
  if (s.count == 0) s.converged = true;  // nothing left to bind: the answer is final
  return s;
}

}  // namespace ejecta::plugins::analysis
