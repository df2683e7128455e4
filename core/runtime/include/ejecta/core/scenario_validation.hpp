// The validation machinery the scenario loaders share (scenario.cpp, bombardment_scenario.cpp):
// walk the *input* keys so typos are caught, convert each value against its declared parameter
// (units, ranges, did-you-mean), and record every problem with file:line:column.
#pragma once
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "ejecta/core/plugin_loader.hpp"
#include "ejecta/core/problems.hpp"
#include "ejecta/core/registry.hpp"
#include "ejecta/core/scenario.hpp"
#include "ejecta/sdk/parameters.hpp"

namespace ejecta::core::detail {

struct Override {
  std::string path, text;
};

// Everything a validation step needs: where problems go, how to locate a node.
struct Ctx {
  std::string file;
  ProblemList problems;
  std::vector<Override> overrides;
  const sdk::UnitTable* units = nullptr;
  // The scene units in `units` are placeholders (the bodies' densities are not known yet):
  // values written in them are converted but their ranges are not checked.
  bool provisional_units = false;
  PluginLoader* loader = nullptr;  // for parameters that name components

  SourceLocation where(const YAML::Node& n, const std::string& path) const;
  void error(const YAML::Node& n, const std::string& path, std::string msg) {
    problems.add(where(n, path), std::move(msg));
  }
};

std::string join_path(const std::string& a, const std::string& b);

// Converts one input value; on failure records a problem and returns nullopt.
std::optional<sdk::ParamValue> convert(Ctx& c, const YAML::Node& n, const std::string& path, const sdk::ParamSpec& s);
// A resolved value as resolved.yaml writes it (exact round trip).
YAML::Node emit_value(const sdk::ParamValue& v);

struct SchemaPart {
  std::string label;  // "gravity.direct", "bodies.NAME"
  const sdk::ParameterSchema* schema;
};

// Validates the keys of one map against one or more schemas. `reserved` keys are the caller's
// (a selector such as `solver`). Appends resolved values to `out` in declaration order.
std::vector<sdk::Parameters> resolve_map(Ctx& c, const YAML::Node& map, const std::string& path,
                                         const std::vector<SchemaPart>& parts,
                                         const std::vector<std::string>& reserved, YAML::Node& out,
                                         bool walk_keys = true);

// A component chosen by name: checks it exists (loading its library) and names the known ones.
// `also`: words the key accepts beside the component names (ParamSpec::or_words), offered in
// the did-you-mean and the list of known names.
const RegistryEntry* find_component(Ctx& c, PluginLoader& loader, const YAML::Node& at,
                                    const std::string& path, const std::string& kind,
                                    const std::string& name, const std::vector<std::string>& also = {});

std::vector<std::string> map_keys(const YAML::Node& n);

// Applies one --set KEY=VALUE to the document (creating maps as needed), recording it so that
// problems below it are located at the override.
void apply_override(Ctx& c, YAML::Node& root, const std::string& text);

// A scenario's plugin_paths: added in front of the loader's search path (relative to the
// scenario's folder), and returned absolute for resolved.yaml, which is read from another folder.
// An empty entry (`plugin_paths: [""]`, or a bare tag) is a problem located at it in `root`.
YAML::Node use_plugin_paths(Ctx& c, const YAML::Node& root, const std::vector<std::string>& dirs,
                            const std::string& display_name, PluginLoader& loader);

// The whole file as text, or InputError "cannot read scenario file '...'".
std::string read_scenario_file(const std::filesystem::path& file);

// Parses `text` as a YAML document; a parse error is recorded (with its line and column) and
// thrown as ScenarioError. `display_name` names the file in messages.
YAML::Node load_document(Ctx& c, const std::string& text, const std::string& display_name);

// The start every loader shares: `c` set up for `text` (named `display_name`), the document
// parsed, a non-map refused with "a <what> is a map of sections (<sections>)", the overrides
// applied.
YAML::Node open_document(Ctx& c, const std::string& text, const std::string& display_name, PluginLoader& loader,
                         const std::vector<std::string>& overrides, const std::string& what,
                         const std::string& sections);

}  // namespace ejecta::core::detail
