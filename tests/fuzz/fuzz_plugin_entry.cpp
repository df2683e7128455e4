// libFuzzer target: the plugin loader's check of a library's entry (PluginLoader::check_entry),
// on entries built from arbitrary bytes: any struct size and ABI version, each string null or
// arbitrary bytes (NUL-terminated, as a library's string constants are), any length; a null or a
// real register function; the fingerprint this build's or another. Every input must be accepted
// or refused with an sdk::InputError naming the library; a crash or any other exception is a bug.
// An accepted entry's register function is then called as the loader calls it.
// Seeds: tests/fuzz/corpus/plugin_entry/.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "ejecta/core/plugin_loader.hpp"
#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/plugin.hpp"

namespace {

int register_nothing(ejecta::sdk::Registrar*, char* error, std::size_t n) {
  if (n > 0) std::strncpy(error, "refused by the fuzzer's plugin", n - 1);
  return 1;
}

// Reads from the input front to back; past its end, zeros.
struct Reader {
  const std::uint8_t* data;
  std::size_t size, at = 0;
  std::uint8_t byte() { return at < size ? data[at++] : 0; }
  std::uint32_t u32() {
    std::uint32_t v = 0;
    for (int k = 0; k < 4; ++k) v |= std::uint32_t(byte()) << (8 * k);
    return v;
  }
  std::string text() {  // a length byte (x 32 for long strings when its top bit is set), then bytes
    const std::uint8_t l = byte();
    const std::size_t len = (l & 0x80) ? std::size_t(l & 0x7f) * 64 : l;
    std::string s;
    for (std::size_t k = 0; k < len && at < size; ++k) s.push_back(static_cast<char>(byte()));
    return s;
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Reader in{data, size};
  const std::uint8_t flags = in.byte();
  EjectaPluginEntryV1 entry{};
  // Mostly plausible headers (so the string checks are reached), sometimes anything.
  entry.struct_size = (flags & 1) ? in.u32() : static_cast<std::uint32_t>(sizeof entry);
  entry.abi_major = (flags & 2) ? in.u32() : EJECTA_ABI_MAJOR;
  entry.abi_minor = (flags & 4) ? in.u32() : EJECTA_ABI_MINOR;
  std::vector<std::string> texts;
  for (int k = 0; k < 4; ++k) texts.push_back(in.text());
  if (!(flags & 8)) texts[3] = EJECTA_BUILD_FINGERPRINT;
  const char* pointers[4];
  for (int k = 0; k < 4; ++k) pointers[k] = (in.byte() & 1) ? nullptr : texts[k].c_str();
  entry.plugin_name = pointers[0];
  entry.plugin_version = pointers[1];
  entry.sdk_version = pointers[2];
  entry.fingerprint = pointers[3];
  entry.register_all = (flags & 16) ? nullptr : &register_nothing;
  try {
    const auto info = ejecta::core::PluginLoader::check_entry(&entry, "fuzzed.so");
    if (info.name.empty()) __builtin_trap();  // the check promises a name
    char error[2048] = {0};
    (void)entry.register_all(nullptr, error, sizeof error);
  } catch (const ejecta::sdk::InputError& e) {
    if (std::string(e.what()).find("'fuzzed.so'") == std::string::npos) __builtin_trap();  // names the library
  }
  return 0;
}
