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

// Where a write to `path` lands: `path` itself, or, for a symbolic link, the file it names
// (written through deliberately: the link stays, its target is replaced atomically, as an editor
// saving through a link does). Refuses a target that is not a regular file: a device such as
// /dev/full or /dev/null, a FIFO, a socket or a folder would be replaced by a regular file.
fs::path write_target(const fs::path& path) {
  std::error_code ec;
  fs::path target = path;
  // Follow the chain of links by hand: a link whose target does not exist yet (a dangling one)
  // is written through too, creating its target.
  for (int hops = 0; fs::is_symlink(fs::symlink_status(target, ec)); ++hops) {
    const fs::path next = fs::read_symlink(target, ec);
    if (ec || hops == 40)
      throw sdk::InputError("cannot write '" + path.string() + "': it is a symbolic link that cannot be followed (" +
                            (ec ? ec.message() : std::string("too many levels of links")) + ")");
    target = next.is_absolute() ? next : target.parent_path() / next;
  }
  const fs::file_status st = fs::status(target, ec);
  if (fs::exists(st) && !fs::is_regular_file(st)) {
    const char* what = fs::is_directory(st) ? "a folder" : fs::is_character_file(st) || fs::is_block_file(st) ? "a device"
                       : fs::is_fifo(st) ? "a FIFO" : fs::is_socket(st) ? "a socket" : "not a regular file";
    throw sdk::InputError("cannot write '" + path.string() + "'" +
                          (target != path ? " (a link to '" + target.string() + "')" : std::string()) + ": it is " +
                          what + ", not a regular file; give the path of a file");
  }
  return target;
}

}  // namespace

void write_atomic(const fs::path& requested, const std::function<void(const fs::path& tmp)>& write) {
  if (requested.filename().empty())
    throw sdk::RuntimeError("cannot write '" + requested.string() + "': not a file name");
  const fs::path path = write_target(requested);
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
