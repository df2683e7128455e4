// The dependency rule of docs/architecture.md, checked on the tree and on the built libraries:
// the runtime (core/runtime, libejecta_core) knows nothing of the tools (core/tools,
// libejecta_tools) or the CLI; plugins and the SDK include only the SDK; every plugin library
// links the runtime and never the tools.
#include <elf.h>
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const fs::path kSource = EJECTA_SOURCE_DIR;

// The libraries a shared object names as DT_NEEDED (what `ldd` starts from), read from its ELF
// dynamic section: no external tool, so the test runs wherever the build does.
std::vector<std::string> needed_libraries(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<std::string> out;
  if (bytes.size() < sizeof(Elf64_Ehdr) || std::memcmp(bytes.data(), ELFMAG, SELFMAG) != 0 ||
      bytes[EI_CLASS] != ELFCLASS64)
    return out;
  Elf64_Ehdr eh;
  std::memcpy(&eh, bytes.data(), sizeof eh);
  std::vector<Elf64_Shdr> sections(eh.e_shnum);
  for (std::size_t i = 0; i < sections.size(); ++i) {
    const std::size_t at = eh.e_shoff + i * eh.e_shentsize;
    if (at + sizeof(Elf64_Shdr) > bytes.size()) return out;
    std::memcpy(&sections[i], bytes.data() + at, sizeof(Elf64_Shdr));
  }
  for (const auto& sh : sections) {
    if (sh.sh_type != SHT_DYNAMIC || sh.sh_link >= sections.size()) continue;
    const Elf64_Shdr& strtab = sections[sh.sh_link];
    for (std::size_t off = 0; off + sizeof(Elf64_Dyn) <= sh.sh_size; off += sizeof(Elf64_Dyn)) {
      Elf64_Dyn d;
      std::memcpy(&d, bytes.data() + sh.sh_offset + off, sizeof d);
      if (d.d_tag == DT_NULL) break;
      if (d.d_tag == DT_NEEDED && strtab.sh_offset + d.d_un.d_val < bytes.size())
        out.emplace_back(bytes.c_str() + strtab.sh_offset + d.d_un.d_val);
    }
  }
  return out;
}

std::vector<fs::path> plugin_libraries() {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(EJECTA_PLUGIN_BUILD_DIR))
    if (e.path().extension() == ".so") out.push_back(e.path());
  return out;
}

// Every `#include "ejecta/<part>/..."` under `dir` whose part matches `forbidden`, as
// "file:line: text".
std::vector<std::string> includes_of(const fs::path& dir, const std::string& forbidden) {
  const std::regex include_re("^\\s*#\\s*include\\s*[<\"]ejecta/(" + forbidden + ")/");
  std::vector<std::string> hits;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string ext = e.path().extension().string();
    if (!e.is_regular_file() || (ext != ".cpp" && ext != ".hpp" && ext != ".h")) continue;
    std::ifstream in(e.path());
    std::string line;
    for (int n = 1; std::getline(in, line); ++n)
      if (std::regex_search(line, include_re))
        hits.push_back(fs::relative(e.path(), kSource).string() + ":" + std::to_string(n) + ": " + line);
  }
  return hits;
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += "  " + x + "\n";
  return s;
}

}  // namespace

TEST(Layout, PluginLibrariesLinkTheRuntimeAndNotTheTools) {
  const auto libs = plugin_libraries();
  ASSERT_GE(libs.size(), 10u) << "the in-tree plugins are built into " << EJECTA_PLUGIN_BUILD_DIR;
  for (const auto& lib : libs) {
    const auto needed = needed_libraries(lib);
    ASSERT_FALSE(needed.empty()) << lib << ": no dynamic section read";
    bool runtime = false;
    for (const auto& n : needed) {
      EXPECT_EQ(n.find("libejecta_tools"), std::string::npos) << lib.filename() << " links " << n;
      runtime = runtime || n.rfind("libejecta_core", 0) == 0;
    }
    EXPECT_TRUE(runtime) << lib.filename() << " does not link libejecta_core";
  }
}

TEST(Layout, TheRuntimeLinksNoToolsLibrary) {
  const auto needed = needed_libraries(fs::path(EJECTA_BINARY_DIR) / "lib" / "libejecta_core.so");
  ASSERT_FALSE(needed.empty());
  for (const auto& n : needed) EXPECT_EQ(n.find("libejecta_tools"), std::string::npos) << n;
  // The reader itself is checked on a library known to link the tools.
  bool tools = false;
  for (const auto& n : needed_libraries(fs::path(EJECTA_BINARY_DIR) / "bin" / "ejecta"))
    tools = tools || n.rfind("libejecta_tools", 0) == 0;
  EXPECT_TRUE(tools) << "the ejecta program should link libejecta_tools";
}

TEST(Layout, TheRuntimeIncludesNothingOfTheToolsOrTheCli) {
  const auto hits = includes_of(kSource / "core" / "runtime", "tools|cli");
  EXPECT_TRUE(hits.empty()) << joined(hits);
  // Nor by a relative path into another part's sources: runtime and tools include their own
  // headers by name (ejecta/core/..., ejecta/tools/...), never "../".
  for (const char* part : {"runtime", "tools"}) {
    const std::regex climb("^\\s*#\\s*include\\s*\"\\.\\./");
    for (const auto& e : fs::recursive_directory_iterator(kSource / "core" / part)) {
      if (!e.is_regular_file()) continue;
      std::ifstream in(e.path());
      std::string line;
      for (int n = 1; std::getline(in, line); ++n)
        EXPECT_FALSE(std::regex_search(line, climb)) << e.path() << ":" << n << ": " << line;
    }
  }
}

TEST(Layout, PluginsAndTheSdkIncludeOnlyTheSdk) {
  for (const char* dir : {"plugins", "sdk"}) {
    const auto hits = includes_of(kSource / dir, "core|tools");
    EXPECT_TRUE(hits.empty()) << dir << " includes a core or tools header:\n" << joined(hits);
  }
}

TEST(Layout, TheTopLevelIsTheDesignCards) {
  // The fixed top level (README.md, "Layout"; docs/architecture.md, "The pieces"); the core's
  // three parts each in its folder.
  for (const char* p : {"core/runtime/include/ejecta/core", "core/runtime/src", "core/tools/include/ejecta/tools",
                        "core/tools/src", "core/cli/src", "sdk/include/ejecta/sdk", "plugins", "scenarios", "tests",
                        "docs"})
    EXPECT_TRUE(fs::is_directory(kSource / p)) << p;
  EXPECT_FALSE(fs::exists(kSource / "core" / "src")) << "core/src: sources belong to runtime/, tools/ or cli/";
}

// The scenario loader reads one section per function (scenario.cpp's ScenarioReader): no function
// of the loader or the initial-conditions stage runs past 120 lines. A function here starts at a
// line in column 0 (its signature, which may go on over further lines up to the `{` that ends
// one) and closes with a `}` in column 0.
TEST(Layout, NoLoaderFunctionIsOver120Lines) {
  const std::regex signature("^[A-Za-z_].*\\("), not_function("^(namespace|class|struct|enum|union|extern|using|template)\\b");
  for (const char* file : {"scenario.cpp", "scenario_schema.cpp", "scenario_validation.cpp", "initial_conditions.cpp",
                           "settling.cpp"}) {
    std::ifstream in(kSource / "core" / "runtime" / "src" / file);
    ASSERT_TRUE(in) << file;
    std::string line, head;
    int n = 0, candidate = 0, start = 0;
    for (int at = 1; std::getline(in, line); ++at) {
      const bool ends_open = line.find_last_not_of(" \t") != std::string::npos && line[line.find_last_not_of(" \t")] == '{';
      if (start == 0 && candidate == 0 && std::regex_search(line, signature) && !std::regex_search(line, not_function)) {
        candidate = at;
        head = line;
      }
      if (start == 0 && candidate != 0) {
        if (ends_open) start = candidate;
        else if (line.find(';') != std::string::npos) candidate = 0;
      }
      if (start != 0 && at > start && line.rfind('}', 0) == 0) {
        EXPECT_LE(at - start + 1, 120) << file << ":" << start << ": " << head;
        start = candidate = 0;
        ++n;
      }
    }
    EXPECT_GT(n, 0) << file << ": no function found (the rule reads nothing)";
  }
}
