#pragma once
// Every file Ejecta writes is written under a temporary name in the same folder and renamed
// into place, so a crash never leaves a half-written file under the final name.
#include <filesystem>
#include <functional>
#include <string_view>
#include <vector>

namespace ejecta::io {

// Calls write(tmp) for a temporary path beside `path`, then renames tmp to path. If write
// throws, the temporary file is removed, `path` is untouched and the exception propagates.
// A symbolic link is written through (its target replaced, the link kept); a target that is not
// a regular file (a device, a FIFO, a folder) is refused with sdk::InputError, untouched.
void write_atomic(const std::filesystem::path& path,
                  const std::function<void(const std::filesystem::path& tmp)>& write);

// Convenience: the whole content at once.
void write_text_atomic(const std::filesystem::path& path, std::string_view content);

// A process killed mid-write (SIGKILL, a power cut) leaves its `<name>.tmp.<pid>` behind: never
// under a final name, but clutter that a later run in the same folder would otherwise keep.
// Removes, directly in `dir` (not below it), each such file whose process no longer exists
// (kill(pid, 0) says ESRCH), and returns what it removed; a live process's temporaries (another
// run writing into the same folder) are left alone. A missing folder removes nothing.
std::vector<std::filesystem::path> remove_stale_temporaries(const std::filesystem::path& dir);

}  // namespace ejecta::io
