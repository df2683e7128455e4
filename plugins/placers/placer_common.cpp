#include "placer_common.hpp"

#include <cmath>
#include <string>

#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/format.hpp"

namespace ejecta::plugins::placers {

void validate_request(const sdk::PlacementRequest& request, std::string_view placer) {
  const std::string who(placer);
  if (request.shape == sdk::BodyShape::box) {
    for (int k = 0; k < 3; ++k)
      if (!(std::isfinite(request.size[k]) && request.size[k] > 0.0))
        throw sdk::InputError(who + ": every edge of a box body must be a finite length > 0, got size[" +
                              std::to_string(k) + "] = " + sdk::format_number(request.size[k]) + " m");
  } else if (!(std::isfinite(request.radius) && request.radius > 0.0)) {
    throw sdk::InputError(who + ": the body's radius must be a finite length > 0, got " +
                          sdk::format_number(request.radius) + " m");
  }
  if (request.count < 0 || request.nodes_across < 0 ||
      (request.count > 0) == (request.nodes_across > 0)) {
    throw sdk::InputError(who + ": give exactly one of `count` or `nodes_across` (> 0); got count = " +
                          std::to_string(request.count) +
                          ", nodes_across = " + std::to_string(request.nodes_across));
  }
}

void centre_on_mass(std::vector<Eigen::Vector3d>& positions) {
  if (positions.empty()) return;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& p : positions) sum += p;
  const Eigen::Vector3d centre = sum / static_cast<double>(positions.size());
  for (auto& p : positions) p -= centre;
}

}  // namespace ejecta::plugins::placers
