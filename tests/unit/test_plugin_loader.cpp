// The plugin boundary: loading, refusals (ABI, fingerprint, duplicates, missing symbols),
// lifetime (objects keep their library loaded), and loading only what a scene names.
#include <dlfcn.h>
#include <gtest/gtest.h>

#include "ejecta/core/plugin_loader.hpp"
#include "ejecta/sdk/abi.hpp"
#include "ejecta/sdk/analysis.hpp"
#include "ejecta/sdk/timestep.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using namespace ejecta;

namespace {
fs::path test_plugin(const std::string& name) {
  return fs::path(EJECTA_TEST_PLUGIN_DIR) / name / ("libejecta-" + name + ".so");
}

std::string load_error(core::PluginLoader& loader, const fs::path& lib) {
  try {
    loader.load(lib);
  } catch (const sdk::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

bool library_is_loaded(const fs::path& lib) {
  void* h = ::dlopen(lib.c_str(), RTLD_NOW | RTLD_NOLOAD);
  if (!h) return false;
  ::dlclose(h);
  return true;
}
}  // namespace

TEST(PluginLoader, LoadsAGoodPluginWithComponentsOfSeveralKinds) {
  core::Registry reg;
  core::PluginLoader loader(reg);
  auto lib = loader.load(test_plugin("test-good"));
  EXPECT_EQ(lib->plugin_name, "test-good");
  EXPECT_EQ(lib->plugin_version, "2.3.4");
  EXPECT_EQ(lib->abi_major, static_cast<unsigned>(EJECTA_ABI_MAJOR));
  ASSERT_NE(reg.find("timestep", "test-constant"), nullptr);
  ASSERT_NE(reg.find("analysis", "test-count"), nullptr);
  EXPECT_EQ(reg.find("timestep", "test-constant")->library, lib);
  EXPECT_EQ(loader.load(test_plugin("test-good")), lib) << "a second load of the same library is a no-op";
  EXPECT_EQ(loader.loaded().size(), 1u);
}

TEST(PluginLoader, ObjectsKeepTheirLibraryLoaded) {
  const fs::path path = fs::weakly_canonical(test_plugin("test-good"));
  std::shared_ptr<sdk::Analysis> pass;
  {
    core::Registry reg;
    core::PluginLoader loader(reg);
    loader.load(path);
    pass = reg.create<sdk::Analysis>("test-count", sdk::Parameters{});
  }  // registry and loader are gone; the object made by the plugin is not
  EXPECT_TRUE(library_is_loaded(path));
  sdk::ParticleStore store;
  const auto values = pass->analyse(store, {}).values;
  ASSERT_FALSE(values.empty());
  EXPECT_EQ(values[0].value, 1.0);
  pass.reset();
  EXPECT_FALSE(library_is_loaded(path)) << "the last object gone, the library is unloaded";
}

TEST(PluginLoader, RefusesAnAbiMismatchNamingBothVersions) {
  core::Registry reg;
  core::PluginLoader loader(reg);
  const std::string msg = load_error(loader, test_plugin("test-abi-mismatch"));
  EXPECT_NE(msg.find("libejecta-test-abi-mismatch.so' was built for plugin ABI 99.0, but this ejecta (" EJECTA_VERSION_STRING
                     ") provides plugin ABI " EJECTA_STR_(EJECTA_ABI_MAJOR) "." EJECTA_STR_(EJECTA_ABI_MINOR)
                     ": rebuild the plugin against this ejecta's SDK"),
            std::string::npos)
      << msg;
  EXPECT_EQ(msg.find("register_all"), std::string::npos) << "no plugin code may run before the check";
  EXPECT_TRUE(reg.entries().empty());
}

TEST(PluginLoader, RefusesAFingerprintMismatchPrintingBothSides) {
  core::Registry reg;
  core::PluginLoader loader(reg);
  const std::string msg = load_error(loader, test_plugin("test-fingerprint-mismatch"));
  EXPECT_NE(msg.find("was built with fingerprint 'othercc-1|libstdc++-cxx11abi0|sdk-0000000000000000', but this "
                     "ejecta was built with '" EJECTA_BUILD_FINGERPRINT "'"),
            std::string::npos)
      << msg;
}

TEST(PluginLoader, RefusesADuplicateNameAndLeavesNothingOfTheRefusedLibrary) {
  core::Registry reg;
  core::PluginLoader loader(reg);
  loader.load(test_plugin("test-good"));
  const std::string msg = load_error(loader, test_plugin("test-duplicate"));
  EXPECT_NE(msg.find("failed to register its components: component analysis.test-count is registered twice: by '"),
            std::string::npos)
      << msg;
  EXPECT_NE(msg.find("libejecta-test-good.so' and by '"), std::string::npos) << msg;
  EXPECT_EQ(reg.find("analysis", "test-duplicate-only"), nullptr) << "a refused library's other components are removed";
  EXPECT_EQ(loader.loaded().size(), 1u);
}

TEST(PluginLoader, RefusesAPluginWithAMissingSymbolNamingIt) {
  core::Registry reg;
  core::PluginLoader loader(reg);
  const std::string msg = load_error(loader, test_plugin("test-missing-symbol"));
  EXPECT_NE(msg.find("cannot load plugin library '"), std::string::npos) << msg;
  EXPECT_NE(msg.find("libejecta-test-missing-symbol.so"), std::string::npos) << msg;
  EXPECT_NE(msg.find("undefined symbol: ejecta_test_symbol_that_does_not_exist"), std::string::npos) << msg;
}

TEST(PluginLoader, RefusesALibraryWithoutEntryPoint) {
  core::Registry reg;
  core::PluginLoader loader(reg);
  const std::string msg = load_error(loader, test_plugin("test-not-a-plugin"));
  EXPECT_NE(msg.find("is not an Ejecta plugin: it exports no ejecta_plugin_entry_v1 entry point"), std::string::npos) << msg;
}

TEST(PluginLoader, EnsureLoadsOnlyTheLibraryThatProvidesTheComponent) {
  core::Registry reg;
  core::PluginLoader loader(reg);
  loader.set_search_paths({EJECTA_PLUGIN_BUILD_DIR});
  const auto manifests = loader.discover();
  ASSERT_GE(manifests.size(), 3u);
  for (const auto& m : manifests) EXPECT_TRUE(m.from_file) << m.library << " has no fresh manifest";
  ASSERT_TRUE(loader.ensure("gravity", "direct"));
  ASSERT_EQ(loader.loaded().size(), 1u);
  EXPECT_EQ(loader.loaded()[0]->plugin_name, "gravity-direct");
  EXPECT_FALSE(loader.ensure("gravity", "no-such-solver"));
  EXPECT_EQ(loader.loaded().size(), 1u) << "manifests answer; no other library is loaded";
  const auto names = loader.known_names("placer");
  EXPECT_NE(std::find(names.begin(), names.end(), "grid"), names.end());
}

TEST(PluginLoader, SearchPathComesFromTheEnvironment) {
  ::setenv("EJECTA_PLUGIN_PATH", "/tmp/a-plugin-dir:/tmp/another", 1);
  const auto paths = core::PluginLoader::default_search_paths();
  ::unsetenv("EJECTA_PLUGIN_PATH");
  ASSERT_EQ(paths.size(), 3u);
  EXPECT_EQ(paths[0], fs::path("/tmp/a-plugin-dir")) << "the folders the user names come first";
  EXPECT_EQ(paths[1], fs::path("/tmp/another"));
  EXPECT_EQ(paths[2], fs::path(EJECTA_PLUGIN_BUILD_DIR)) << "the build tree's core searches the build tree's plugins";
}

TEST(PluginLoader, ACopyOnThePluginPathIsUsedBeforeTheOwnFoldersOne) {
  // A plugin author rebuilding in a folder on EJECTA_PLUGIN_PATH, with an older copy installed
  // in ejecta's own folder: the run takes the one being rebuilt.
  const fs::path dir = test::scratch_dir();
  for (const char* f : {"libejecta-eos-ideal-gas.so", "libejecta-eos-ideal-gas.so.manifest.json"})
    fs::copy_file(fs::path(EJECTA_PLUGIN_BUILD_DIR) / f, dir / f);
  ::setenv("EJECTA_PLUGIN_PATH", dir.c_str(), 1);
  core::Registry reg;
  core::PluginLoader loader(reg);
  ::unsetenv("EJECTA_PLUGIN_PATH");
  ASSERT_TRUE(loader.ensure("eos", "ideal-gas"));
  ASSERT_EQ(loader.loaded().size(), 1u);
  EXPECT_EQ(loader.loaded()[0]->path, fs::weakly_canonical(dir / "libejecta-eos-ideal-gas.so"));
  // The own folder's copy, asked for explicitly, is refused: the component has its library.
  const std::string msg = load_error(loader, fs::path(EJECTA_PLUGIN_BUILD_DIR) / "libejecta-eos-ideal-gas.so");
  EXPECT_NE(msg.find("component eos.ideal-gas is registered twice"), std::string::npos) << msg;
}

TEST(Registry, UnknownNameListsTheKnownOnesWithASuggestion) {
  core::Registry reg;
  core::PluginLoader loader(reg);
  loader.load(test_plugin("test-good"));
  try {
    reg.require("analysis", "test-cuont");
    FAIL();
  } catch (const sdk::InputError& e) {
    EXPECT_STREQ(e.what(), "unknown analysis 'test-cuont'; did you mean 'test-count'? (known: test-count)");
  }
}

TEST(PluginLoader, OlderMinorAbiMayDifferOnlyInTheSdkHash) {
  const std::string ours = "gcc-12|libstdc++-cxx11abi1|sdk-1111111111111111";
  // Same ABI version: every part must agree (an SDK change without a version bump is refused).
  EXPECT_TRUE(core::fingerprint_compatible(ours, 3, ours, 3));
  EXPECT_FALSE(core::fingerprint_compatible("gcc-12|libstdc++-cxx11abi1|sdk-2222222222222222", 3, ours, 3));
  // An older minor version was built against older headers: only the SDK hash may differ.
  EXPECT_TRUE(core::fingerprint_compatible("gcc-12|libstdc++-cxx11abi1|sdk-2222222222222222", 2, ours, 3));
  EXPECT_FALSE(core::fingerprint_compatible("gcc-13|libstdc++-cxx11abi1|sdk-2222222222222222", 2, ours, 3));
  EXPECT_FALSE(core::fingerprint_compatible("gcc-12|libstdc++-cxx11abi1|asan|sdk-2222222222222222", 2, ours, 3));
  EXPECT_FALSE(core::fingerprint_compatible("gcc-12|libstdc++-cxx11abi0|sdk-1111111111111111", 2, ours, 3));
}

TEST(PluginLoader, RefusesAMalformedEntryNamingTheLibraryBeforeCallingAnything) {
  // tests/plugins/malformed: one library, its entry broken as EJECTA_TEST_MALFORMED says. Each
  // used to crash every command that discovers plugins (a null register function or name).
  const fs::path lib = test_plugin("test-malformed");
  const std::vector<std::pair<std::string, std::string>> cases{
      {"null_register", "has no register function in its entry"},
      {"null_name", "has a null plugin name in its entry"},
      {"null_fingerprint", "has a null build fingerprint in its entry"},
      {"empty_name", "has an empty plugin name"},
      {"unterminated_name", "has a plugin name longer than 4096 bytes (or not terminated)"},
      {"short_struct", "has an entry of 8 bytes, too short to hold its ABI version"}};
  for (const auto& [what, expected] : cases) {
    ::setenv("EJECTA_TEST_MALFORMED", what.c_str(), 1);
    core::Registry reg;
    core::PluginLoader loader(reg);
    const std::string msg = load_error(loader, lib);
    EXPECT_NE(msg.find("libejecta-test-malformed.so' " + expected + ": rebuild the plugin with EJECTA_PLUGIN"),
              std::string::npos)
        << what << ": " << msg;
    EXPECT_TRUE(reg.entries().empty()) << what;
  }
  ::setenv("EJECTA_TEST_MALFORMED", "valid", 1);
  core::Registry reg;
  core::PluginLoader loader(reg);
  EXPECT_EQ(load_error(loader, lib), "(no error)");
  ::unsetenv("EJECTA_TEST_MALFORMED");
}
