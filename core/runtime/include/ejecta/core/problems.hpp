#pragma once
// Input problems with their place in the source: file:line:column, the offending line and a
// caret under the column (Cantera's InputFileError is the model). All problems of a scenario
// are gathered and reported at once.
#include <map>
#include <string>
#include <vector>

#include "ejecta/sdk/error.hpp"

namespace ejecta::core {

struct SourceLocation {
  std::string file;  // a path, or "--set" for a command-line override
  int line = 0;      // 1-based; 0 when unknown
  int column = 0;    // 1-based
  std::string text;  // for command-line overrides: the override itself
};

struct Problem {
  SourceLocation where;
  std::string message;
};

class ProblemList {
 public:
  void add(SourceLocation where, std::string message);
  bool empty() const { return problems_.empty(); }
  std::size_t size() const { return problems_.size(); }
  const std::vector<Problem>& problems() const { return problems_; }
  // Source text by file, so messages can quote the offending line.
  void add_source(const std::string& file, const std::string& text);
  std::string format() const;

 private:
  std::vector<Problem> problems_;
  std::map<std::string, std::vector<std::string>> sources_;
};

// Thrown when a scenario has problems; what() is the full formatted report.
class ScenarioError : public sdk::InputError {
 public:
  explicit ScenarioError(const ProblemList& problems)
      : sdk::InputError(problems.format()), problems_(problems.problems()) {}
  const std::vector<Problem>& problems() const { return problems_; }

 private:
  std::vector<Problem> problems_;
};

}  // namespace ejecta::core
