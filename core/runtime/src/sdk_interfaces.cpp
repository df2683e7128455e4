// Key functions of the SDK's interface classes: defining the destructors here puts their
// vtables and type information in libejecta_core alone, shared by every plugin.
#include "ejecta/sdk/sdk.hpp"

namespace ejecta::sdk {
InputError::~InputError() = default;
RuntimeError::~RuntimeError() = default;
Component::~Component() = default;
Gravity::~Gravity() = default;
Kernel::~Kernel() = default;
Hydro::~Hydro() = default;
TimestepCriterion::~TimestepCriterion() = default;
Placer::~Placer() = default;
Eos::~Eos() = default;
Analysis::~Analysis() = default;
OutcomeModel::~OutcomeModel() = default;
SizeDistribution::~SizeDistribution() = default;
Registrar::~Registrar() = default;
}  // namespace ejecta::sdk
