#include "ejecta/core/problems.hpp"

#include <algorithm>
#include <sstream>
#include <tuple>

namespace ejecta::core {

void ProblemList::add(SourceLocation where, std::string message) {
  problems_.push_back({std::move(where), std::move(message)});
}

void ProblemList::add_source(const std::string& file, const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream ss(text);
  std::string line;
  while (std::getline(ss, line)) lines.push_back(line);
  sources_[file] = std::move(lines);
}

std::string ProblemList::format() const {
  // In the order a reader meets them: command-line overrides first, then by line and column.
  std::vector<Problem> sorted = problems_;
  std::stable_sort(sorted.begin(), sorted.end(), [](const Problem& a, const Problem& b) {
    const bool a_cli = a.where.file == "--set", b_cli = b.where.file == "--set";
    if (a_cli != b_cli) return a_cli;
    return std::tie(a.where.line, a.where.column) < std::tie(b.where.line, b.where.column);
  });
  std::ostringstream out;
  for (const auto& p : sorted) {
    const auto& w = p.where;
    if (w.file == "--set") {
      out << "command line: --set " << w.text << ": error: " << p.message << "\n";
      continue;
    }
    out << w.file;
    if (w.line > 0) out << ":" << w.line << ":" << w.column;
    out << ": error: " << p.message << "\n";
    auto it = sources_.find(w.file);
    if (w.line > 0 && it != sources_.end() && w.line <= static_cast<int>(it->second.size())) {
      const std::string& src = it->second[w.line - 1];
      const std::string num = std::to_string(w.line);
      out << " " << num << " | " << src << "\n";
      out << " " << std::string(num.size(), ' ') << " | "
          << std::string(w.column > 0 ? w.column - 1 : 0, ' ') << "^\n";
    }
  }
  const std::size_t n = problems_.size();
  out << n << (n == 1 ? " error" : " errors") << "; nothing was run.";
  return out.str();
}

}  // namespace ejecta::core
