// A well-formed test plugin registering components of three kinds: a timestep criterion that
// votes a constant step (any value, even 0, to test the scheduler's refusal), an analysis
// pass that counts its calls (to test cadences), and a gravity that adds nothing and cannot
// compute for a subset of the particles (to test the refusal of individual time steps).
#include <ejecta/sdk/sdk.hpp>

namespace {
using namespace ejecta::sdk;

class ConstantStep final : public TimestepCriterion {
 public:
  explicit ConstantStep(double dt) : dt_(dt) {}
  double vote(const ParticleStore&, const TimestepContext&) override { return dt_; }
 private:
  double dt_;
};

class CountCalls final : public Analysis {
 public:
  AnalysisResult analyse(ParticleStore& store, const AnalysisContext& context) override {
    ++calls_;
    return {{{"calls", static_cast<double>(calls_), dim::none},
             {"step", static_cast<double>(context.step.step), dim::none},
             {"particles", static_cast<double>(store.size()), dim::none}},
            {},
            {}};
  }
  std::vector<std::string> value_names() const override { return {"calls", "step", "particles"}; }
 private:
  int calls_ = 0;
};

class NoGravity final : public Gravity {
 public:
  void bind(const GravityBindings&) override {}
  void declare_fields(ParticleStore& store) override { GravityFields::declare(store); }
  void compute(ParticleStore&, const StepInfo&) override {}
  double softening_length() const override { return 0.0; }
};

void register_all(Registrar& r) {
  ParameterSchema step;
  step.real("dt", dim::time, "The step to vote for").required();
  r.add<TimestepCriterion>("test-constant", "1.0.0", "Votes a constant step (test plugin)", step,
                           [](const Parameters& p) { return std::make_unique<ConstantStep>(p.real("dt")); });
  r.add<Analysis>("test-count", "1.0.0", "Counts its calls (test plugin)", ParameterSchema{},
                  [](const Parameters&) { return std::make_unique<CountCalls>(); });
  r.add<Gravity>("test-none", "1.0.0", "Adds no gravity, for every particle at once (test plugin)", ParameterSchema{},
                 [](const Parameters&) { return std::make_unique<NoGravity>(); });
}
}  // namespace

EJECTA_PLUGIN("test-good", "2.3.4", register_all)
