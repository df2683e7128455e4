// Registers a component under a name test-good also uses, plus one of its own before it, so
// the test can check that a refused library leaves nothing behind in the registry.
#include <ejecta/sdk/sdk.hpp>

namespace {
using namespace ejecta::sdk;
class Nothing final : public Analysis {
 public:
  AnalysisResult analyse(ParticleStore&, const AnalysisContext&) override { return {}; }
};
void register_all(Registrar& r) {
  r.add<Analysis>("test-duplicate-only", "1.0.0", "Registered before the duplicate", ParameterSchema{},
                  [](const Parameters&) { return std::make_unique<Nothing>(); });
  r.add<Analysis>("test-count", "1.0.0", "Same name as test-good's", ParameterSchema{},
                  [](const Parameters&) { return std::make_unique<Nothing>(); });
}
}  // namespace

EJECTA_PLUGIN("test-duplicate", "1.0.0", register_all)
