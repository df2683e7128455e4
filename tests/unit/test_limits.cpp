// Limits checked before work (core/limits.hpp): the memory a machine has now, and the refusal of
// work that needs more.
#include <gtest/gtest.h>

#include <string>

#include "ejecta/core/limits.hpp"
#include "ejecta/sdk/error.hpp"

namespace core = ejecta::core;

TEST(Limits, AvailableMemoryIsReadFromProcMeminfo) {
  const auto a = core::available_memory();
  ASSERT_TRUE(a.has_value()) << "/proc/meminfo has no MemAvailable";
  EXPECT_GT(*a, 64ull << 20);  // a machine that runs the tests has more than 64 MiB free
}

TEST(Limits, WorkPastTheAvailableMemoryIsRefusedWithTheEstimate) {
  EXPECT_NO_THROW(core::check_memory(1 << 20, "a small job", "1 MiB", "nothing"));
  try {
    core::check_memory(1ull << 62, "the scene", "1e18 nodes x 4 bytes", "lower nodes_across");
    FAIL() << "4 EiB was accepted";
  } catch (const ejecta::sdk::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("the scene needs at least 4.29e+09 GiB (1e18 nodes x 4 bytes), more than the "), std::string::npos)
        << m;
    EXPECT_NE(m.find(" GiB this machine has available now; lower nodes_across"), std::string::npos) << m;
  }
}
