#pragma once
// Finds plugin libraries on the search path, reads their manifests, and loads a library only
// when a scene names one of its components. Loading checks the ABI version and the build
// fingerprint before any plugin code runs, and refuses a mismatch with both sides printed.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "ejecta/core/registry.hpp"

struct EjectaPluginEntryV1;  // ejecta/sdk/plugin.hpp

namespace ejecta::core {

struct ManifestComponent {
  std::string kind, name, version, doc;
};

// What `ejecta plugins --write-manifest` records beside a library (<library>.manifest.json).
struct PluginManifest {
  std::filesystem::path library;
  std::string plugin_name, plugin_version, fingerprint;
  std::vector<ManifestComponent> components;
  bool from_file = false;  // false: no (fresh) manifest, the library must be loaded to know
};

// Whether a plugin's build fingerprint ("compiler|stdlib[|asan]|sdk-HASH") is acceptable: equal
// to ours, or, for a plugin built for an older minor ABI version, equal but for the SDK hash.
bool fingerprint_compatible(std::string_view theirs, std::uint32_t their_minor, std::string_view ours,
                            std::uint32_t our_minor);

class PluginLoader {
 public:
  explicit PluginLoader(Registry& registry);

  // Search path, in order: each entry of $EJECTA_PLUGIN_PATH (':'-separated), then this
  // ejecta's own plugin folder. A scenario's plugin_paths are added by add_search_path (they come
  // first of all, so a scene can override an installed plugin). A component is taken from the
  // first library on the path that provides it; a later library providing it too is refused
  // when loaded (`ejecta plugins` shows it so) and never used. The own folder is found
  // from where libejecta_core.so was loaded: the build tree's plugin folder when it is the build
  // tree's library, else <libdir>/ejecta/plugins beside it, so an installed tree can be moved
  // (and an installed ejecta never picks up a build tree's plugins).
  static std::filesystem::path own_plugin_dir();
  static std::vector<std::filesystem::path> default_search_paths();
  void add_search_path(const std::filesystem::path& dir, bool front = false);
  void set_search_paths(std::vector<std::filesystem::path> dirs) { paths_ = std::move(dirs); }
  const std::vector<std::filesystem::path>& search_paths() const { return paths_; }

  // Every plugin library on the search path (libejecta-*.so) with its manifest.
  std::vector<PluginManifest> discover() const;

  // Loads one library (no-op if already loaded) and registers its components.
  // Throws sdk::InputError naming the library for every kind of refusal.
  std::shared_ptr<const LoadedLibrary> load(const std::filesystem::path& library);
  void load_all();

  // Makes sure (kind, name) is registered, loading the library that provides it. Returns
  // false when no library on the search path provides it.
  bool ensure(std::string_view kind, std::string_view name);
  // Names of every component of a kind: registered ones and those listed in manifests.
  std::vector<std::string> known_names(std::string_view kind) const;

  const std::vector<std::shared_ptr<const LoadedLibrary>>& loaded() const { return loaded_; }
  Registry& registry() { return registry_; }

  // What a library's entry says, once every field has been checked (check_entry).
  struct EntryInfo {
    std::string name, version, sdk_version, fingerprint;
  };
  // Checks a library's entry before anything of it is called: its size first (the ABI fields
  // must be inside it), the ABI, every string (non-null, NUL-terminated within 4096 bytes, the
  // name non-empty), the register function, the fingerprint. Throws sdk::InputError naming
  // `library` for each refusal. Exposed for the fuzzer (tests/fuzz/fuzz_plugin_entry.cpp).
  static EntryInfo check_entry(const EjectaPluginEntryV1* entry, const std::filesystem::path& library);

  // Writes <library>.manifest.json after loading the library into a scratch registry.
  static void write_manifest(const std::filesystem::path& library);
  static PluginManifest read_manifest(const std::filesystem::path& library);

 private:
  Registry& registry_;
  std::vector<std::filesystem::path> paths_;
  std::vector<std::shared_ptr<const LoadedLibrary>> loaded_;
};

}  // namespace ejecta::core
