#pragma once
// What a plugin's register_all() receives: it adds components (kind, name) with their parameter
// schema, a one-line doc, a version and a factory. Duplicate (kind, name) pairs are refused.
#include <functional>
#include <memory>
#include <string>
#include <utility>

#include "ejecta/sdk/component.hpp"
#include "ejecta/sdk/export.hpp"
#include "ejecta/sdk/parameters.hpp"

namespace ejecta::sdk {

// What the scene around a component chose, for its scene check (below).
struct SceneChoices {
  std::string softening_law;  // physics.gravity.softening_kernel resolved: "plummer" or a kernel name
};

// A component's check of its resolved parameters against the scene it is used in, run by the
// scenario loader before anything is created: it throws InputError, and the loader reports the
// message at the key. (gravity.octree refuses Plummer softening, which has no compact support.)
using SceneCheck = std::function<void(const Parameters&, const SceneChoices&)>;

struct ComponentInfo {
  std::string kind;     // "gravity", "placer", "timestep", "eos", "analysis", ...
  std::string name;     // "direct": YAML names it by this, listings as "gravity.direct"
  std::string version;  // the component's own version, "1.0.0"
  std::string doc;      // one line
  ParameterSchema schema;
  SceneCheck check_scene;  // optional
};

using ComponentFactory = std::function<std::unique_ptr<Component>(const Parameters&)>;

class EJECTA_API Registrar {
 public:
  virtual ~Registrar();
  virtual void add_component(ComponentInfo info, ComponentFactory factory) = 0;

  // Typed helper: make(const Parameters&) returns std::unique_ptr<T> for an interface T
  // (Gravity, Placer, ...), whose static `kind` names the kind.
  template <class T, class Make>
  void add(std::string name, std::string version, std::string doc, ParameterSchema schema,
           Make make, SceneCheck check_scene = {}) {
    add_component({T::kind, std::move(name), std::move(version), std::move(doc), std::move(schema),
                   std::move(check_scene)},
                  [make = std::move(make)](const Parameters& p) -> std::unique_ptr<Component> {
                    std::unique_ptr<T> made = make(p);
                    return made;
                  });
  }
};

}  // namespace ejecta::sdk
