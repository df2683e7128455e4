#pragma once
// The registry maps (kind, name) to a component's factory, parameter schema, doc and version.
// Entries made by a plugin keep the plugin's library loaded for as long as they, or any object
// created from them, live: code or data of a library must not outlive it (a shared_ptr deleter
// holds the library, as in Boost.DLL's refcounting example).
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/registrar.hpp"

namespace ejecta::core {

// A plugin library held open. Destroying the last reference unloads it.
struct LoadedLibrary {
  std::filesystem::path path;
  std::string plugin_name, plugin_version, sdk_version, fingerprint;
  std::uint32_t abi_major = 0, abi_minor = 0;
  std::shared_ptr<void> handle;  // the boost::dll::shared_library
};

struct RegistryEntry {
  std::shared_ptr<const LoadedLibrary> library;  // null for components built into the core
  sdk::ComponentInfo info;
  sdk::ComponentFactory factory;  // declared after `library`, so destroyed before it
};

class Registry : public sdk::Registrar {
 public:
  Registry() = default;
  Registry(const Registry&) = delete;
  Registry& operator=(const Registry&) = delete;
  ~Registry() override;

  // Throws sdk::InputError for a duplicate (kind, name), naming both libraries.
  void add_component(sdk::ComponentInfo info, sdk::ComponentFactory factory) override;

  const RegistryEntry* find(std::string_view kind, std::string_view name) const;
  std::vector<std::string> names(std::string_view kind) const;  // sorted
  std::vector<const RegistryEntry*> entries() const;           // sorted by kind, name

  // Creates a component of interface T (T::kind must match the entry's kind).
  template <class T>
  std::shared_ptr<T> create(std::string_view name, const sdk::Parameters& params) const {
    const RegistryEntry& e = require(T::kind, name);
    std::unique_ptr<sdk::Component> made = e.factory(params);
    if (!made) throw sdk::RuntimeError("component " + e.info.kind + "." + e.info.name + " returned nothing");
    auto library = e.library;  // the deleter keeps the library loaded until the object is gone
    return std::shared_ptr<T>(static_cast<T*>(made.release()),
                              [library](T* p) { delete p; });
  }
  const RegistryEntry& require(std::string_view kind, std::string_view name) const;

  // Used by the plugin loader while a library registers its components.
  void begin_library(std::shared_ptr<const LoadedLibrary> library) { current_ = std::move(library); }
  void end_library() { current_.reset(); }
  void remove_library(const LoadedLibrary* library);  // undo a failed registration

 private:
  std::vector<std::unique_ptr<RegistryEntry>> entries_;
  std::shared_ptr<const LoadedLibrary> current_;
};

// "gravity.direct"
inline std::string qualified(std::string_view kind, std::string_view name) {
  return std::string(kind) + "." + std::string(name);
}

}  // namespace ejecta::core
