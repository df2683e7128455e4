#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "ejecta/sdk/component.hpp"

namespace ejecta::sdk {

enum class BodyShape { sphere, box };

// What a body asks of its placer: fill a sphere of `radius` (or a box of edge lengths `size`)
// centred on the origin, with either about `count` nodes or `nodes_across` nodes along a
// diameter (the box's x edge) — exactly one of the two is > 0.
struct PlacementRequest {
  double radius = 0.0;              // [m], for spheres
  BodyShape shape = BodyShape::sphere;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // box edge lengths [m], for boxes
  std::int64_t count = 0;           // target node count, or 0
  std::int64_t nodes_across = 0;    // nodes along a diameter, or 0
  std::uint64_t seed = 0;           // for placers that draw random numbers
};

struct Placement {
  std::vector<Eigen::Vector3d> positions;  // centred on their centre of mass
  double spacing = 0.0;                    // nominal node spacing [m]
};

// A node placer (kind "placer", YAML bodies.NAME.placer). Positions only: the body set-up gives
// equal masses and the initial state.
class EJECTA_API Placer : public Component {
 public:
  static constexpr const char* kind = "placer";
  ~Placer() override;
  virtual Placement place(const PlacementRequest& request) const = 0;
};

}  // namespace ejecta::sdk
