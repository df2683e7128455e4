// One run per output folder (output_folder.hpp).
#include "ejecta/core/io/output_folder.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "ejecta/sdk/error.hpp"

namespace fs = std::filesystem;

namespace ejecta::io {
namespace {

constexpr const char* kLock = ".ejecta.lock";

std::string read_all(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// "status finished, step 120, scenario scenarios/quickstart.yaml" from the folder's manifest.
std::string describe_earlier(const fs::path& dir) {
  const fs::path manifest = dir / "manifest.json";
  if (!fs::exists(manifest)) return "";
  try {
    const auto j = nlohmann::json::parse(read_all(manifest));
    std::string text = "status " + j.value("status", std::string("unknown"));
    if (j.contains("steps")) text += ", step " + std::to_string(j["steps"].get<long long>());
    if (j.contains("scenario")) text += ", scenario " + j["scenario"].get<std::string>();
    return " (manifest.json: " + text + ")";
  } catch (const std::exception&) {
    return " (manifest.json unreadable)";
  }
}

}  // namespace

bool OutputFolder::written_by_a_run(const fs::path& name) {
  const std::string n = name.string();
  for (const char* f : {"manifest.json", "resolved.yaml", "run.log", "diagnostics.csv", "snapshots.xmf", "analysis",
                        "relax"})
    if (n == f) return true;
  const auto starts = [&](const char* p) { return n.rfind(p, 0) == 0; };
  const std::string ext = name.extension().string();
  return (starts("snapshot_") && (ext == ".h5" || ext == ".xmf")) || (starts("checkpoint_") && ext == ".h5");
}

OutputFolder::OutputFolder(const fs::path& dir, Earlier earlier) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec)
    throw sdk::InputError("output.directory (--out) " + dir.string() + ": cannot create the folder: " + ec.message());
  const fs::path lock = dir / kLock;
  fd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw sdk::InputError("output.directory (--out) " + dir.string() + ": cannot write in the folder (" +
                          std::strerror(errno) + ")");
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    std::string holder = read_all(lock);
    while (!holder.empty() && (holder.back() == '\n' || holder.back() == ' ')) holder.pop_back();
    ::close(fd_);
    fd_ = -1;
    if (err == EWOULDBLOCK)
      throw sdk::InputError("output.directory (--out) " + dir.string() + ": another ejecta run" +
                            (holder.empty() ? std::string() : " (process " + holder + ")") +
                            " is writing to this folder; wait for it to end, or give this run another --out");
    throw sdk::InputError("output.directory (--out) " + dir.string() + ": cannot lock the folder (" +
                          std::strerror(err) + ")");
  }
  // Ours now: the process id, for the message a second run gets.
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) == 0) {
    const ssize_t written = ::pwrite(fd_, pid.data(), pid.size(), 0);
    (void)written;  // only for the message above
  }

  std::vector<fs::path> earlier_files;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (written_by_a_run(e.path().filename())) earlier_files.push_back(e.path());
  if (earlier_files.empty() || earlier == Earlier::continue_run) return;
  if (earlier == Earlier::refuse) {
    ::close(fd_);
    fd_ = -1;
    throw sdk::InputError("output.directory (--out) " + dir.string() + ": the folder holds the results of an earlier run" +
                          describe_earlier(dir) +
                          "; --overwrite replaces them, --restart CHECKPOINT continues that run, or give this run "
                          "another --out");
  }
  for (const auto& p : earlier_files) {
    fs::remove_all(p, ec);
    if (ec)
      throw sdk::InputError("output.directory (--out) " + dir.string() + ": --overwrite cannot remove " +
                            p.filename().string() + ": " + ec.message());
    removed_.push_back(p);
  }
}

OutputFolder::~OutputFolder() {
  if (fd_ >= 0) ::close(fd_);  // releases the lock
}

}  // namespace ejecta::io
