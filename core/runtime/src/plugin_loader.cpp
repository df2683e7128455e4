#include "ejecta/core/plugin_loader.hpp"

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "ejecta/core/io/atomic_file.hpp"
#include "ejecta/core/suggest.hpp"
#include "ejecta/sdk/log.hpp"
#include "ejecta/sdk/plugin.hpp"

namespace ejecta::core {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

bool is_plugin_file(const fs::path& p) {
  const std::string name = p.filename().string();
  return name.starts_with("libejecta-") && p.extension() == ".so";
}

fs::path manifest_path(const fs::path& library) { return library.string() + ".manifest.json"; }

std::string abi_text(std::uint32_t major, std::uint32_t minor) {
  return std::to_string(major) + "." + std::to_string(minor);
}

}  // namespace

bool fingerprint_compatible(std::string_view theirs, std::uint32_t their_minor, std::string_view ours,
                            std::uint32_t our_minor) {
  if (theirs == ours) return true;
  // "compiler|stdlib[|asan]|sdk-HASH": the build part must always agree. The SDK hash must agree
  // only at the same ABI version: a plugin built for an older minor version was compiled against
  // older (compatible) headers, whose hash differs by construction; at the same version a
  // different hash means the SDK changed without a version bump, which is refused.
  auto build_part = [](std::string_view f) { return f.substr(0, f.rfind("|sdk-")); };
  return their_minor < our_minor && build_part(theirs) == build_part(ours);
}

PluginLoader::PluginLoader(Registry& registry) : registry_(registry) {
  paths_ = default_search_paths();
}

fs::path PluginLoader::own_plugin_dir() {
  std::error_code ec;
  // The file this code was loaded from: libejecta_core.so (or a program linking it statically).
  const fs::path core = fs::weakly_canonical(boost::dll::this_line_location(), ec);
  const fs::path build_lib = fs::weakly_canonical(EJECTA_CORE_BUILD_LIBDIR, ec);
  if (core.parent_path() == build_lib) return EJECTA_PLUGIN_BUILD_DIR;
  return core.parent_path() / EJECTA_PLUGIN_DIR_FROM_LIBDIR;
}

std::vector<fs::path> PluginLoader::default_search_paths() {
  // The folders the user names come before the default one, as PATH and PYTHONPATH do: a plugin
  // being rebuilt in a folder on $EJECTA_PLUGIN_PATH is the one used, not a copy installed
  // earlier into the own folder.
  std::vector<fs::path> paths;
  if (const char* env = std::getenv("EJECTA_PLUGIN_PATH")) {
    std::stringstream ss(env);
    std::string item;
    while (std::getline(ss, item, ':'))
      if (!item.empty() && std::find(paths.begin(), paths.end(), fs::path(item)) == paths.end()) paths.emplace_back(item);
  }
  const fs::path own = own_plugin_dir();
  if (std::find(paths.begin(), paths.end(), own) == paths.end()) paths.push_back(own);
  return paths;
}

void PluginLoader::add_search_path(const fs::path& dir, bool front) {
  if (std::find(paths_.begin(), paths_.end(), dir) != paths_.end()) return;
  if (front)
    paths_.insert(paths_.begin(), dir);
  else
    paths_.push_back(dir);
}

std::vector<PluginManifest> PluginLoader::discover() const {
  std::vector<PluginManifest> out;
  std::set<fs::path> seen;
  for (const auto& dir : paths_) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    std::vector<fs::path> libs;
    for (const auto& entry : fs::directory_iterator(dir, ec))
      if (entry.is_regular_file() && is_plugin_file(entry.path())) libs.push_back(entry.path());
    std::sort(libs.begin(), libs.end());
    for (const auto& lib : libs) {
      const fs::path canonical = fs::weakly_canonical(lib, ec);
      if (!seen.insert(canonical).second) continue;
      out.push_back(read_manifest(canonical));
    }
  }
  return out;
}

PluginManifest PluginLoader::read_manifest(const fs::path& library) {
  PluginManifest m;
  m.library = library;
  const fs::path mp = manifest_path(library);
  std::error_code ec;
  // A manifest older than its library is stale: the library must be asked directly.
  if (!fs::exists(mp, ec) || fs::last_write_time(mp, ec) < fs::last_write_time(library, ec)) return m;
  try {
    std::ifstream in(mp);
    const json j = json::parse(in);
    m.plugin_name = j.at("plugin").get<std::string>();
    m.plugin_version = j.at("version").get<std::string>();
    m.fingerprint = j.at("fingerprint").get<std::string>();
    for (const auto& c : j.at("components"))
      m.components.push_back({c.at("kind").get<std::string>(), c.at("name").get<std::string>(),
                              c.at("version").get<std::string>(), c.at("doc").get<std::string>()});
    m.from_file = true;
  } catch (const std::exception& e) {
    sdk::log::warn("ignoring unreadable plugin manifest " + mp.string() + ": " + e.what());
    m.components.clear();
  }
  return m;
}

PluginLoader::EntryInfo PluginLoader::check_entry(const EjectaPluginEntryV1* entry, const fs::path& path) {
  // Check what the plugin was built for before touching anything else it provides: the size
  // first (an older or foreign struct may be shorter than the fields read below), then the ABI.
  auto refuse = [&](const std::string& why) {
    throw sdk::InputError("plugin library '" + path.string() + "' " + why + ": rebuild the plugin with EJECTA_PLUGIN");
  };
  if (entry->struct_size < offsetof(EjectaPluginEntryV1, abi_minor) + sizeof(entry->abi_minor))
    refuse("has an entry of " + std::to_string(entry->struct_size) + " bytes, too short to hold its ABI version");
  if (entry->abi_major != EJECTA_ABI_MAJOR || entry->abi_minor > EJECTA_ABI_MINOR)
    throw sdk::InputError("plugin library '" + path.string() + "' was built for plugin ABI " +
                          abi_text(entry->abi_major, entry->abi_minor) + ", but this ejecta (" +
                          EJECTA_VERSION_STRING + ") provides plugin ABI " +
                          abi_text(EJECTA_ABI_MAJOR, EJECTA_ABI_MINOR) +
                          ": rebuild the plugin against this ejecta's SDK");
  if (entry->struct_size < sizeof(EjectaPluginEntryV1))
    throw sdk::InputError("plugin library '" + path.string() + "' has an entry of " +
                          std::to_string(entry->struct_size) + " bytes, expected " +
                          std::to_string(sizeof(EjectaPluginEntryV1)) + ": rebuild the plugin");
  // Every string a NUL-terminated one of bounded length, and a register function: a null or
  // runaway pointer here would crash every command that discovers plugins.
  constexpr std::size_t kMaxText = 4096;
  auto text = [&](const char* p, const char* what) {
    if (!p) refuse(std::string("has a null ") + what + " in its entry");
    const std::size_t len = strnlen(p, kMaxText + 1);
    if (len > kMaxText) refuse(std::string("has a ") + what + " longer than " + std::to_string(kMaxText) + " bytes (or not terminated)");
    return std::string(p, len);
  };
  const std::string name = text(entry->plugin_name, "plugin name");
  if (name.empty()) refuse("has an empty plugin name");
  const std::string version = text(entry->plugin_version, "plugin version");
  const std::string sdk_version = text(entry->sdk_version, "SDK version");
  const std::string theirs = text(entry->fingerprint, "build fingerprint");
  if (!entry->register_all) refuse("has no register function in its entry");
  const std::string ours = EJECTA_BUILD_FINGERPRINT;
  if (!fingerprint_compatible(theirs, entry->abi_minor, ours, EJECTA_ABI_MINOR))
    throw sdk::InputError("plugin library '" + path.string() + "' was built with fingerprint '" +
                          theirs + "', but this ejecta was built with '" + ours +
                          "': rebuild the plugin against this ejecta's SDK with the same compiler");
  return {name, version, sdk_version, theirs};
}

std::shared_ptr<const LoadedLibrary> PluginLoader::load(const fs::path& library_path) {
  std::error_code ec;
  const fs::path path = fs::weakly_canonical(library_path, ec);
  for (const auto& l : loaded_)
    if (l->path == path) return l;
  if (!fs::exists(path)) throw sdk::InputError("plugin library '" + path.string() + "' does not exist");

  auto lib = std::make_shared<boost::dll::shared_library>();
  try {
    // RTLD_NOW: a missing symbol fails here, naming the library, not in the middle of a run.
    lib->load(path, boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local);
  } catch (const std::exception& e) {
    throw sdk::InputError("cannot load plugin library '" + path.string() + "': " + e.what());
  }
  if (!lib->has(EJECTA_PLUGIN_ENTRY_SYMBOL))
    throw sdk::InputError("'" + path.string() + "' is not an Ejecta plugin: it exports no " +
                          EJECTA_PLUGIN_ENTRY_SYMBOL + " entry point");
  const EjectaPluginEntryV1* entry = lib->get<const EjectaPluginEntryV1*()>(EJECTA_PLUGIN_ENTRY_SYMBOL)();
  if (!entry) throw sdk::InputError("plugin library '" + path.string() + "' returned no entry");

  const EntryInfo info = check_entry(entry, path);

  auto loaded = std::make_shared<LoadedLibrary>();
  loaded->path = path;
  loaded->plugin_name = info.name;
  loaded->plugin_version = info.version;
  loaded->sdk_version = info.sdk_version;
  loaded->fingerprint = info.fingerprint;
  loaded->abi_major = entry->abi_major;
  loaded->abi_minor = entry->abi_minor;
  loaded->handle = lib;

  char error[2048] = {0};
  registry_.begin_library(loaded);
  const int rc = entry->register_all(&registry_, error, sizeof error);
  registry_.end_library();
  if (rc != 0) {
    registry_.remove_library(loaded.get());
    throw sdk::InputError("plugin library '" + path.string() + "' failed to register its components: " +
                          error);
  }
  loaded_.push_back(loaded);
  sdk::log::debug("loaded plugin " + loaded->plugin_name + " " + loaded->plugin_version + " from " +
                  path.string());
  return loaded;
}

void PluginLoader::load_all() {
  for (const auto& m : discover()) load(m.library);
}

bool PluginLoader::ensure(std::string_view kind, std::string_view name) {
  if (registry_.find(kind, name)) return true;
  const auto manifests = discover();
  for (const auto& m : manifests)
    for (const auto& c : m.components)
      if (c.kind == kind && c.name == name) {
        load(m.library);
        if (registry_.find(kind, name)) return true;
      }
  // Libraries without a fresh manifest must be asked directly.
  for (const auto& m : manifests)
    if (!m.from_file) {
      load(m.library);
      if (registry_.find(kind, name)) return true;
    }
  return false;
}

std::vector<std::string> PluginLoader::known_names(std::string_view kind) const {
  std::set<std::string> names;
  for (const auto& n : registry_.names(kind)) names.insert(n);
  for (const auto& m : discover())
    for (const auto& c : m.components)
      if (c.kind == kind) names.insert(c.name);
  return {names.begin(), names.end()};
}

void PluginLoader::write_manifest(const fs::path& library) {
  Registry scratch;
  PluginLoader loader(scratch);
  const auto lib = loader.load(library);
  json j;
  j["library"] = lib->path.filename().string();
  j["plugin"] = lib->plugin_name;
  j["version"] = lib->plugin_version;
  j["sdk_version"] = lib->sdk_version;
  j["abi"] = abi_text(lib->abi_major, lib->abi_minor);
  j["fingerprint"] = lib->fingerprint;
  j["components"] = json::array();
  for (const auto* e : scratch.entries())
    j["components"].push_back({{"kind", e->info.kind}, {"name", e->info.name},
                               {"version", e->info.version}, {"doc", e->info.doc}});
  io::write_text_atomic(manifest_path(lib->path), j.dump(2) + "\n");
}

}  // namespace ejecta::core
