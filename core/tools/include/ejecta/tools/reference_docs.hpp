#pragma once
// Documentation generated from the parameter declarations: docs/reference.md (`ejecta docs`)
// and `ejecta describe KIND NAME`. Nothing here is written by hand, so it cannot go stale.
#include <string>

#include "ejecta/core/registry.hpp"

namespace ejecta::core {

std::string format_default(const sdk::ParamSpec& spec);       // "0.5", "[0, 0, 0] m", "required", "unset"
std::string describe_component(const RegistryEntry& entry);  // plain text for the terminal
std::string reference_markdown(const Registry& registry);    // every core section and component

}  // namespace ejecta::core
