// Checkpoints: every field bit for bit, the scheduler state, and clear refusals of other files.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <bit>
#include <cstring>
#include <fstream>
#include <limits>

#include "ejecta/core/io/checkpoint.hpp"
#include "ejecta/core/io/snapshot.hpp"
#include "ejecta/tools/verification/run_output.hpp"
#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/fields.hpp"
#include "ejecta/sdk/particles.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
namespace sdk = ejecta::sdk;
using ejecta::io::CheckpointState;
using ejecta::test::run_command;
using ejecta::test::scratch_dir;
using ejecta::test::shell_quote;

namespace {

const sdk::FieldSpec kStress{"stress", sdk::FieldType::symtensor, sdk::dim::pressure,
                             "DeviatoricStresses", "Deviatoric stress tensor"};
// Internal fields without an output name are checkpointed too; odd names survive.
const sdk::FieldSpec kDrhoDt{"drho_dt", sdk::FieldType::real, sdk::dim::density / sdk::dim::time,
                             "", "Rate of change of density"};
const sdk::FieldSpec kOddName{"a/b%c", sdk::FieldType::integer, sdk::dim::none, "", "odd name"};

// Doubles that a careless writer or reader changes: NaN payloads (quiet and signalling),
// infinities, signed zero, denormals, extremes.
std::vector<double> awkward_doubles() {
  return {std::bit_cast<double>(std::uint64_t{0x7ff8'0000'dead'beefULL}),   // quiet NaN, payload
          std::bit_cast<double>(std::uint64_t{0x7ff0'0000'0000'0001ULL}),   // signalling NaN
          std::bit_cast<double>(std::uint64_t{0xfff8'0000'0000'0042ULL}),   // negative NaN
          std::numeric_limits<double>::infinity(),
          -std::numeric_limits<double>::infinity(),
          -0.0,
          std::numeric_limits<double>::denorm_min(),
          -std::numeric_limits<double>::denorm_min() * 12345,
          std::numeric_limits<double>::max(),
          std::numeric_limits<double>::lowest(),
          0.1,
          1.0 / 3.0};
}

sdk::ParticleStore make_store() {
  const auto awkward = awkward_doubles();
  const std::size_t n = awkward.size();
  sdk::ParticleStore s;
  for (const sdk::FieldSpec* f : std::initializer_list<const sdk::FieldSpec*>{
           &sdk::field::position, &sdk::field::velocity, &sdk::field::mass, &sdk::field::density, &sdk::field::id,
           &sdk::field::material, &kStress, &kDrhoDt, &kOddName})
    s.declare(*f);
  s.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double a = awkward[i], b = awkward[(i + 3) % n], c = awkward[(i + 7) % n];
    s.vec3("position").set(i, {a, b, c});
    s.vec3("velocity").set(i, {c, a, b});
    s.real("mass")[i] = b;
    s.real("density")[i] = a;
    s.real("drho_dt")[i] = c;
    for (int k = 0; k < 6; ++k) s.component("stress", k)[i] = awkward[(i + k) % n];
    s.integer("id")[i] = i % 2 ? std::numeric_limits<std::int64_t>::min() + static_cast<std::int64_t>(i)
                               : std::numeric_limits<std::int64_t>::max() - static_cast<std::int64_t>(i);
    s.integer("material")[i] = static_cast<std::int64_t>(i % 3);
    s.integer("a/b%c")[i] = -static_cast<std::int64_t>(i);
  }
  return s;
}

CheckpointState make_state() {
  CheckpointState st;
  st.step = 123456789012LL;
  st.time = std::bit_cast<double>(std::uint64_t{0x4093'4a45'6d5c'fab3ULL});  // ~1234.567...
  st.reals["next_snapshot_time"] = 1500.0;
  st.reals["next/checkpoint time"] = std::numeric_limits<double>::infinity();
  st.reals["nan payload"] = std::bit_cast<double>(std::uint64_t{0x7ff8'0000'0000'1234ULL});
  st.reals["dt_last"] = std::numeric_limits<double>::denorm_min();
  st.integers["snapshot_index"] = 7;
  st.integers["min"] = std::numeric_limits<std::int64_t>::min();
  std::string csv = "time,dt,E_kin,E_int,E_pot,bound_mass\n";
  for (int i = 0; i < 5000; ++i)  // well past HDF5's 64 KiB attribute limit
    csv += std::to_string(i) + ",0.5,1.25e30,3.5e29,-7.75e30,1.2345678901234567e21\n";
  st.texts["diagnostics.csv"] = csv;
  st.texts["resolved.yaml"] = "name: test  # °, <&>\nbodies: [target, impactor]\n";
  st.texts["empty"] = "";
  st.texts["with/slash and NUL"] = std::string("a\0b\0", 4);
  st.texts["."] = "a key that is not a link name";
  return st;
}

void expect_same_bits(const sdk::ParticleStore& a, const sdk::ParticleStore& b) {
  ASSERT_EQ(a.size(), b.size());
  const auto fa = a.fields(), fb = b.fields();
  ASSERT_EQ(fa.size(), fb.size());
  for (std::size_t k = 0; k < fa.size(); ++k) {
    const auto& s = fa[k];
    EXPECT_EQ(s.name, fb[k].name) << "declaration order must survive";
    EXPECT_EQ(s.type, fb[k].type) << s.name;
    EXPECT_EQ(s.dimension, fb[k].dimension) << s.name;
    EXPECT_EQ(s.output_name, fb[k].output_name) << s.name;
    EXPECT_EQ(s.description, fb[k].description) << s.name;
    if (s.type == sdk::FieldType::integer) {
      const auto x = a.integer(s.name), y = b.integer(s.name);
      EXPECT_EQ(std::memcmp(x.data(), y.data(), x.size_bytes()), 0) << s.name;
      continue;
    }
    for (int c = 0; c < sdk::components(s.type); ++c) {
      const auto x = a.component(s.name, c), y = b.component(s.name, c);
      for (std::size_t i = 0; i < x.size(); ++i)
        EXPECT_EQ(std::bit_cast<std::uint64_t>(x[i]), std::bit_cast<std::uint64_t>(y[i]))
            << s.name << "[" << c << "][" << i << "]";
    }
  }
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const sdk::InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("wrong exception type: ") + e.what();
  }
  return "no exception";
}

}  // namespace

TEST(IoCheckpoint, FieldsRoundTripBitForBit) {
  const fs::path dir = scratch_dir();
  const auto store = make_store();
  ejecta::io::write_checkpoint(dir / "c.h5", store, make_state());
  sdk::ParticleStore back;
  ejecta::io::read_checkpoint(dir / "c.h5", back);
  expect_same_bits(store, back);
  // The signalling NaN really is still one (not quieted on the way).
  EXPECT_EQ(std::bit_cast<std::uint64_t>(back.real("density")[1]), 0x7ff0'0000'0000'0001ULL);
}

TEST(IoCheckpoint, StateRoundTrips) {
  const fs::path dir = scratch_dir();
  const auto state = make_state();
  ejecta::io::write_checkpoint(dir / "c.h5", make_store(), state);
  sdk::ParticleStore back;
  const CheckpointState got = ejecta::io::read_checkpoint(dir / "c.h5", back);
  EXPECT_EQ(got.step, state.step);
  EXPECT_EQ(std::bit_cast<std::uint64_t>(got.time), std::bit_cast<std::uint64_t>(state.time));
  ASSERT_EQ(got.reals.size(), state.reals.size());
  for (const auto& [k, v] : state.reals) {
    ASSERT_TRUE(got.reals.contains(k)) << k;
    EXPECT_EQ(std::bit_cast<std::uint64_t>(got.reals.at(k)), std::bit_cast<std::uint64_t>(v)) << k;
  }
  EXPECT_EQ(got.integers, state.integers);
  EXPECT_EQ(got.texts, state.texts);
  EXPECT_GT(got.texts.at("diagnostics.csv").size(), 65536U);
  EXPECT_EQ(got.texts.at("with/slash and NUL").size(), 4U);
}

TEST(IoCheckpoint, FillsAStoreThatAlreadyDeclaresSomeFields) {
  const fs::path dir = scratch_dir();
  const auto store = make_store();
  ejecta::io::write_checkpoint(dir / "c.h5", store, make_state());
  sdk::ParticleStore back;  // as a restarted run: components declared their fields first
  back.declare(sdk::field::position);
  back.declare(sdk::field::mass);
  back.resize(3);
  back.real("mass")[0] = 42.0;
  ejecta::io::read_checkpoint(dir / "c.h5", back);
  ASSERT_EQ(back.size(), store.size());
  EXPECT_EQ(std::bit_cast<std::uint64_t>(back.real("mass")[0]),
            std::bit_cast<std::uint64_t>(store.real("mass")[0]));
  EXPECT_TRUE(back.has("stress"));
  EXPECT_TRUE(back.has("a/b%c"));
  EXPECT_EQ(back.integer("a/b%c")[5], -5);
}

TEST(IoCheckpoint, ConflictingFieldIsAnInputErrorAndTheStoreIsUntouched) {
  const fs::path dir = scratch_dir();
  ejecta::io::write_checkpoint(dir / "c.h5", make_store(), make_state());
  sdk::ParticleStore back;
  back.declare({"density", sdk::FieldType::vec3, sdk::dim::density, "Densities", "wrong type"});
  const std::string msg = message_of([&] { ejecta::io::read_checkpoint(dir / "c.h5", back); });
  EXPECT_NE(msg.find("cannot restart from " + (dir / "c.h5").string()), std::string::npos) << msg;
  EXPECT_NE(msg.find("'density'"), std::string::npos) << msg;
  EXPECT_EQ(back.fields().size(), 1U);
  EXPECT_EQ(back.size(), 0U);
}

TEST(IoCheckpoint, RefusesAnHdf5FileThatIsNotACheckpoint) {
  const fs::path dir = scratch_dir();
  sdk::ParticleStore store;
  store.declare(sdk::field::position);
  store.resize(2);
  ejecta::io::write_snapshot(dir / "snapshot_0000.h5", store, {});
  sdk::ParticleStore back;
  const fs::path p = dir / "snapshot_0000.h5";
  EXPECT_EQ(message_of([&] { ejecta::io::read_checkpoint(p, back); }),
            p.string() + " is not an Ejecta checkpoint (an HDF5 file without the "
                         "'ejecta-checkpoint' format attribute)");
  EXPECT_TRUE(back.fields().empty());
}

TEST(IoCheckpoint, RefusesATextFile) {
  const fs::path dir = scratch_dir();
  const fs::path p = dir / "notes.txt";
  std::ofstream(p) << "this is not HDF5\n";
  sdk::ParticleStore back;
  EXPECT_EQ(message_of([&] { ejecta::io::read_checkpoint(p, back); }),
            p.string() + " is not an Ejecta checkpoint (not an HDF5 file)");
}

TEST(IoCheckpoint, RefusesAMissingFile) {
  const fs::path p = scratch_dir() / "nope.h5";
  sdk::ParticleStore back;
  EXPECT_EQ(message_of([&] { ejecta::io::read_checkpoint(p, back); }),
            "checkpoint " + p.string() + " does not exist");
}

TEST(IoCheckpoint, RefusesOtherFormatsAndVersions) {
  const fs::path dir = scratch_dir();
  auto make = [&](const std::string& name, const char* format, std::int64_t version) {
    const fs::path p = dir / name;
    hid_t f = H5Fcreate(p.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    hid_t t = H5Tcopy(H5T_C_S1);
    H5Tset_size(t, H5T_VARIABLE);  // as h5py writes str attributes
    hid_t s = H5Screate(H5S_SCALAR);
    hid_t a = H5Acreate2(f, "format", t, s, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, t, &format);
    H5Aclose(a);
    a = H5Acreate2(f, "format_version", H5T_STD_I64LE, s, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, H5T_NATIVE_INT64, &version);
    H5Aclose(a);
    H5Sclose(s);
    H5Tclose(t);
    H5Fclose(f);
    return p;
  };
  sdk::ParticleStore back;
  const fs::path other = make("other.h5", "someone-elses-format", 1);
  EXPECT_EQ(message_of([&] { ejecta::io::read_checkpoint(other, back); }),
            other.string() + " is not an Ejecta checkpoint (its format attribute is "
                             "'someone-elses-format', not 'ejecta-checkpoint')");
  const fs::path future = make("future.h5", "ejecta-checkpoint", 3);
  EXPECT_EQ(message_of([&] { ejecta::io::read_checkpoint(future, back); }),
            future.string() + " is an Ejecta checkpoint of format version 3; this build reads "
                              "versions 1 to 2");
}

TEST(IoCheckpoint, ADamagedChunkSizeIsCaught) {
  // A fuzzer's input (tests/fuzz/corpus): HDF5 would read this chunk's damaged size past its
  // buffer; the size is checked first.
  const fs::path f = ejecta::test::source_path("tests/fuzz/corpus/snapshot/checkpoint_fuzzed_chunk_size.h5");
  sdk::ParticleStore back;
  const std::string e = message_of([&] { ejecta::io::read_checkpoint(f, back); });
  EXPECT_NE(e.find("dataset '/Fields/position' in '" + f.string() +
                   "' stores 4 bytes where chunk 0 needs 772: the file is damaged"),
            std::string::npos)
      << e;
}

TEST(IoCheckpoint, WrittenAtomicallyAndReadableByH5dump) {
  const fs::path dir = scratch_dir();
  ejecta::io::write_checkpoint(dir / "c.h5", make_store(), make_state());
  ejecta::io::write_checkpoint(dir / "c.h5", make_store(), make_state());
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  EXPECT_EQ(names, std::vector<std::string>{"c.h5"});
  const auto r = run_command("h5dump -H " + shell_quote((dir / "c.h5").string()));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("GROUP \"Fields\""), std::string::npos) << r.out;
  const auto a = run_command("h5dump -a /format " + shell_quote((dir / "c.h5").string()));
  EXPECT_EQ(a.exit_code, 0) << a.err;
  EXPECT_NE(a.out.find("\"ejecta-checkpoint\""), std::string::npos) << a.out;
}

TEST(IoCheckpoint, EmptyStoreRoundTrips) {
  const fs::path dir = scratch_dir();
  sdk::ParticleStore empty;
  empty.declare(sdk::field::position);
  ejecta::io::write_checkpoint(dir / "c.h5", empty, {});
  sdk::ParticleStore back;
  const auto st = ejecta::io::read_checkpoint(dir / "c.h5", back);
  EXPECT_EQ(back.size(), 0U);
  EXPECT_TRUE(back.has("position"));
  EXPECT_EQ(st.step, 0);
  EXPECT_TRUE(st.texts.empty());
}

TEST(IoCheckpoint, TruncatedFileIsAnInputErrorNamingIt) {
  const fs::path dir = scratch_dir();
  ejecta::io::write_checkpoint(dir / "c.h5", make_store(), make_state());
  const std::string bytes = ejecta::test::read_text(dir / "c.h5");
  const fs::path cut = dir / "cut.h5";
  std::ofstream(cut, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size() / 2));
  sdk::ParticleStore back;
  const std::string msg = message_of([&] { ejecta::io::read_checkpoint(cut, back); });
  EXPECT_EQ(msg.rfind(cut.string() + " cannot be read as an Ejecta checkpoint (HDF5: ", 0), 0U) << msg;
  EXPECT_TRUE(back.fields().empty());
}

TEST(IoCheckpoint, NoHdf5ObjectOutlivesACallEvenWhenItFails) {
  const fs::path dir = scratch_dir();
  // Files, groups, datasets, attributes and named types open anywhere in the process.
  auto open_objects = [] { return H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL); };
  const auto before = open_objects();
  ejecta::io::write_checkpoint(dir / "c.h5", make_store(), make_state());
  {
    sdk::ParticleStore back;
    ejecta::io::read_checkpoint(dir / "c.h5", back);
  }
  {
    sdk::ParticleStore conflict;
    conflict.declare({"mass", sdk::FieldType::integer, sdk::dim::mass, "Masses", ""});
    EXPECT_THROW(ejecta::io::read_checkpoint(dir / "c.h5", conflict), sdk::InputError);
  }
  {
    sdk::ParticleStore s;
    s.declare(sdk::field::position);
    ejecta::io::write_snapshot(dir / "s.h5", s, {});
    EXPECT_THROW(ejecta::io::read_checkpoint(dir / "s.h5", s), sdk::InputError);
    EXPECT_THROW(ejecta::io::write_snapshot(dir / "missing" / "s.h5", s, {}), sdk::RuntimeError);
    EXPECT_THROW(ejecta::io::write_checkpoint(dir / "missing" / "c.h5", s, {}), sdk::RuntimeError);
  }
  EXPECT_EQ(open_objects(), before);
}

TEST(IoCheckpoint, LeavesHdf5ErrorPrintingAsItFoundIt) {
  H5E_auto2_t func = nullptr;
  void* data = nullptr;
  H5Eget_auto2(H5E_DEFAULT, &func, &data);
  sdk::ParticleStore store;
  EXPECT_THROW(ejecta::io::write_checkpoint(scratch_dir() / "missing" / "c.h5", store, {}),
               sdk::RuntimeError);  // fails inside HDF5
  H5E_auto2_t after = nullptr;
  void* after_data = nullptr;
  H5Eget_auto2(H5E_DEFAULT, &after, &after_data);
  EXPECT_EQ(after, func);
  EXPECT_EQ(after_data, data);
}

namespace {

// A store whose masses are one distinctive value, so the data can be found in the file's bytes.
constexpr double kMarker = 1234.5678901234567;
sdk::ParticleStore marked_store() {
  sdk::ParticleStore s;
  s.declare(sdk::field::position);
  s.declare(sdk::field::mass);
  s.resize(64);
  auto m = s.real("mass");
  for (std::size_t i = 0; i < m.size(); ++i) m[i] = kMarker;
  return s;
}

// Flips one bit of the first 8-byte run that holds kMarker; false if none was found.
bool flip_a_data_bit(const fs::path& file) {
  std::string bytes = ejecta::test::read_text(file);
  char pattern[sizeof kMarker];
  std::memcpy(pattern, &kMarker, sizeof kMarker);
  const auto at = bytes.find(std::string(pattern, sizeof pattern));
  if (at == std::string::npos) return false;
  bytes[at + 3] = static_cast<char>(bytes[at + 3] ^ 0x10);
  std::ofstream(file, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return true;
}

}  // namespace

// Particle data carries HDF5's Fletcher32 checksum: one flipped bit in the data (which HDF5's own
// metadata checksums do not cover) is refused as a damaged file, never read back as a number.
TEST(IoCheckpoint, AFlippedBitInTheDataIsRefusedByTheChecksum) {
  const fs::path dir = scratch_dir();
  const fs::path file = dir / "c.h5";
  ejecta::io::write_checkpoint(file, marked_store(), make_state());
  {
    sdk::ParticleStore back;
    ejecta::io::read_checkpoint(file, back);  // intact: reads
    EXPECT_EQ(back.real("mass")[5], kMarker);
  }
  ASSERT_TRUE(flip_a_data_bit(file));
  sdk::ParticleStore back;
  const std::string msg = message_of([&] { ejecta::io::read_checkpoint(file, back); });
  EXPECT_NE(msg.find("dataset '/Fields/mass'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("the file is damaged"), std::string::npos) << msg;
  EXPECT_NE(msg.find("Fletcher32"), std::string::npos) << msg;
}

TEST(IoSnapshotDamage, AFlippedBitInTheDataIsRefusedWhenTheSnapshotIsRead) {
  const fs::path dir = scratch_dir();
  const fs::path file = dir / "snapshot_0000.h5";
  ejecta::io::write_snapshot(file, marked_store(), {});
  EXPECT_EQ(ejecta::core::verification::read_snapshot(file).mass[7], kMarker);
  ASSERT_TRUE(flip_a_data_bit(file));
  const std::string msg = message_of([&] { ejecta::core::verification::read_snapshot(file); });
  EXPECT_NE(msg.find("cannot read dataset '/PartType1/Masses' in '" + file.string() + "'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("the file is damaged"), std::string::npos) << msg;
}
