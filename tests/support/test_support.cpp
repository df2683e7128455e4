#include "test_support.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace ejecta::test {

namespace fs = std::filesystem;

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) {
    if (c == '\'') q += "'\\''"; else q += c;
  }
  return q + "'";
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

CommandResult run_command(const std::string& command_line) {
  const fs::path dir = fs::temp_directory_path() / ("ejecta-cmd-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  static int counter = 0;
  const std::string tag = std::to_string(counter++);
  const fs::path out = dir / ("out" + tag), err = dir / ("err" + tag);
  const std::string full = "(" + command_line + ") </dev/null >" + shell_quote(out.string()) +
                           " 2>" + shell_quote(err.string());
  const int status = std::system(full.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = read_text(out);
  r.err = read_text(err);
  fs::remove(out);
  fs::remove(err);
  return r;
}

CommandResult run_cli(const std::vector<std::string>& args) {
  std::string line = shell_quote(EJECTA_CLI);
  for (const auto& a : args) line += " " + shell_quote(a);
  return run_command(line);
}

CommandResult run_cli_in_source(const std::vector<std::string>& args, const std::string& env) {
  std::string line = "cd " + shell_quote(EJECTA_SOURCE_DIR) + " && EJECTA_PLUGIN_PATH= " + env + " " +
                     shell_quote(EJECTA_CLI);
  for (const auto& a : args) line += " " + shell_quote(a);
  return run_command(line);
}

std::string show(const CommandResult& r) {
  return "exit " + std::to_string(r.exit_code) + "\n--- stdout:\n" + r.out + "\n--- stderr:\n" + r.err;
}

fs::path scratch_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = info ? std::string(info->test_suite_name()) + "." + info->name() : "scratch";
  for (char& c : name)
    if (c == '/') c = '_';
  const fs::path dir = fs::path(EJECTA_BINARY_DIR) / "test-scratch" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

fs::path source_path(const std::string& relative) { return fs::path(EJECTA_SOURCE_DIR) / relative; }

}  // namespace ejecta::test
