// Atomic writes: a file appears complete under its final name or not at all.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <stdexcept>

#include "ejecta/core/io/atomic_file.hpp"
#include "ejecta/sdk/error.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using ejecta::test::read_text;
using ejecta::test::scratch_dir;

namespace {

std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace

TEST(IoAtomicFile, WritesTextAndLeavesNoTemporary) {
  const fs::path dir = scratch_dir();
  const fs::path target = dir / "out.txt";
  ejecta::io::write_text_atomic(target, "hello\nwörld\n");
  EXPECT_EQ(read_text(target), "hello\nwörld\n");
  EXPECT_EQ(entries(dir), std::vector<std::string>{"out.txt"});
}

TEST(IoAtomicFile, ReplacesAnExistingFile) {
  const fs::path dir = scratch_dir();
  const fs::path target = dir / "out.txt";
  ejecta::io::write_text_atomic(target, "old content that is longer");
  ejecta::io::write_text_atomic(target, "new");
  EXPECT_EQ(read_text(target), "new");
  EXPECT_EQ(entries(dir), std::vector<std::string>{"out.txt"});
}

TEST(IoAtomicFile, TemporaryIsBesideTheTargetAndNamedAfterIt) {
  const fs::path dir = scratch_dir();
  const fs::path target = dir / "snapshot_0001.h5";
  fs::path seen;
  ejecta::io::write_atomic(target, [&](const fs::path& tmp) {
    seen = tmp;
    EXPECT_FALSE(fs::exists(target)) << "the final name must not appear before the rename";
    std::ofstream(tmp) << "data";
  });
  EXPECT_EQ(seen.parent_path(), target.parent_path());
  EXPECT_EQ(seen.filename().string(), "snapshot_0001.h5.tmp." + std::to_string(::getpid()));
  EXPECT_EQ(read_text(target), "data");
  EXPECT_FALSE(fs::exists(seen));
}

TEST(IoAtomicFile, WriterThatThrowsLeavesOldFileAndNoTemporary) {
  const fs::path dir = scratch_dir();
  const fs::path target = dir / "out.txt";
  ejecta::io::write_text_atomic(target, "the old, complete file");
  fs::path tmp_seen;
  EXPECT_THROW(ejecta::io::write_atomic(target,
                                        [&](const fs::path& tmp) {
                                          tmp_seen = tmp;
                                          std::ofstream(tmp) << "half a fi";
                                          throw std::logic_error("writer died half way");
                                        }),
               std::logic_error);  // the writer's own exception, unchanged
  EXPECT_FALSE(tmp_seen.empty());
  EXPECT_FALSE(fs::exists(tmp_seen));
  EXPECT_EQ(read_text(target), "the old, complete file");
  EXPECT_EQ(entries(dir), std::vector<std::string>{"out.txt"});
}

TEST(IoAtomicFile, WriterThatThrowsLeavesNothingWhereThereWasNothing) {
  const fs::path dir = scratch_dir();
  EXPECT_THROW(ejecta::io::write_atomic(dir / "new.txt",
                                        [&](const fs::path& tmp) {
                                          std::ofstream(tmp) << "partial";
                                          throw ejecta::sdk::RuntimeError("disk full");
                                        }),
               ejecta::sdk::RuntimeError);
  EXPECT_TRUE(entries(dir).empty());
}

TEST(IoAtomicFile, MissingFolderIsAnErrorNamingThePath) {
  const fs::path dir = scratch_dir();
  const fs::path target = dir / "no-such-folder" / "out.txt";
  try {
    ejecta::io::write_text_atomic(target, "x");
    FAIL() << "expected RuntimeError";
  } catch (const ejecta::sdk::RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find(target.string()), std::string::npos) << e.what();
  }
  EXPECT_TRUE(entries(dir).empty());
}

TEST(IoAtomicFile, WriterThatCreatesNothingIsAnError) {
  const fs::path dir = scratch_dir();
  EXPECT_THROW(ejecta::io::write_atomic(dir / "out.txt", [](const fs::path&) {}),
               ejecta::sdk::RuntimeError);
  EXPECT_TRUE(entries(dir).empty());
}

TEST(IoAtomicFile, RemovesOnlyTheTemporariesOfProcessesThatAreGone) {
  // A killed writer's snapshot_0003.h5.tmp.<pid> is removed; a live process's (this one's) and
  // files that only look alike are kept.
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) ::_exit(0);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);  // reaped: its pid names no process now
  const fs::path dir = scratch_dir();
  const std::string dead = "snapshot_0003.h5.tmp." + std::to_string(child);
  const std::string alive = "manifest.json.tmp." + std::to_string(::getpid());
  for (const std::string name : {dead, alive, std::string("notes.tmp.txt"), std::string("a.tmp.12x"),
                                 std::string("a.tmp."), std::string("snapshot_0001.h5")})
    std::ofstream(dir / name) << "x";
  fs::create_directories(dir / "sub");
  std::ofstream(dir / "sub" / dead) << "x";  // only the folder itself is cleaned
  const auto removed = ejecta::io::remove_stale_temporaries(dir);
  ASSERT_EQ(removed.size(), 1u);
  EXPECT_EQ(removed[0].filename().string(), dead);
  EXPECT_EQ(entries(dir), (std::vector<std::string>{"a.tmp.", "a.tmp.12x", alive, "notes.tmp.txt",
                                                    "snapshot_0001.h5", "sub"}));
  EXPECT_TRUE(fs::exists(dir / "sub" / dead));
  EXPECT_TRUE(ejecta::io::remove_stale_temporaries(dir / "missing").empty());
}

TEST(IoAtomicFile, WritesThroughASymbolicLinkAndKeepsIt) {
  // Issue 22, item 6: a link (also a dangling one, and a chain) is written through: its target
  // is replaced atomically and the link stays.
  const fs::path dir = scratch_dir();
  fs::create_directories(dir / "real");
  fs::create_symlink(dir / "real" / "target.md", dir / "link.md");       // dangling
  fs::create_symlink("link.md", dir / "link-to-link.md");                 // relative, a chain
  ejecta::io::write_text_atomic(dir / "link-to-link.md", "first");
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(dir / "link.md")));
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(dir / "link-to-link.md")));
  EXPECT_EQ(read_text(dir / "real" / "target.md"), "first");
  ejecta::io::write_text_atomic(dir / "link.md", "second");
  EXPECT_EQ(read_text(dir / "real" / "target.md"), "second");
  EXPECT_EQ(entries(dir / "real"), std::vector<std::string>{"target.md"});
}

TEST(IoAtomicFile, RefusesADeviceAFifoOrAFolderAndLeavesItAsItWas) {
  // `ejecta docs --output /dev/full` used to replace the device node by a regular file.
  const fs::path dir = scratch_dir();
  const fs::path fifo = dir / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  fs::create_directories(dir / "folder");
  fs::create_symlink("/dev/null", dir / "to-null");
  for (const auto& [target, what] : std::vector<std::pair<fs::path, std::string>>{
           {"/dev/full", "it is a device"}, {fifo, "it is a FIFO"}, {dir / "folder", "it is a folder"},
           {dir / "to-null", "(a link to '/dev/null'): it is a device"}}) {
    try {
      ejecta::io::write_text_atomic(target, "x");
      ADD_FAILURE() << target << " was written";
    } catch (const ejecta::sdk::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(what + ", not a regular file; give the path of a file"), std::string::npos)
          << e.what();
    }
  }
  EXPECT_TRUE(fs::is_character_file("/dev/full"));
  EXPECT_TRUE(fs::is_fifo(fifo));
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(dir / "to-null")));
}
