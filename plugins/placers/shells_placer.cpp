#include "shells_placer.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "ejecta/sdk/constants.hpp"
#include "ejecta/sdk/error.hpp"
#include "placer_common.hpp"

namespace ejecta::plugins::placers {
namespace {

constexpr const char* kLabel = "placer.shells";
// A guard against a typo (nodes_across: 60000) turning into an out-of-memory crash: 1e9 nodes
// are 24 GB of positions alone.
constexpr double kMaxNodes = 1.0e9;

// A double in [0, 1) from the top 53 bits of one draw. Not std::uniform_real_distribution: its
// algorithm is left to the standard library, and the nodes must not change with it.
double unit_uniform(std::mt19937_64& g) { return static_cast<double>(g() >> 11) * 0x1.0p-53; }

// A uniformly distributed rotation: the unit quaternion of Shoemake (1992, "Uniform random
// rotations", Graphics Gems III) from three uniform numbers.
Eigen::Matrix3d random_rotation(std::mt19937_64& g) {
  const double u1 = unit_uniform(g), u2 = unit_uniform(g), u3 = unit_uniform(g);
  const double two_pi = 2.0 * sdk::constants::pi;
  const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
  const Eigen::Quaterniond q(b * std::cos(two_pi * u3), a * std::sin(two_pi * u2), a * std::cos(two_pi * u2),
                             b * std::sin(two_pi * u3));
  return q.normalized().toRotationMatrix();
}

// n points on the unit sphere, near-uniform: the regular configurations for n <= 4 (the golden
// spiral puts 2 points 120 degrees apart, not 180), the golden spiral above (Swinbank & Purser
// 2006): z_i = 1 - (2i + 1)/n, azimuth i * pi (3 - sqrt 5), one point per 4 pi / n of area.
void unit_sphere_points(std::int64_t n, std::vector<Eigen::Vector3d>& out) {
  out.clear();
  switch (n) {
    case 0: return;
    case 1: out.emplace_back(0.0, 0.0, 1.0); return;
    case 2: out.emplace_back(0.0, 0.0, 1.0); out.emplace_back(0.0, 0.0, -1.0); return;
    case 3: {
      const double s = std::sqrt(3.0) / 2.0;
      out.emplace_back(1.0, 0.0, 0.0); out.emplace_back(-0.5, s, 0.0); out.emplace_back(-0.5, -s, 0.0);
      return;
    }
    case 4: {
      const double k = 1.0 / std::sqrt(3.0);
      out.emplace_back(k, k, k); out.emplace_back(k, -k, -k); out.emplace_back(-k, k, -k); out.emplace_back(-k, -k, k);
      return;
    }
    default: break;
  }
  const double golden_angle = sdk::constants::pi * (3.0 - std::sqrt(5.0));
  out.reserve(static_cast<std::size_t>(n));
  for (std::int64_t i = 0; i < n; ++i) {
    const double z = 1.0 - static_cast<double>(2 * i + 1) / static_cast<double>(n);
    const double rho = std::sqrt(std::max(0.0, 1.0 - z * z));
    // The azimuth reduced to [0, 2 pi) before the trigonometry: i * golden_angle reaches 1e7.
    const double phi = std::fmod(static_cast<double>(i) * golden_angle, 2.0 * sdk::constants::pi);
    out.emplace_back(rho * std::cos(phi), rho * std::sin(phi), z);
  }
}

}  // namespace

const sdk::Declarations<ShellsOptions>& ShellsPlacer::declarations() {
  static const sdk::Declarations<ShellsOptions> d = [] {
    sdk::Declarations<ShellsOptions> d;
    d.boolean("rotate", &ShellsOptions::rotate,
              "Turn each shell by its own uniformly random rotation (seeded by the body's `seed`) so that the "
              "shells' spirals do not line up; false: every spiral keeps its pole on +z");
    return d;
  }();
  return d;
}

ShellsPlacer::ShellsPlacer(const sdk::Parameters& parameters) : rotate_(declarations().read(parameters).rotate) {}

sdk::Placement ShellsPlacer::place(const sdk::PlacementRequest& request) const {
  validate_request(request, kLabel);
  if (request.shape == sdk::BodyShape::box)
    throw sdk::InputError(std::string(kLabel) + ": shells fill spheres; use grid or hcp for a box");
  const double R = request.radius;

  // rho = R / d and the total T = (4 pi / 3) rho^3, taken as given (not through d) so that
  // round(T) is exactly the requested count.
  double rho = 0.0, total = 0.0;
  if (request.nodes_across > 0) {
    const auto n = static_cast<double>(request.nodes_across);
    rho = 0.5 * n;
    total = sdk::constants::pi / 6.0 * n * n * n;
    if (total > kMaxNodes)
      throw sdk::InputError(std::string(kLabel) + ": nodes_across = " + std::to_string(request.nodes_across) +
                            " would place more than 1e9 nodes");
  } else {
    if (static_cast<double>(request.count) > kMaxNodes)
      throw sdk::InputError(std::string(kLabel) + ": count = " + std::to_string(request.count) +
                            " is more than 1e9 nodes");
    total = static_cast<double>(request.count);
    rho = std::cbrt(3.0 * total / (4.0 * sdk::constants::pi));
  }
  const double d = R / rho;
  const auto shells = static_cast<std::int64_t>(std::floor(rho));
  const double core = rho - static_cast<double>(shells);  // radius of the central ball / d
  // Nodes inside radius x d: C = T (x / rho)^3, exactly T at x = rho.
  const auto worth = [&](double x) { return std::llround(total * std::pow(x / rho, 3)); };

  sdk::Placement out;
  out.spacing = d;
  out.positions.reserve(static_cast<std::size_t>(std::llround(total)));
  std::mt19937_64 generator(request.seed);
  std::vector<Eigen::Vector3d> unit;
  const auto add = [&](std::int64_t n, double radius) {
    unit_sphere_points(n, unit);
    const Eigen::Matrix3d turn = rotate_ ? random_rotation(generator) : Eigen::Matrix3d::Identity();
    for (const auto& u : unit) out.positions.push_back(radius * (turn * u));
  };

  // The central ball: 0 nodes, 1 at the centre, or 2 to 4 at half its radius.
  std::int64_t below = worth(core);
  if (below == 1) out.positions.emplace_back(Eigen::Vector3d::Zero());
  else if (below > 1) add(below, 0.5 * core * d);
  // The layers from the centre out; layer k from the outside spans [rho - k - 1, rho - k] d.
  for (std::int64_t k = shells - 1; k >= 0; --k) {
    const std::int64_t upto = k == 0 ? std::llround(total) : worth(rho - static_cast<double>(k));
    add(upto - below, (rho - static_cast<double>(k) - 0.5) * d);
    below = upto;
  }
  // A spiral's centroid is off its centre by ~1e-4 of its radius: the shift is < 1e-3 d, far
  // less than the half spacing between the outer shell and the surface.
  centre_on_mass(out.positions);
  return out;
}

}  // namespace ejecta::plugins::placers
