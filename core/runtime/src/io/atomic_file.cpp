// Atomic file writes: write under `<name>.tmp.<pid>` in the same folder, then rename into place.
// rename(2) within one file system replaces the target atomically, so a reader (or a crash)
// sees either the old file or the complete new one, never a half-written file.
#include "ejecta/core/io/atomic_file.hpp"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <exception>
#include <charconv>
#include <fstream>
#include <system_error>

#include "ejecta/sdk/error.hpp"

namespace ejecta::io {

namespace fs = std::filesystem;

namespace {

fs::path temporary_path(const fs::path& path) {
  fs::path tmp = path;
  tmp += ".tmp." + std::to_string(::getpid());
  return tmp;
}

void remove_quietly(const fs::path& p) {
  std::error_code ec;
  fs::remove(p, ec);
}

}  // namespace

void write_atomic(const fs::path& path, const std::function<void(const fs::path& tmp)>& write) {
  if (path.filename().empty())
    throw sdk::RuntimeError("cannot write '" + path.string() + "': not a file name");
  const fs::path tmp = temporary_path(path);
  try {
    write(tmp);
  } catch (...) {
    remove_quietly(tmp);
    throw;
  }
  std::error_code ec;
  if (!fs::exists(tmp, ec)) {
    throw sdk::RuntimeError("cannot write '" + path.string() + "': the writer did not create '" +
                            tmp.string() + "'");
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    remove_quietly(tmp);
    throw sdk::RuntimeError("cannot move '" + tmp.string() + "' into place as '" + path.string() +
                            "': " + ec.message());
  }
}

void write_text_atomic(const fs::path& path, std::string_view content) {
  write_atomic(path, [&](const fs::path& tmp) {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out)
      throw sdk::RuntimeError("cannot open '" + tmp.string() + "' for writing (for '" +
                              path.string() + "'): " + std::strerror(errno));
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    const int err = errno;
    if (!out)
      throw sdk::RuntimeError("cannot write " + std::to_string(content.size()) + " bytes to '" +
                              tmp.string() + "' (for '" + path.string() +
                              "'): " + std::strerror(err));
    out.close();
    if (out.fail())
      throw sdk::RuntimeError("cannot close '" + tmp.string() + "' (for '" + path.string() +
                              "'): " + std::strerror(errno));
  });
}

std::vector<fs::path> remove_stale_temporaries(const fs::path& dir) {
  std::vector<fs::path> removed;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    const auto at = name.rfind(".tmp.");
    if (at == std::string::npos || at == 0) continue;
    const char* first = name.data() + at + 5;
    const char* last = name.data() + name.size();
    long pid = 0;
    const auto [end, err] = std::from_chars(first, last, pid);
    if (err != std::errc() || end != last || first == last || pid <= 0) continue;  // not ours
    if (pid == static_cast<long>(::getpid())) continue;
    if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;  // alive (or not ours to judge)
    std::error_code rm;
    if (entry.is_regular_file(rm) && fs::remove(entry.path(), rm)) removed.push_back(entry.path());
  }
  return removed;
}

}  // namespace ejecta::io
