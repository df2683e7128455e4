// Snapshots: SWIFT/GADGET layout that h5py, h5dump, yt and ParaView (through the XDMF sidecar)
// read; only fields that exist are written; unit metadata on every dataset; SPH gas in PartType0,
// collisionless (N-body) particles in PartType1.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "ejecta/core/io/snapshot.hpp"
#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/fields.hpp"
#include "ejecta/sdk/particles.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
namespace sdk = ejecta::sdk;
using ejecta::io::particle_group;
using ejecta::test::read_text;
using ejecta::test::run_command;
using ejecta::test::scratch_dir;
using ejecta::test::shell_quote;

namespace {

constexpr std::size_t kN = 5;

const sdk::FieldSpec kStress{"stress", sdk::FieldType::symtensor, sdk::dim::pressure,
                             "DeviatoricStresses", "Deviatoric stress tensor"};
const sdk::FieldSpec kDrhoDt{"drho_dt", sdk::FieldType::real, sdk::dim::density / sdk::dim::time,
                             "", "Rate of change of density (not in snapshots)"};
const sdk::FieldSpec kAngle{"tilt", sdk::FieldType::real, sdk::dim::angle, "Tilts",
                            "An angle, which has no CGS unit"};

double x_of(std::size_t i) { return static_cast<double>(i) + 0.25; }
double y_of(std::size_t i) { return -2.0 * static_cast<double>(i); }
double z_of(std::size_t i) { return 1000.0 * static_cast<double>(i) + 0.5; }

// A hydro store without gravity: no "potential" field.
sdk::ParticleStore make_store() {
  sdk::ParticleStore s;
  for (const sdk::FieldSpec* f : std::initializer_list<const sdk::FieldSpec*>{
           &sdk::field::position, &sdk::field::velocity, &sdk::field::mass, &sdk::field::density, &sdk::field::pressure,
           &sdk::field::id, &sdk::field::smoothing_length, &kStress, &kDrhoDt})
    s.declare(*f);
  s.resize(kN);
  auto pos = s.vec3("position");
  auto vel = s.vec3("velocity");
  for (std::size_t i = 0; i < kN; ++i) {
    pos.set(i, {x_of(i), y_of(i), z_of(i)});
    vel.set(i, {1.0 * i, 2.0 * i, 3.0 * i});
    s.real("mass")[i] = 1e20 + i;
    s.real("density")[i] = 917.0 + i;
    s.real("pressure")[i] = -1e5 * i;
    s.integer("id")[i] = (std::int64_t{1} << 40) + static_cast<std::int64_t>(i);
    s.real("smoothing_length")[i] = 1e4;
    for (int c = 0; c < 6; ++c) s.component("stress", c)[i] = 10.0 * c + i;
    s.real("drho_dt")[i] = 7.0;
  }
  return s;
}

// A gravity-only (N-body) store: no smoothing length, so collisionless particles.
sdk::ParticleStore make_nbody_store() {
  sdk::ParticleStore s;
  for (const sdk::FieldSpec* f : std::initializer_list<const sdk::FieldSpec*>{
           &sdk::field::position, &sdk::field::velocity, &sdk::field::mass, &sdk::field::id, &sdk::field::potential})
    s.declare(*f);
  s.resize(kN);
  auto pos = s.vec3("position");
  auto vel = s.vec3("velocity");
  for (std::size_t i = 0; i < kN; ++i) {
    pos.set(i, {x_of(i), y_of(i), z_of(i)});
    vel.set(i, {-1.0 * i, 0.5 * i, 4.0 * i});
    s.real("mass")[i] = 3e22 + 1e6 * i;
    s.integer("id")[i] = 7 + static_cast<std::int64_t>(i);
    s.real("potential")[i] = -1e6 * (i + 1);
  }
  return s;
}

// The path of a dataset (or the group, for an empty name) in the group the writer chose for
// `store`: "/PartType0/Masses" for gas. Which group that is, is checked with literals in
// IoSnapshot.ParticleGroupIsChosenByWhatTheParticlesAre.
std::string at(const sdk::ParticleStore& store, const std::string& name = "") {
  const std::string g = "/" + particle_group(store);
  return name.empty() ? g : g + "/" + name;
}

ejecta::io::SnapshotInfo make_info() {
  ejecta::io::SnapshotInfo info;
  info.time = 1234.5;
  info.step = 42;
  info.index = 3;
  info.code_version = "ejecta 0.1.0 (git test)";
  info.scenario_yaml = "name: test\nbodies: [a, b]  # <&>\n";
  info.box_size = 8000.0;
  return info;
}

// --- minimal HDF5 readers for the checks ---------------------------------------------------

struct File {
  hid_t id;
  explicit File(const fs::path& p) : id(H5Fopen(p.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT)) {}
  ~File() {
    if (id >= 0) H5Fclose(id);
  }
};

std::vector<std::string> links(hid_t file, const std::string& group) {
  std::vector<std::string> names;
  hid_t g = H5Gopen2(file, group.c_str(), H5P_DEFAULT);
  if (g < 0) return names;
  H5Literate(
      g, H5_INDEX_NAME, H5_ITER_INC, nullptr,
      [](hid_t, const char* name, const H5L_info_t*, void* data) -> herr_t {
        static_cast<std::vector<std::string>*>(data)->push_back(name);
        return 0;
      },
      &names);
  H5Gclose(g);
  return names;
}

bool has_attr(hid_t file, const std::string& object, const std::string& name) {
  return H5Aexists_by_name(file, object.c_str(), name.c_str(), H5P_DEFAULT) > 0;
}

std::vector<double> attr_doubles(hid_t file, const std::string& object, const std::string& name) {
  std::vector<double> v;
  hid_t a = H5Aopen_by_name(file, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  if (a < 0) return v;
  hid_t s = H5Aget_space(a);
  v.resize(static_cast<std::size_t>(H5Sget_simple_extent_npoints(s)));
  H5Aread(a, H5T_NATIVE_DOUBLE, v.data());
  H5Sclose(s);
  H5Aclose(a);
  return v;
}
double attr_double(hid_t file, const std::string& object, const std::string& name) {
  auto v = attr_doubles(file, object, name);
  return v.size() == 1 ? v[0] : -999.0;
}

std::string attr_string(hid_t file, const std::string& object, const std::string& name) {
  hid_t a = H5Aopen_by_name(file, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  if (a < 0) return "<missing>";
  hid_t t = H5Aget_type(a);
  std::string out;
  if (H5Tis_variable_str(t) > 0) {
    char* p = nullptr;
    H5Aread(a, t, &p);
    out = p ? p : "";
    H5free_memory(p);
  } else {
    std::string buf(H5Tget_size(t), '\0');
    H5Aread(a, t, buf.data());
    out = buf.c_str();
  }
  H5Tclose(t);
  H5Aclose(a);
  return out;
}

H5T_class_t attr_class(hid_t file, const std::string& object, const std::string& name) {
  hid_t a = H5Aopen_by_name(file, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  hid_t t = H5Aget_type(a);
  const H5T_class_t c = H5Tget_class(t);
  H5Tclose(t);
  H5Aclose(a);
  return c;
}

std::vector<hsize_t> shape(hid_t file, const std::string& dataset) {
  hid_t d = H5Dopen2(file, dataset.c_str(), H5P_DEFAULT);
  if (d < 0) return {};
  hid_t s = H5Dget_space(d);
  std::vector<hsize_t> dims(static_cast<std::size_t>(H5Sget_simple_extent_ndims(s)));
  H5Sget_simple_extent_dims(s, dims.data(), nullptr);
  H5Sclose(s);
  H5Dclose(d);
  return dims;
}

template <class T>
std::vector<T> values(hid_t file, const std::string& dataset, hid_t mem_type) {
  std::vector<T> v;
  hid_t d = H5Dopen2(file, dataset.c_str(), H5P_DEFAULT);
  if (d < 0) return v;
  hid_t s = H5Dget_space(d);
  v.resize(static_cast<std::size_t>(H5Sget_simple_extent_npoints(s)));
  H5Dread(d, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Sclose(s);
  H5Dclose(d);
  return v;
}

H5T_class_t dataset_class(hid_t file, const std::string& dataset) {
  hid_t d = H5Dopen2(file, dataset.c_str(), H5P_DEFAULT);
  hid_t t = H5Dget_type(d);
  const H5T_class_t c = H5Tget_class(t);
  H5Tclose(t);
  H5Dclose(d);
  return c;
}

std::string xpath(const fs::path& xmf, const std::string& expr) {
  const auto r = run_command("xmllint --xpath " + shell_quote(expr) + " " + shell_quote(xmf.string()));
  EXPECT_EQ(r.exit_code, 0) << expr << "\n" << r.err;
  std::string out = r.out;
  while (!out.empty() && out.back() == '\n') out.pop_back();  // xmllint ends with a newline
  return out;
}

std::vector<std::string> dir_entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace

TEST(IoSnapshot, WritesExactlyTheFieldsThatExist) {
  const fs::path dir = scratch_dir();
  const fs::path h5 = dir / "snapshot_0003.h5";
  ejecta::io::write_snapshot(h5, make_store(), make_info());
  EXPECT_EQ(dir_entries(dir), (std::vector<std::string>{"snapshot_0003.h5", "snapshot_0003.xmf"}));

  File f(h5);
  ASSERT_GE(f.id, 0);
  const auto names = links(f.id, at(make_store()));
  const std::set<std::string> got(names.begin(), names.end());
  // The store's fields with output names, plus the singular aliases yt 4.1 reads.
  const std::set<std::string> want{"Coordinates", "Velocities",      "Masses",    "Densities",
                                   "Pressures",   "ParticleIDs",     "SmoothingLengths",
                                   "DeviatoricStresses", "SmoothingLength", "Density"};
  EXPECT_EQ(got, want);
  EXPECT_FALSE(got.contains("Potentials")) << "no potential field, so no Potentials dataset";
  EXPECT_FALSE(got.contains("Potential"));
  EXPECT_FALSE(got.contains("InternalEnergy"));

  const auto groups = links(f.id, "/");
  for (const std::string g : {"Header", "Units", "InternalCodeUnits", "Cosmology", "RuntimePars",
                              "Policy", "Parameters", "Code", "HydroScheme", "SubgridScheme"})
    EXPECT_NE(std::find(groups.begin(), groups.end(), g), groups.end()) << g;
  EXPECT_NE(std::find(groups.begin(), groups.end(), particle_group(make_store())), groups.end());
  EXPECT_EQ(std::count_if(groups.begin(), groups.end(),
                          [](const std::string& g) { return g.starts_with("PartType"); }),
            1)
      << "one particle group";
}

TEST(IoSnapshot, PotentialsAppearWhenThePotentialExists) {
  const fs::path dir = scratch_dir();
  auto store = make_store();
  store.declare(sdk::field::potential);
  store.real("potential")[2] = -3.5e6;
  ejecta::io::write_snapshot(dir / "s.h5", store, make_info());
  File f(dir / "s.h5");
  EXPECT_EQ(shape(f.id, at(store, "Potentials")), (std::vector<hsize_t>{kN}));
  EXPECT_EQ(values<double>(f.id, at(store, "Potentials"), H5T_NATIVE_DOUBLE)[2], -3.5e6);
  EXPECT_EQ(values<double>(f.id, at(store, "Potential"), H5T_NATIVE_DOUBLE)[2], -3.5e6);
  EXPECT_NE(read_text(dir / "s.xmf").find("Name=\"Potentials\""), std::string::npos);
}

TEST(IoSnapshot, ShapesAndValues) {
  const fs::path dir = scratch_dir();
  const auto store = make_store();
  ejecta::io::write_snapshot(dir / "s.h5", store, make_info());
  File f(dir / "s.h5");
  ASSERT_EQ(shape(f.id, at(store, "Coordinates")), (std::vector<hsize_t>{kN, 3}));
  ASSERT_EQ(shape(f.id, at(store, "Masses")), (std::vector<hsize_t>{kN}));
  ASSERT_EQ(shape(f.id, at(store, "DeviatoricStresses")), (std::vector<hsize_t>{kN, 6}));
  ASSERT_EQ(shape(f.id, at(store, "ParticleIDs")), (std::vector<hsize_t>{kN}));
  EXPECT_EQ(dataset_class(f.id, at(store, "Coordinates")), H5T_FLOAT);
  EXPECT_EQ(dataset_class(f.id, at(store, "ParticleIDs")), H5T_INTEGER);

  const auto pos = values<double>(f.id, at(store, "Coordinates"), H5T_NATIVE_DOUBLE);
  const auto stress = values<double>(f.id, at(store, "DeviatoricStresses"), H5T_NATIVE_DOUBLE);
  const auto mass = values<double>(f.id, at(store, "Masses"), H5T_NATIVE_DOUBLE);
  const auto ids = values<std::int64_t>(f.id, at(store, "ParticleIDs"), H5T_NATIVE_INT64);
  for (std::size_t i = 0; i < kN; ++i) {
    EXPECT_EQ(pos[3 * i + 0], x_of(i));  // rows of (x, y, z)
    EXPECT_EQ(pos[3 * i + 1], y_of(i));
    EXPECT_EQ(pos[3 * i + 2], z_of(i));
    for (int c = 0; c < 6; ++c) EXPECT_EQ(stress[6 * i + c], 10.0 * c + i);
    EXPECT_EQ(mass[i], 1e20 + i);
    EXPECT_EQ(ids[i], (std::int64_t{1} << 40) + static_cast<std::int64_t>(i));
  }
}

TEST(IoSnapshot, HeaderAndGroupAttributes) {
  const fs::path dir = scratch_dir();
  ejecta::io::write_snapshot(dir / "s.h5", make_store(), make_info());
  File f(dir / "s.h5");
  EXPECT_EQ(attr_doubles(f.id, "/Header", "NumPart_ThisFile"), (std::vector<double>{5, 0, 0, 0, 0, 0}));
  EXPECT_EQ(attr_doubles(f.id, "/Header", "NumPart_Total"), (std::vector<double>{5, 0, 0, 0, 0, 0}));
  EXPECT_EQ(attr_doubles(f.id, "/Header", "NumPart_Total_HighWord"),
            (std::vector<double>{0, 0, 0, 0, 0, 0}));
  EXPECT_EQ(attr_doubles(f.id, "/Header", "MassTable"), (std::vector<double>(6, 0.0)));
  EXPECT_EQ(attr_double(f.id, "/Header", "Time"), 1234.5);
  EXPECT_EQ(attr_double(f.id, "/Header", "Redshift"), 0.0);
  EXPECT_EQ(attr_doubles(f.id, "/Header", "BoxSize"), (std::vector<double>{8000.0, 8000.0, 8000.0}));
  EXPECT_EQ(attr_double(f.id, "/Header", "NumFilesPerSnapshot"), 1.0);
  EXPECT_EQ(attr_double(f.id, "/Header", "Omega0"), 0.0);
  EXPECT_EQ(attr_double(f.id, "/Header", "OmegaLambda"), 0.0);
  EXPECT_EQ(attr_double(f.id, "/Header", "HubbleParam"), 1.0);
  for (const char* flag : {"Flag_Sfr", "Flag_Cooling", "Flag_StellarAge", "Flag_Metals", "Flag_Feedback"})
    EXPECT_EQ(attr_double(f.id, "/Header", flag), 0.0) << flag;
  EXPECT_EQ(attr_double(f.id, "/Header", "Flag_DoublePrecision"), 1.0);
  EXPECT_EQ(attr_double(f.id, "/Header", "Dimension"), 3.0);
  EXPECT_EQ(attr_double(f.id, "/Header", "Step"), 42.0);
  EXPECT_EQ(attr_class(f.id, "/Header", "NumPart_Total"), H5T_INTEGER);
  EXPECT_EQ(attr_class(f.id, "/Header", "Dimension"), H5T_INTEGER);
  EXPECT_EQ(attr_string(f.id, "/Header", "Code"), "SWIFT");  // yt's SWIFT frontend keys on it

  for (const char* g : {"/Units", "/InternalCodeUnits"}) {
    EXPECT_EQ(attr_double(f.id, g, "Unit mass in cgs (U_M)"), 1000.0) << g;
    EXPECT_EQ(attr_double(f.id, g, "Unit length in cgs (U_L)"), 100.0) << g;
    EXPECT_EQ(attr_double(f.id, g, "Unit time in cgs (U_t)"), 1.0) << g;
    EXPECT_EQ(attr_double(f.id, g, "Unit current in cgs (U_I)"), 1.0) << g;
    EXPECT_EQ(attr_double(f.id, g, "Unit temperature in cgs (U_T)"), 1.0) << g;
  }
  EXPECT_EQ(attr_double(f.id, "/Cosmology", "Cosmological run"), 0.0);
  EXPECT_EQ(attr_double(f.id, "/RuntimePars", "PeriodicBoundariesOn"), 0.0);
  EXPECT_EQ(attr_double(f.id, "/Policy", "cosmological integration"), 0.0);
  EXPECT_EQ(attr_string(f.id, "/Parameters", "scenario"), make_info().scenario_yaml);
  EXPECT_EQ(attr_string(f.id, "/Code", "Code"), "Ejecta");
  EXPECT_EQ(attr_string(f.id, "/Code", "Version"), "ejecta 0.1.0 (git test)");
}

TEST(IoSnapshot, UnitAttributesOnEveryDataset) {
  const fs::path dir = scratch_dir();
  auto store = make_store();
  store.declare(kAngle);
  ejecta::io::write_snapshot(dir / "s.h5", store, make_info());
  File f(dir / "s.h5");

  const std::string rho = at(store, "Densities");
  EXPECT_EQ(attr_double(f.id, rho, "U_M exponent"), 1.0);
  EXPECT_EQ(attr_double(f.id, rho, "U_L exponent"), -3.0);
  EXPECT_EQ(attr_double(f.id, rho, "U_t exponent"), 0.0);
  EXPECT_EQ(attr_double(f.id, rho, "U_I exponent"), 0.0);
  EXPECT_EQ(attr_double(f.id, rho, "U_T exponent"), 0.0);
  EXPECT_EQ(attr_double(f.id, rho, "h-scale exponent"), 0.0);
  EXPECT_EQ(attr_double(f.id, rho, "a-scale exponent"), 0.0);
  EXPECT_EQ(attr_class(f.id, rho, "U_M exponent"), H5T_FLOAT);
  EXPECT_DOUBLE_EQ(attr_double(f.id, rho, "Conversion factor to CGS (not including cosmological corrections)"), 1e-3);
  EXPECT_DOUBLE_EQ(attr_double(f.id, rho, "Conversion factor to physical CGS (including cosmological corrections)"), 1e-3);
  EXPECT_EQ(attr_string(f.id, rho, "Expression for physical CGS units"), "U_M U_L^-3 [ g cm^-3 ]");
  EXPECT_EQ(attr_string(f.id, rho, "Description"), "Mass density");

  const std::string v = at(store, "Velocities");
  EXPECT_EQ(attr_double(f.id, v, "U_L exponent"), 1.0);
  EXPECT_EQ(attr_double(f.id, v, "U_t exponent"), -1.0);
  EXPECT_DOUBLE_EQ(attr_double(f.id, v, "Conversion factor to CGS (not including cosmological corrections)"), 100.0);

  const std::string p = at(store, "Pressures");  // kg m^-1 s^-2 = 10 g cm^-1 s^-2
  EXPECT_DOUBLE_EQ(attr_double(f.id, p, "Conversion factor to CGS (not including cosmological corrections)"), 10.0);

  const std::string ids = at(store, "ParticleIDs");
  EXPECT_EQ(attr_double(f.id, ids, "Conversion factor to CGS (not including cosmological corrections)"), 1.0);
  EXPECT_EQ(attr_string(f.id, ids, "Expression for physical CGS units"), "[ - ]");

  const std::string tilt = at(store, "Tilts");  // radians: dimensionless in CGS terms
  EXPECT_EQ(attr_double(f.id, tilt, "Conversion factor to CGS (not including cosmological corrections)"), 1.0);
  for (const char* e : {"U_M exponent", "U_L exponent", "U_t exponent", "U_T exponent"})
    EXPECT_EQ(attr_double(f.id, tilt, e), 0.0) << e;

  const auto names = links(f.id, at(store));
  EXPECT_EQ(names.size(), 11u);  // 9 fields with output names and 2 aliases
  for (const auto& name : names) {
    const std::string ds = at(store, name);
    for (const char* a : {"U_M exponent", "U_L exponent", "U_t exponent", "U_I exponent", "U_T exponent",
                          "h-scale exponent", "a-scale exponent",
                          "Conversion factor to CGS (not including cosmological corrections)",
                          "Conversion factor to physical CGS (including cosmological corrections)",
                          "Expression for physical CGS units", "Description"})
      EXPECT_TRUE(has_attr(f.id, ds, a)) << ds << " lacks " << a;
  }
}

TEST(IoSnapshot, XdmfSidecarIsValidAndNamesExactlyTheDatasets) {
  const fs::path dir = scratch_dir();
  const auto store = make_store();
  ejecta::io::write_snapshot(dir / "snapshot_0003.h5", store, make_info());
  const fs::path xmf = dir / "snapshot_0003.xmf";
  const auto lint = run_command("xmllint --noout " + shell_quote(xmf.string()));
  ASSERT_EQ(lint.exit_code, 0) << lint.err;

  EXPECT_EQ(xpath(xmf, "string(/Xdmf/Domain/Grid/Topology/@TopologyType)"), "Polyvertex");
  EXPECT_EQ(xpath(xmf, "string(/Xdmf/Domain/Grid/Topology/@NumberOfElements)"), "5");
  EXPECT_EQ(xpath(xmf, "string(/Xdmf/Domain/Grid/Time/@Value)"), "1234.5");
  EXPECT_EQ(xpath(xmf, "string(/Xdmf/Domain/Grid/Geometry/@GeometryType)"), "XYZ");
  EXPECT_EQ(xpath(xmf, "normalize-space(/Xdmf/Domain/Grid/Geometry/DataItem)"),
            "snapshot_0003.h5:" + at(store, "Coordinates"));
  EXPECT_EQ(xpath(xmf, "string(/Xdmf/Domain/Grid/Geometry/DataItem/@Dimensions)"), "5 3");

  // One attribute per dataset other than Coordinates, named as the dataset (no aliases).
  EXPECT_EQ(xpath(xmf, "count(/Xdmf/Domain/Grid/Attribute)"), "7");
  std::set<std::string> names;
  for (int i = 1; i <= 7; ++i)
    names.insert(xpath(xmf, "string(/Xdmf/Domain/Grid/Attribute[" + std::to_string(i) + "]/@Name)"));
  EXPECT_EQ(names, (std::set<std::string>{"Velocities", "Masses", "Densities", "Pressures",
                                          "ParticleIDs", "SmoothingLengths", "DeviatoricStresses"}));
  const std::string a = "/Xdmf/Domain/Grid/Attribute";
  EXPECT_EQ(xpath(xmf, "string(" + a + "[@Name='Velocities']/@AttributeType)"), "Vector");
  EXPECT_EQ(xpath(xmf, "string(" + a + "[@Name='Velocities']/DataItem/@Dimensions)"), "5 3");
  EXPECT_EQ(xpath(xmf, "string(" + a + "[@Name='Masses']/@AttributeType)"), "Scalar");
  EXPECT_EQ(xpath(xmf, "string(" + a + "[@Name='Masses']/DataItem/@Dimensions)"), "5");
  EXPECT_EQ(xpath(xmf, "string(" + a + "[@Name='Masses']/DataItem/@NumberType)"), "Float");
  EXPECT_EQ(xpath(xmf, "string(" + a + "[@Name='Masses']/DataItem/@Precision)"), "8");
  EXPECT_EQ(xpath(xmf, "string(" + a + "[@Name='Masses']/DataItem/@Format)"), "HDF");
  EXPECT_EQ(xpath(xmf, "string(" + a + "[@Name='DeviatoricStresses']/@AttributeType)"), "Tensor6");
  EXPECT_EQ(xpath(xmf, "string(" + a + "[@Name='DeviatoricStresses']/DataItem/@Dimensions)"), "5 6");
  EXPECT_EQ(xpath(xmf, "string(" + a + "[@Name='ParticleIDs']/DataItem/@NumberType)"), "Int");
  EXPECT_EQ(xpath(xmf, "string(" + a + "[@Name='ParticleIDs']/DataItem/@Precision)"), "8");
  EXPECT_EQ(xpath(xmf, "normalize-space(" + a + "[@Name='Densities']/DataItem)"),
            "snapshot_0003.h5:" + at(store, "Densities"));
}

TEST(IoSnapshot, XdmfEscapesNamesAndTheHdf5FileIsReadableUnderThem) {
  const fs::path dir = scratch_dir();
  auto store = make_store();
  const sdk::FieldSpec odd{"odd", sdk::FieldType::real, sdk::dim::none, "A&B<\"C\">'", "odd name"};
  store.declare(odd);
  ejecta::io::write_snapshot(dir / "s&t.h5", store, make_info());
  const fs::path xmf = dir / "s&t.xmf";
  const auto lint = run_command("xmllint --noout " + shell_quote(xmf.string()));
  ASSERT_EQ(lint.exit_code, 0) << lint.err << read_text(xmf);
  EXPECT_EQ(xpath(xmf, "string(/Xdmf/Domain/Grid/Attribute[last()]/@Name)"), "A&B<\"C\">'");
  EXPECT_EQ(xpath(xmf, "normalize-space(/Xdmf/Domain/Grid/Attribute[last()]/DataItem)"),
            "s&t.h5:" + at(store, "A&B<\"C\">'"));
  File f(dir / "s&t.h5");
  EXPECT_EQ(shape(f.id, at(store, "A&B<\"C\">'")), (std::vector<hsize_t>{kN}));
}

TEST(IoSnapshot, H5dumpReadsTheFile) {
  const fs::path dir = scratch_dir();
  ejecta::io::write_snapshot(dir / "s.h5", make_store(), make_info());
  const auto r = run_command("h5dump -H " + shell_quote((dir / "s.h5").string()));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("DATASET \"Coordinates\""), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("( 5, 3 )"), std::string::npos);
}

TEST(IoSnapshot, H5pyReadsCoordinatesAndTheAttributesYtNeeds) {
  const fs::path dir = scratch_dir();
  ejecta::io::write_snapshot(dir / "s.h5", make_store(), make_info());
  const std::string script =
      "import sys, h5py\n"
      "f = h5py.File(sys.argv[1], 'r')\n"
      "p = f[sys.argv[2]]\n"
      "c = p['Coordinates'][...]\n"
      "assert c.shape == (5, 3), c.shape\n"
      "for i in range(5):\n"
      "    assert c[i].tolist() == [i + 0.25, -2.0 * i, 1000.0 * i + 0.5], c[i]\n"
      "h = f['Header'].attrs\n"
      "assert h['Code'].decode('utf-8') == 'SWIFT'\n"  // what yt's SWIFT frontend does
      "assert list(h['NumPart_ThisFile']) == [5, 0, 0, 0, 0, 0]\n"
      "assert float(h['Time']) == 1234.5\n"
      "assert len(h['BoxSize']) == 3\n"
      "u = f['Units'].attrs\n"
      "assert float(u['Unit length in cgs (U_L)']) == 100.0\n"
      "assert int(f['Policy'].attrs['cosmological integration']) == 0\n"
      "assert int(f['RuntimePars'].attrs['PeriodicBoundariesOn']) == 0\n"
      "for g in ('Parameters', 'HydroScheme', 'SubgridScheme'): dict(f[g].attrs)\n"
      "assert p['SmoothingLength'].shape == (5,)\n"
      "d = p['Densities']\n"
      "assert d.attrs['U_L exponent'] == -3.0\n"
      "assert abs(d.attrs['Conversion factor to CGS (not including cosmological corrections)'] - 1e-3) < 1e-18\n"
      "print('ok')\n";
  const auto r = run_command("/usr/bin/python3 -c " + shell_quote(script) + " " +
                             shell_quote((dir / "s.h5").string()) + " " +
                             shell_quote(particle_group(make_store())));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "ok\n");
}

TEST(IoSnapshot, OverwritesAtomicallyAndLeavesNoTemporaries) {
  const fs::path dir = scratch_dir();
  auto store = make_store();
  ejecta::io::write_snapshot(dir / "s.h5", store, make_info());
  store.resize(2);
  auto info = make_info();
  info.time = 99.0;
  ejecta::io::write_snapshot(dir / "s.h5", store, info);
  EXPECT_EQ(dir_entries(dir), (std::vector<std::string>{"s.h5", "s.xmf"}));
  File f(dir / "s.h5");
  EXPECT_EQ(shape(f.id, at(store, "Coordinates")), (std::vector<hsize_t>{2, 3}));
  EXPECT_EQ(attr_double(f.id, "/Header", "Time"), 99.0);
  EXPECT_EQ(xpath(dir / "s.xmf", "string(/Xdmf/Domain/Grid/Time/@Value)"), "99");
}

TEST(IoSnapshot, FailureNamesTheFileAndLeavesNothingBehind) {
  const fs::path dir = scratch_dir();
  const fs::path h5 = dir / "missing" / "s.h5";
  try {
    ejecta::io::write_snapshot(h5, make_store(), make_info());
    FAIL() << "expected RuntimeError";
  } catch (const sdk::RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find(h5.string()), std::string::npos) << e.what();
  }
  EXPECT_TRUE(dir_entries(dir).empty());
}

TEST(IoSnapshot, DuplicateOutputNamesAreRefusedBeforeAnythingIsWritten) {
  const fs::path dir = scratch_dir();
  auto store = make_store();
  store.declare({"rho2", sdk::FieldType::real, sdk::dim::density, "Densities", "again"});
  EXPECT_THROW(ejecta::io::write_snapshot(dir / "s.h5", store, make_info()), sdk::RuntimeError);
  EXPECT_TRUE(dir_entries(dir).empty());
}

TEST(IoSnapshot, EmptyStoreStillGivesValidFiles) {
  const fs::path dir = scratch_dir();
  sdk::ParticleStore store;
  ejecta::io::write_snapshot(dir / "s.h5", store, make_info());
  File f(dir / "s.h5");
  ASSERT_GE(f.id, 0);
  EXPECT_EQ(particle_group(store), "PartType1");  // no smoothing length: not gas
  EXPECT_GE(H5Oexists_by_name(f.id, at(store).c_str(), H5P_DEFAULT), 1);
  EXPECT_TRUE(links(f.id, at(store)).empty());
  EXPECT_EQ(attr_doubles(f.id, "/Header", "NumPart_ThisFile"), (std::vector<double>(6, 0.0)));
  EXPECT_EQ(run_command("xmllint --noout " + shell_quote((dir / "s.xmf").string())).exit_code, 0);
}

TEST(IoSnapshot, TimeSeriesListsEverySnapshotWithItsTime) {
  const fs::path dir = scratch_dir();
  const auto store = make_store();
  std::vector<ejecta::io::SnapshotRecord> records;
  fs::create_directories(dir / "snapshots");
  const std::vector<double> times{0.0, 0.5, 1e3 / 3.0};
  for (std::size_t k = 0; k < times.size(); ++k) {
    const std::string name = "snapshot_000" + std::to_string(k) + ".h5";
    auto info = make_info();
    info.time = times[k];
    info.index = static_cast<std::int64_t>(k);
    ejecta::io::write_snapshot(dir / "snapshots" / name, store, info);
    records.push_back({fs::path("snapshots") / name, times[k]});
  }
  const fs::path xmf = dir / "run.xmf";
  ejecta::io::write_time_series_xdmf(xmf, records, store);

  ASSERT_EQ(run_command("xmllint --noout " + shell_quote(xmf.string())).exit_code, 0);
  const std::string coll = "/Xdmf/Domain/Grid[@GridType='Collection' and @CollectionType='Temporal']";
  EXPECT_EQ(xpath(xmf, "count(" + coll + ")"), "1");
  EXPECT_EQ(xpath(xmf, "count(" + coll + "/Grid)"), "3");
  for (std::size_t k = 0; k < times.size(); ++k) {
    const std::string g = coll + "/Grid[" + std::to_string(k + 1) + "]";
    EXPECT_DOUBLE_EQ(std::stod(xpath(xmf, "string(" + g + "/Time/@Value)")), times[k]);
    EXPECT_EQ(xpath(xmf, "normalize-space(" + g + "/Geometry/DataItem)"),
              "snapshots/snapshot_000" + std::to_string(k) + ".h5:" + at(store, "Coordinates"));
    EXPECT_EQ(xpath(xmf, "count(" + g + "/Attribute)"), "7");
  }
  // The exact time survives (shortest round-trip formatting).
  EXPECT_EQ(std::stod(xpath(xmf, "string(" + coll + "/Grid[3]/Time/@Value)")), 1e3 / 3.0);
  EXPECT_EQ(xpath(xmf, "count(//Attribute[@Name='Potentials'])"), "0");
}

TEST(IoSnapshot, TimeSeriesIsRewrittenAtomically) {
  const fs::path dir = scratch_dir();
  const auto store = make_store();
  ejecta::io::write_time_series_xdmf(dir / "run.xmf", {{"a.h5", 0.0}}, store);
  ejecta::io::write_time_series_xdmf(dir / "run.xmf", {{"a.h5", 0.0}, {"b.h5", 1.0}}, store);
  EXPECT_EQ(dir_entries(dir), std::vector<std::string>{"run.xmf"});
  EXPECT_EQ(xpath(dir / "run.xmf", "count(//Grid[@CollectionType='Temporal']/Grid)"), "2");
}

TEST(IoSnapshot, TimeSeriesAppendsInPlaceToTheBytesOfTheWholeFile) {
  // Issue 22, item 7: the run's snapshots.xmf grows by one grid per snapshot, written over the
  // closing tags; after every append the file is the one write_time_series_xdmf makes of the
  // whole list, byte for byte, and valid XML. 3000 snapshots take a fraction of a second (the
  // whole-file rewrite wrote 3000 x 1500 grids, about 7 GB).
  const fs::path dir = scratch_dir();
  const auto store = make_store();
  std::vector<ejecta::io::SnapshotRecord> records;
  const fs::path appended = dir / "appended.xmf", whole = dir / "whole.xmf";
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < 3000; ++k) {
    records.push_back({"snapshot_" + std::to_string(k) + ".h5", 0.1 * k});
    ejecta::io::append_time_series_xdmf(appended, records, store);
    if (k < 5 || k % 1000 == 999) {
      ejecta::io::write_time_series_xdmf(whole, records, store);
      ASSERT_EQ(read_text(appended), read_text(whole)) << "after " << k + 1 << " snapshots";
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("3000 appends and 7 whole-file writes: %.2f s\n", seconds);
  EXPECT_EQ(run_command("xmllint --noout " + shell_quote(appended.string())).exit_code, 0);
  EXPECT_EQ(xpath(appended, "count(//Grid[@CollectionType='Temporal']/Grid)"), "3000");
#if !defined(__SANITIZE_ADDRESS__)
  EXPECT_LT(seconds, 20.0);
#endif
  // A file that does not end as this writer leaves it (cut short, or someone else's) is
  // rewritten whole, never appended to.
  {
    std::string text = read_text(appended);
    text.resize(text.size() - 10);
    std::ofstream(appended, std::ios::binary | std::ios::trunc) << text;
  }
  records.push_back({"snapshot_3000.h5", 300.0});
  ejecta::io::append_time_series_xdmf(appended, records, store);
  ejecta::io::write_time_series_xdmf(whole, records, store);
  EXPECT_EQ(read_text(appended), read_text(whole));
}

TEST(IoSnapshot, YtLoadsItWithUnits) {
  if (run_command("/usr/bin/python3 -c 'import yt'").exit_code != 0)
    GTEST_SKIP() << "Debian's python3-yt is not installed for /usr/bin/python3";
  const fs::path dir = scratch_dir();
  auto store = make_store();
  store.declare(sdk::field::internal_energy);
  for (std::size_t i = 0; i < kN; ++i) {  // yt's domain is [0, BoxSize]: keep every particle in it
    store.vec3("position").set(i, {1000.0 + i, 2000.0, 3000.0 + 100.0 * i});
    store.real("internal_energy")[i] = 2.5e5;
  }
  ejecta::io::write_snapshot(dir / "snapshot_0003.h5", store, make_info());
  const std::string script =
      "import sys, yt\n"
      "yt.set_log_level(50)\n"
      "ds = yt.load(sys.argv[1])\n"
      "assert type(ds).__name__ == 'SwiftDataset', type(ds)\n"
      "assert abs(float(ds.current_time.in_units('s')) - 1234.5) < 1e-9\n"
      "assert abs(float(ds.domain_right_edge[0].in_units('m')) - 8000.0) < 1e-6\n"
      "ad = ds.all_data()\n"
      "g = sys.argv[2]\n"
      "m = ad[g, 'Mass']\n"
      "assert len(m) == 5, len(m)\n"
      "assert abs(float(m.sum().in_units('kg')) / (5e20 + 10) - 1) < 1e-12\n"
      "rho = ad['gas', 'density'].in_units('kg/m**3')\n"
      "assert abs(float(rho[0]) - 917.0) < 1e-9, rho\n"
      "x = ad[g, 'particle_position'].in_units('km')\n"
      "assert abs(float(x[4][2]) - 3.4) < 1e-12, x\n"
      "h = ad[g, 'smoothing_length'].in_units('m')\n"
      "assert abs(float(h[0]) - 1e4) < 1e-9\n"
      "v = ad[g, 'particle_velocity'].in_units('m/s')\n"
      "assert abs(float(v[3][1]) - 6.0) < 1e-12\n"
      "u = ad[g, 'InternalEnergy'].in_units('J/kg')\n"
      "assert abs(float(u[0]) - 2.5e5) < 1e-6\n"
      "print('ok')\n";
  const auto r = run_command("/usr/bin/python3 -c " + shell_quote(script) + " " +
                             shell_quote((dir / "snapshot_0003.h5").string()) + " " +
                             shell_quote(particle_group(store)));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "ok\n") << r.err;
}

// --- which group: SPH gas in PartType0, collisionless particles in PartType1 -----------------

TEST(IoSnapshot, ParticleGroupIsChosenByWhatTheParticlesAre) {
  EXPECT_EQ(particle_group(make_store()), "PartType0");  // has a smoothing length: SPH gas
  EXPECT_EQ(particle_group(make_nbody_store()), "PartType1");
  EXPECT_EQ(particle_group(sdk::ParticleStore{}), "PartType1");
  auto gas_without_density = make_nbody_store();
  gas_without_density.declare(sdk::field::smoothing_length);
  EXPECT_EQ(particle_group(gas_without_density), "PartType0");

  // The file holds that group and no other.
  const fs::path dir = scratch_dir();
  ejecta::io::write_snapshot(dir / "gas.h5", make_store(), make_info());
  ejecta::io::write_snapshot(dir / "nbody.h5", make_nbody_store(), make_info());
  File gas(dir / "gas.h5"), nbody(dir / "nbody.h5");
  ASSERT_GE(gas.id, 0);
  ASSERT_GE(nbody.id, 0);
  EXPECT_GT(H5Lexists(gas.id, "PartType0", H5P_DEFAULT), 0);
  EXPECT_EQ(H5Lexists(gas.id, "PartType1", H5P_DEFAULT), 0);
  EXPECT_GT(H5Lexists(nbody.id, "PartType1", H5P_DEFAULT), 0);
  EXPECT_EQ(H5Lexists(nbody.id, "PartType0", H5P_DEFAULT), 0);
}

TEST(IoSnapshot, NBodyStoreIsWrittenAsCollisionlessParticles) {
  const fs::path dir = scratch_dir();
  const auto store = make_nbody_store();
  ejecta::io::write_snapshot(dir / "s.h5", store, make_info());
  File f(dir / "s.h5");
  ASSERT_GE(f.id, 0);
  ASSERT_EQ(at(store), "/PartType1");

  // The fields, plus "Potential" (the name yt 4.1 gives units to); no gas aliases.
  const auto names = links(f.id, at(store));
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()),
            (std::set<std::string>{"Coordinates", "Velocities", "Masses", "ParticleIDs",
                                   "Potentials", "Potential"}));

  // Counted in slot 1, as SWIFT counts dark matter.
  EXPECT_EQ(attr_doubles(f.id, "/Header", "NumPart_ThisFile"), (std::vector<double>{0, 5, 0, 0, 0, 0}));
  EXPECT_EQ(attr_doubles(f.id, "/Header", "NumPart_Total"), (std::vector<double>{0, 5, 0, 0, 0, 0}));
  EXPECT_EQ(attr_doubles(f.id, "/Header", "NumPart_Total_HighWord"), (std::vector<double>(6, 0.0)));
  EXPECT_EQ(attr_doubles(f.id, "/Header", "MassTable"), (std::vector<double>(6, 0.0)));

  ASSERT_EQ(shape(f.id, "/PartType1/Coordinates"), (std::vector<hsize_t>{kN, 3}));
  ASSERT_EQ(shape(f.id, "/PartType1/Velocities"), (std::vector<hsize_t>{kN, 3}));
  const auto pos = values<double>(f.id, "/PartType1/Coordinates", H5T_NATIVE_DOUBLE);
  const auto vel = values<double>(f.id, "/PartType1/Velocities", H5T_NATIVE_DOUBLE);
  const auto mass = values<double>(f.id, "/PartType1/Masses", H5T_NATIVE_DOUBLE);
  const auto ids = values<std::int64_t>(f.id, "/PartType1/ParticleIDs", H5T_NATIVE_INT64);
  const auto phi = values<double>(f.id, "/PartType1/Potentials", H5T_NATIVE_DOUBLE);
  const auto phi_alias = values<double>(f.id, "/PartType1/Potential", H5T_NATIVE_DOUBLE);
  ASSERT_EQ(mass.size(), kN);
  ASSERT_EQ(ids.size(), kN);
  ASSERT_EQ(phi.size(), kN);
  ASSERT_EQ(phi_alias.size(), kN);
  for (std::size_t i = 0; i < kN; ++i) {
    EXPECT_EQ(pos[3 * i + 0], x_of(i));
    EXPECT_EQ(pos[3 * i + 1], y_of(i));
    EXPECT_EQ(pos[3 * i + 2], z_of(i));
    EXPECT_EQ(vel[3 * i + 2], 4.0 * i);
    EXPECT_EQ(mass[i], 3e22 + 1e6 * i);
    EXPECT_EQ(ids[i], 7 + static_cast<std::int64_t>(i));
    EXPECT_EQ(phi[i], -1e6 * (i + 1));
    EXPECT_EQ(phi_alias[i], phi[i]);
  }
  const std::string m = at(store, "Masses");
  EXPECT_EQ(attr_double(f.id, m, "U_M exponent"), 1.0);
  EXPECT_EQ(attr_double(f.id, m, "Conversion factor to CGS (not including cosmological corrections)"), 1000.0);
  EXPECT_EQ(attr_string(f.id, m, "Expression for physical CGS units"), "U_M [ g ]");
  for (const auto& name : names)
    EXPECT_TRUE(has_attr(f.id, at(store, name), "U_L exponent")) << name;
}

TEST(IoSnapshot, GasAliasesAreNotWrittenForCollisionlessParticles) {
  // Collisionless particles with a density (no smoothing length): the plural dataset is written,
  // but "Density" is a gas name that yt would take for the gas density.
  const fs::path dir = scratch_dir();
  auto store = make_nbody_store();
  store.declare(sdk::field::density);
  store.declare(sdk::field::internal_energy);
  ejecta::io::write_snapshot(dir / "s.h5", store, make_info());
  File f(dir / "s.h5");
  const auto names = links(f.id, "/PartType1");
  const std::set<std::string> got(names.begin(), names.end());
  EXPECT_TRUE(got.contains("Densities"));
  EXPECT_TRUE(got.contains("InternalEnergies"));
  EXPECT_TRUE(got.contains("Potential"));
  EXPECT_FALSE(got.contains("Density"));
  EXPECT_FALSE(got.contains("InternalEnergy"));
  EXPECT_FALSE(got.contains("SmoothingLength"));
}

TEST(IoSnapshot, NBodyXdmfNamesThePartType1Datasets) {
  const fs::path dir = scratch_dir();
  const auto store = make_nbody_store();
  ejecta::io::write_snapshot(dir / "snapshot_0000.h5", store, make_info());
  ejecta::io::write_snapshot(dir / "snapshot_0001.h5", store, make_info());
  ejecta::io::write_time_series_xdmf(dir / "run.xmf",
                                     {{"snapshot_0000.h5", 0.0}, {"snapshot_0001.h5", 1.0}}, store);
  for (const char* name : {"snapshot_0000.xmf", "run.xmf"}) {
    const fs::path xmf = dir / name;
    const auto lint = run_command("xmllint --noout " + shell_quote(xmf.string()));
    ASSERT_EQ(lint.exit_code, 0) << lint.err << read_text(xmf);
    const int grids = std::string(name) == "run.xmf" ? 2 : 1;
    // Coordinates plus 4 attributes (no aliases) per grid, every one in PartType1.
    EXPECT_EQ(xpath(xmf, "count(//DataItem)"), std::to_string(5 * grids)) << name;
    EXPECT_EQ(xpath(xmf, "count(//DataItem[contains(., ':/PartType1/')])"), std::to_string(5 * grids))
        << name;
    EXPECT_EQ(xpath(xmf, "count(//DataItem[contains(., 'PartType0')])"), "0") << name;
    EXPECT_EQ(xpath(xmf, "normalize-space((//Grid[@GridType='Uniform'])[1]/Geometry/DataItem)"),
              "snapshot_0000.h5:/PartType1/Coordinates")
        << name;
    EXPECT_EQ(xpath(xmf, "normalize-space((//Grid[@GridType='Uniform'])[last()]/Attribute[@Name='Masses']/DataItem)"),
              std::string(grids == 2 ? "snapshot_0001.h5" : "snapshot_0000.h5") + ":/PartType1/Masses")
        << name;
    EXPECT_EQ(xpath(xmf, "string((//Grid[@GridType='Uniform'])[1]/Attribute[@Name='Potentials']/@AttributeType)"),
              "Scalar")
        << name;
  }
  // Every dataset the sidecar names exists in the file.
  File f(dir / "snapshot_0000.h5");
  for (const char* ds : {"Coordinates", "Velocities"})
    EXPECT_EQ(shape(f.id, std::string("/PartType1/") + ds), (std::vector<hsize_t>{kN, 3})) << ds;
  for (const char* ds : {"Masses", "ParticleIDs", "Potentials"})
    EXPECT_EQ(shape(f.id, std::string("/PartType1/") + ds), (std::vector<hsize_t>{kN})) << ds;
}

TEST(IoSnapshot, H5pyReadsAnNBodySnapshot) {
  const fs::path dir = scratch_dir();
  ejecta::io::write_snapshot(dir / "s.h5", make_nbody_store(), make_info());
  const std::string script =
      "import sys, h5py\n"
      "f = h5py.File(sys.argv[1], 'r')\n"
      "assert 'PartType0' not in f, list(f)\n"
      "p = f['PartType1']\n"
      "assert sorted(p) == ['Coordinates', 'Masses', 'ParticleIDs', 'Potential', 'Potentials', 'Velocities'], sorted(p)\n"
      "assert p['Coordinates'].shape == (5, 3)\n"
      "assert p['Masses'][...].tolist() == [3e22 + 1e6 * i for i in range(5)]\n"
      "assert p['ParticleIDs'].dtype.kind == 'i'\n"
      "assert p['Masses'].attrs['U_M exponent'] == 1.0\n"
      "assert list(f['Header'].attrs['NumPart_ThisFile']) == [0, 5, 0, 0, 0, 0]\n"
      "assert list(f['Header'].attrs['NumPart_Total']) == [0, 5, 0, 0, 0, 0]\n"
      "print('ok')\n";
  const auto r = run_command("/usr/bin/python3 -c " + shell_quote(script) + " " +
                             shell_quote((dir / "s.h5").string()));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "ok\n");
}

// Coordinates = positions + Header/Shift, each to the rounding of that one addition, and inside
// [0, BoxSize]^3 when the box and shift are fitted as the snapshot sink fits them.
TEST(IoSnapshot, CoordinatesAreThePositionsShiftedIntoTheBox) {
  for (auto* make : {&make_nbody_store, &make_store}) {
    auto store = make();
    SCOPED_TRACE(particle_group(store));
    // Off-centre positions, some negative, on scales from 1e-3 m to 1e7 m.
    auto pos = store.vec3("position");
    for (std::size_t i = 0; i < kN; ++i)
      pos.set(i, {-6.4e6 + 1e-3 * i + 1.1e6 * (i % 2), 3.7e6 - 2.3e6 * i, 1.0 / 3.0 + 0.1 * i});
    // The fit of snapshot_sink.cpp: a cube 5 % larger than the extent, centred.
    double lo[3], hi[3];
    for (int k = 0; k < 3; ++k) {
      const auto c = store.component("position", k);
      lo[k] = *std::min_element(c.begin(), c.end());
      hi[k] = *std::max_element(c.begin(), c.end());
    }
    auto info = make_info();
    info.box_size = 1.05 * std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
    for (int k = 0; k < 3; ++k) info.shift[k] = 0.5 * info.box_size - 0.5 * (lo[k] + hi[k]);

    const fs::path dir = scratch_dir();
    ejecta::io::write_snapshot(dir / "s.h5", store, info);
    File f(dir / "s.h5");
    ASSERT_GE(f.id, 0);
    const auto shift = attr_doubles(f.id, "/Header", "Shift");
    ASSERT_EQ(shift, (std::vector<double>{info.shift[0], info.shift[1], info.shift[2]}));
    ASSERT_NE(shift[0], 0.0);
    const double box = attr_doubles(f.id, "/Header", "BoxSize").at(0);
    const auto coords = values<double>(f.id, at(store, "Coordinates"), H5T_NATIVE_DOUBLE);
    ASSERT_EQ(coords.size(), 3 * kN);
    for (std::size_t i = 0; i < kN; ++i)
      for (int k = 0; k < 3; ++k) {
        const double x = store.component("position", k)[i];
        const double c = coords[3 * i + k];
        EXPECT_EQ(c, x + shift[k]) << i << "," << k;  // exactly the one rounded addition
        // Coordinates - Shift recovers the position to the rounding of that addition.
        const double ulp = std::numeric_limits<double>::epsilon() * std::max(std::abs(c), std::abs(shift[k]));
        EXPECT_LE(std::abs((c - shift[k]) - x), ulp) << i << "," << k;
        EXPECT_GE(c, 0.0) << i << "," << k;
        EXPECT_LE(c, box) << i << "," << k;
      }
  }
}

TEST(IoSnapshot, YtLoadsAnNBodySnapshotWithUnits) {
  if (run_command("/usr/bin/python3 -c 'import yt'").exit_code != 0)
    GTEST_SKIP() << "Debian's python3-yt is not installed for /usr/bin/python3";
  const fs::path dir = scratch_dir();
  auto store = make_nbody_store();
  for (std::size_t i = 0; i < kN; ++i)  // yt's domain is [0, BoxSize]: keep every particle in it
    store.vec3("position").set(i, {1000.0 + i, 2000.0, 3000.0 + 100.0 * i});
  ejecta::io::write_snapshot(dir / "snapshot_0003.h5", store, make_info());
  const std::string script =
      "import sys, yt\n"
      "yt.set_log_level(50)\n"
      "ds = yt.load(sys.argv[1])\n"
      "assert type(ds).__name__ == 'SwiftDataset', type(ds)\n"
      "ptypes = sorted({t for t, _ in ds.field_list if t.startswith('PartType')})\n"
      "assert ptypes == ['PartType1'], ptypes\n"
      "ad = ds.all_data()\n"
      // yt 4.1's SWIFT reader lists the "Masses" dataset as the field "Mass" (and as
      // "particle_mass"); ('PartType1', 'Masses') is no field there, for SWIFT's files too.
      "m = ad['PartType1', 'Mass']\n"
      "assert len(m) == 5, len(m)\n"
      "assert str(m.in_base('mks').units) == 'kg', m.units\n"
      "assert abs(float(m.sum().in_units('kg')) / (5 * 3e22 + 1e7) - 1) < 1e-12, m\n"
      "assert abs(float(ad['PartType1', 'particle_mass'].max().in_units('kg')) / (3e22 + 4e6) - 1) < 1e-12\n"
      "assert abs(float(ad['all', 'particle_mass'].sum().in_units('kg')) / (5 * 3e22 + 1e7) - 1) < 1e-12\n"
      "x = ad['PartType1', 'particle_position'].in_units('km')\n"
      "assert abs(float(x[4][2]) - 3.4) < 1e-12, x\n"
      "assert str(ad['PartType1', 'Coordinates'].in_base('mks').units) == 'm'\n"
      "v = ad['PartType1', 'particle_velocity'].in_units('m/s')\n"
      "assert abs(float(v[3][2]) - 12.0) < 1e-12, v\n"
      "ids = ad['PartType1', 'particle_index']\n"
      "assert sorted(int(i) for i in ids) == [7, 8, 9, 10, 11], ids\n"
      "phi = ad['PartType1', 'Potential'].in_units('m**2/s**2')\n"
      "assert abs(float(phi.min()) + 5e6) < 1e-6, phi\n"
      "print('ok')\n";
  const auto r = run_command("/usr/bin/python3 -c " + shell_quote(script) + " " +
                             shell_quote((dir / "snapshot_0003.h5").string()));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "ok\n") << r.err;
}
