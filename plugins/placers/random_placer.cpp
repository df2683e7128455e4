#include "random_placer.hpp"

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

constexpr const char* kLabel = "placer.random";
// A guard against a typo (nodes_across: 60000) turning into an out-of-memory crash: 1e9 nodes
// are 24 GB of positions alone.
constexpr double kMaxNodes = 1.0e9;
// Re-centring converges quadratically (a few rounds), so this is never reached; it only stops
// an endless loop should the reasoning ever fail.
constexpr int kMaxRounds = 1000;

constexpr std::int64_t kTwo53 = std::int64_t{1} << 53;
// Sums of three squares of 53-bit integers need 108 bits (GCC and Clang have them; __extension__
// keeps -Wpedantic quiet about a type ISO C++ does not name).
__extension__ typedef unsigned __int128 uint128;

// An odd integer in (-2^53, 2^53) from the top 53 bits of one draw: the centre of one of the
// 2^53 equal cells of [-1, 1), in units of 2^-53. Exact in a double.
std::int64_t centred_odd(std::mt19937_64& g) {
  return 2 * static_cast<std::int64_t>(g() >> 11) + 1 - kTwo53;
}

// |x|^2 with the roundings fixed: std::fma is correctly rounded by definition, so no compiler
// may contract this differently on another machine (a plain x*x + y*y + z*z may or may not be
// fused, depending on flags such as -march=native).
double norm2(const Eigen::Vector3d& x) { return std::fma(x.x(), x.x(), std::fma(x.y(), x.y(), x.z() * x.z())); }

class Body {
 public:
  explicit Body(const sdk::PlacementRequest& r)
      : box_(r.shape == sdk::BodyShape::box), R_(r.radius), half_(0.5 * r.size) {}

  // A uniform random point inside (strictly).
  Eigen::Vector3d draw(std::mt19937_64& g) const {
    if (box_) {
      Eigen::Vector3d x;
      for (int k = 0; k < 3; ++k) x[k] = static_cast<double>(centred_odd(g)) * (half_[k] * 0x1.0p-53);
      return x;
    }
    const double scale = R_ * 0x1.0p-53;
    for (;;) {
      const std::int64_t c[3] = {centred_odd(g), centred_odd(g), centred_odd(g)};
      uint128 s = 0;
      for (const std::int64_t ck : c) {
        const auto m = static_cast<uint128>(ck < 0 ? -ck : ck);
        s += m * m;
      }
      if (s < (uint128{1} << 106))
        return {static_cast<double>(c[0]) * scale, static_cast<double>(c[1]) * scale, static_cast<double>(c[2]) * scale};
    }
  }

  bool inside(const Eigen::Vector3d& x) const {
    if (box_) return std::abs(x.x()) < half_.x() && std::abs(x.y()) < half_.y() && std::abs(x.z()) < half_.z();
    return norm2(x) < R_ * R_;
  }

  // A node that re-centring pushed out by e (|e| <= the shift) is mirrored in the surface (the
  // sphere: radially, r -> 2R - r; the box: in the face it crossed), back in by e: a move of
  // 2e at most, which changes the centre of mass only to second order in the shift.
  Eigen::Vector3d fold(const Eigen::Vector3d& x) const {
    Eigen::Vector3d y = x;
    if (box_) {
      for (int k = 0; k < 3; ++k)
        if (std::abs(y[k]) >= half_[k]) y[k] = std::copysign(2.0 * half_[k] - std::abs(y[k]), y[k]);
    } else {
      const double r = std::sqrt(norm2(x));
      y = x * ((2.0 * R_ - r) / r);
    }
    if (inside(y)) return y;
    // Within a rounding of the surface: put it just inside instead.
    if (box_) {
      for (int k = 0; k < 3; ++k)
        if (std::abs(y[k]) >= half_[k]) y[k] = std::copysign(half_[k] * (1.0 - 0x1.0p-40), y[k]);
      return y;
    }
    return x * (R_ * (1.0 - 0x1.0p-40) / std::sqrt(norm2(x)));
  }

 private:
  bool box_;
  double R_;
  Eigen::Vector3d half_;
};

}  // namespace

sdk::ParameterSchema RandomPlacer::schema() { return {}; }

sdk::Placement RandomPlacer::place(const sdk::PlacementRequest& request) const {
  validate_request(request, kLabel);
  const bool box = request.shape == sdk::BodyShape::box;
  const double volume = box ? request.size.prod()
                            : 4.0 / 3.0 * sdk::constants::pi * std::pow(request.radius, 3);
  double wanted = static_cast<double>(request.count);
  if (request.nodes_across > 0) {
    const auto n = static_cast<double>(request.nodes_across);
    // The lattice count: a sphere of n cells across holds (pi / 6) n^3 cells, a box V / d^3.
    wanted = box ? volume / std::pow(request.size.x() / n, 3) : sdk::constants::pi / 6.0 * n * n * n;
  }
  if (wanted > kMaxNodes)
    throw sdk::InputError(std::string(kLabel) + ": " +
                          (request.nodes_across > 0 ? "nodes_across = " + std::to_string(request.nodes_across) + " would place"
                                                    : "count = " + std::to_string(request.count) + " is") +
                          " more than 1e9 nodes");
  const std::int64_t N = std::max<std::int64_t>(1, std::llround(wanted));

  const Body body(request);
  std::mt19937_64 generator(request.seed);
  sdk::Placement out;
  out.spacing = std::cbrt(volume / static_cast<double>(N));
  out.positions.resize(static_cast<std::size_t>(N));
  for (auto& x : out.positions) x = body.draw(generator);
  // Re-centre, fold back in what the shift pushed out, repeat: each round's shift is of the
  // order of the square of the last one (over R), so two to four rounds reach round-off.
  for (int round = 0;; ++round) {
    if (round == kMaxRounds)
      throw sdk::RuntimeError(std::string(kLabel) + ": could not put the centre of mass at the origin with every node inside");
    centre_on_mass(out.positions);
    bool moved = false;
    for (auto& x : out.positions)
      if (!body.inside(x)) {
        x = body.fold(x);
        moved = true;
      }
    if (!moved) break;
  }
  return out;
}

}  // namespace ejecta::plugins::placers
