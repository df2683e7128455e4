#include "test_support.hpp"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "ejecta/core/scenario.hpp"
#include "ejecta/sdk/error.hpp"

extern char** environ;

namespace ejecta::test {

std::string loader_refusal(const sdk::ParameterSchema& schema, const std::string& yaml_map, const std::string& source,
                           const std::string& path) {
  try {
    (void)core::resolve_parameters(schema, yaml_map, source, path);
  } catch (const sdk::InputError& e) {
    return e.what();
  }
  return "";
}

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

int spawn_cli(const std::vector<std::string>& args) {
  std::vector<std::string> argv_s{EJECTA_CLI};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, EJECTA_CLI, &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  EXPECT_EQ(rc, 0) << "posix_spawn " << EJECTA_CLI;
  return rc == 0 ? pid : -1;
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

fs::path shared_run_dir(const std::string& name) { return fs::path(EJECTA_BINARY_DIR) / "test-shared" / name / "out"; }

namespace {

// What the shared run depends on, as text: compared whole, so no hash can collide.
std::string shared_run_key(const std::vector<std::string>& args) {
  std::ostringstream key;
  auto stamp = [&](const fs::path& f) {
    std::error_code ec;
    const auto size = fs::file_size(f, ec);
    const auto time = fs::last_write_time(f, ec).time_since_epoch().count();
    key << "file " << f.string() << " " << size << " " << time << "\n";
  };
  stamp(EJECTA_CLI);
  for (const char* dir : {EJECTA_PLUGIN_BUILD_DIR, EJECTA_BINARY_DIR "/lib"}) {
    std::error_code ec;
    std::vector<fs::path> libs;
    for (const auto& e : fs::directory_iterator(dir, ec))
      if (e.path().extension() == ".so" || e.path().string().find(".so.") != std::string::npos) libs.push_back(e.path());
    std::sort(libs.begin(), libs.end());
    for (const auto& l : libs) stamp(l);
  }
  for (const auto& a : args) {
    key << "arg " << a << "\n";
    std::error_code ec;
    if (fs::is_regular_file(a, ec)) key << "content " << read_text(a) << "\n";
  }
  return key.str();
}

}  // namespace

SharedRun shared_cli_run(const std::string& name, const std::vector<std::string>& args) {
  const fs::path out = shared_run_dir(name), top = out.parent_path();
  fs::create_directories(top);
  // flock: released when the descriptor closes, also if this process dies.
  const int lock = ::open((top / "lock").c_str(), O_RDWR | O_CREAT, 0644);
  if (lock < 0 || ::flock(lock, LOCK_EX) != 0) ADD_FAILURE() << "cannot lock " << (top / "lock");
  SharedRun r;
  const std::string key = shared_run_key(args);
  if (read_text(top / "key") == key && fs::exists(top / "exit_code")) {
    r.result.exit_code = std::stoi(read_text(top / "exit_code"));
    r.result.out = read_text(top / "stdout");
    r.result.err = read_text(top / "stderr");
    r.wall_seconds = std::stod(read_text(top / "wall_seconds"));
    r.reused = true;
  } else {
    for (const char* f : {"key", "exit_code", "stdout", "stderr", "wall_seconds"}) fs::remove(top / f);
    fs::remove_all(out);
    const auto t0 = std::chrono::steady_clock::now();
    r.result = run_cli(args);
    r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::ofstream(top / "stdout", std::ios::binary) << r.result.out;
    std::ofstream(top / "stderr", std::ios::binary) << r.result.err;
    std::ofstream(top / "wall_seconds") << r.wall_seconds;
    std::ofstream(top / "key", std::ios::binary) << key;
    std::ofstream(top / "exit_code") << r.result.exit_code;  // last: marks the run complete
  }
  if (lock >= 0) ::close(lock);
  return r;
}

fs::path source_path(const std::string& relative) { return fs::path(EJECTA_SOURCE_DIR) / relative; }

}  // namespace ejecta::test
