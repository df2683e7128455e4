#pragma once
// analysis.conservation: how far energy, linear momentum and angular momentum have drifted
// since t = 0 (begin()), with a warning above `warn_above`.
//   E = sum m (|v|^2 / 2 + u) + (1/2) sum m phi    (u, phi: the fields when the scene has them)
//   energy_drift           = (E - E0) / (|K0| + |U0| + |W0|)   (kinetic, internal, potential)
//   momentum_drift         = |P - P0| / sum m |v| at t = 0
//   angular_momentum_drift = |L - L0| / sum m |x x v| at t = 0 (about the origin)
// The scales are sums of magnitudes, so they are never zero in a frame where P0 = 0 (the
// centre-of-momentum frame of an impact), and a drift reads as a share of what moves. phi is
// the gravity solver's potential (the store's field): E is the integrator's energy.
#include <Eigen/Core>

#include "ejecta/sdk/analysis.hpp"
#include "ejecta/sdk/declarations.hpp"
#include "ejecta/sdk/parameters.hpp"
#include "pass_fields.hpp"

namespace ejecta::plugins::analysis {

struct Totals {
  double kinetic = 0, internal = 0, potential = 0;
  Eigen::Vector3d momentum{0, 0, 0}, angular_momentum{0, 0, 0};
  double momentum_scale = 0, angular_momentum_scale = 0;  // sum m |v|, sum m |x x v|
  double energy() const { return kinetic + internal + potential; }
};
Totals totals_of(const PassFields& fields);

struct ConservationOptions {
  double warn_above = 1e-2;
};

class Conservation final : public sdk::Analysis {
 public:
  static constexpr const char* name = "conservation";
  static const sdk::Declarations<ConservationOptions>& declarations();
  explicit Conservation(const sdk::Parameters& p) : warn_above_(declarations().read(p).warn_above) {}

  void begin(const sdk::ParticleStore& store, const sdk::AnalysisContext& context) override;
  sdk::AnalysisResult analyse(sdk::ParticleStore& store, const sdk::AnalysisContext& context) override;
  std::vector<std::string> value_names() const override;
  sdk::AnalysisState save() const override;
  void restore(const sdk::AnalysisState& state) override;

 private:
  double warn_above_;
  sdk::FieldCache<PassFields> fields_;
  bool have_reference_ = false;
  Totals reference_;
};

}  // namespace ejecta::plugins::analysis
