// A plugin whose entry is malformed in the way EJECTA_TEST_MALFORMED names (read at each call,
// so one library serves every case): null_register, null_name, null_fingerprint, empty_name,
// unterminated_name (a name with no NUL within 64 KiB), short_struct (struct_size 8: only the
// size and the ABI major may be read). The loader must refuse each, naming the library, before
// it calls anything; "valid" registers nothing and loads.
#include <ejecta/sdk/sdk.hpp>

#include <cstdlib>
#include <cstring>
#include <string>

namespace {
int register_nothing(ejecta::sdk::Registrar*, char*, std::size_t) { return 0; }
char long_name[70000];
}  // namespace

extern "C" __attribute__((visibility("default"))) const EjectaPluginEntryV1* ejecta_plugin_entry_v1() {
  static EjectaPluginEntryV1 entry;
  entry = {sizeof(EjectaPluginEntryV1), EJECTA_ABI_MAJOR, EJECTA_ABI_MINOR, "test-malformed", "1.0.0",
           EJECTA_VERSION_STRING, EJECTA_BUILD_FINGERPRINT, &register_nothing};
  const char* what = std::getenv("EJECTA_TEST_MALFORMED");
  const std::string m = what ? what : "";
  if (m == "null_register") entry.register_all = nullptr;
  if (m == "null_name") entry.plugin_name = nullptr;
  if (m == "null_fingerprint") entry.fingerprint = nullptr;
  if (m == "empty_name") entry.plugin_name = "";
  if (m == "unterminated_name") {
    std::memset(long_name, 'x', sizeof long_name);  // no NUL within the array; what follows is unknown
    entry.plugin_name = long_name;
  }
  if (m == "short_struct") entry.struct_size = 8;
  return &entry;
}
