// The documentation keeps up with the code: every equation of the seed that a source file cites
// (A1-A4, B1-B17, C1-C13) is written out in docs/physics.md, alone or inside a range such as
// "C4-C9"; the pages the README's documentation table links exist.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <set>
#include <string>

#include "test_support.hpp"

namespace fs = std::filesystem;

namespace {

// Labels the seed defines: A1-A4, B1-B17, C1-C13.
bool is_seed_label(char part, int number) {
  return (part == 'A' && number >= 1 && number <= 4) || (part == 'B' && number >= 1 && number <= 17) ||
         (part == 'C' && number >= 1 && number <= 13);
}

// Every label of docs/physics.md, with ranges ("B4-B9", "C4–C9") expanded.
std::set<std::string> documented_labels(const std::string& text) {
  std::set<std::string> out;
  const std::regex range(R"(\b([ABC])(\d{1,2})\s*(?:-|–|—|to)\s*\1?(\d{1,2})\b)");
  for (std::sregex_iterator it(text.begin(), text.end(), range), end; it != end; ++it) {
    const char part = (*it)[1].str()[0];
    for (int k = std::stoi((*it)[2]); k <= std::stoi((*it)[3]); ++k) out.insert(part + std::to_string(k));
  }
  const std::regex single(R"(\b([ABC])(\d{1,2})\b)");
  for (std::sregex_iterator it(text.begin(), text.end(), single), end; it != end; ++it)
    out.insert((*it)[1].str() + (*it)[2].str());
  return out;
}

}  // namespace

TEST(Docs, PhysicsPageWritesOutEverySeedEquationTheCodeCites) {
  const fs::path root = EJECTA_SOURCE_DIR;
  const std::set<std::string> documented = documented_labels(ejecta::test::read_text(root / "docs/physics.md"));
  // "seed A3", "(A3)", "eq. B10", "B1-B17": a label next to the word seed/eq or in parentheses.
  const std::regex cited(R"((?:seed|eq\.?|equations?|\()\s*([ABC])(\d{1,2})\b)");
  std::set<std::string> cited_in_code;
  for (const char* dir : {"core", "sdk", "plugins"})
    for (const auto& entry : fs::recursive_directory_iterator(root / dir)) {
      const auto ext = entry.path().extension();
      if (ext != ".cpp" && ext != ".hpp") continue;
      const std::string text = ejecta::test::read_text(entry.path());
      for (std::sregex_iterator it(text.begin(), text.end(), cited), end; it != end; ++it)
        if (is_seed_label((*it)[1].str()[0], std::stoi((*it)[2])))
          cited_in_code.insert((*it)[1].str() + (*it)[2].str());
    }
  EXPECT_GE(cited_in_code.size(), 20u) << "the scan found too few citations to mean anything";
  for (const auto& label : cited_in_code)
    EXPECT_TRUE(documented.count(label)) << label << " is cited in the code but not written out in docs/physics.md";
}

TEST(Docs, PagesTheReadmeLinksExist) {
  const fs::path root = EJECTA_SOURCE_DIR;
  const std::string readme = ejecta::test::read_text(root / "README.md");
  const std::regex link(R"(\]\(((?:docs|sdk)/[^)#\s]+)\))");
  int links = 0;
  for (std::sregex_iterator it(readme.begin(), readme.end(), link), end; it != end; ++it, ++links)
    EXPECT_TRUE(fs::exists(root / (*it)[1].str())) << "README.md links " << (*it)[1].str() << ", which does not exist";
  EXPECT_GE(links, 8);
}
