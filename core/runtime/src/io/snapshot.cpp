// HDF5 snapshots laid out like SWIFT/GADGET snapshots, an XDMF sidecar per snapshot and a
// time-series XDMF for the run.
//
// Layout (what readers rely on):
//   /Header       GADGET attributes (NumPart_*, MassTable, Time, BoxSize, Flag_*, ...). "Code" is
//                 "SWIFT" so that yt's SWIFT frontend claims the file and reads the /Units group
//                 (its GADGET frontend would assume cosmological kpc/h units); the real writer
//                 is named in /Code.
//   /Units, /InternalCodeUnits   SWIFT unit attributes; Ejecta writes SI, so U_M = 1000 g,
//                 U_L = 100 cm, U_t = 1 s.
//   /Cosmology, /RuntimePars, /Policy, /HydroScheme, /SubgridScheme, /Parameters, /Code
//                 groups that yt's SWIFT frontend opens.
//   /PartTypeK    the particles, in one group chosen by what they are (particle_group): K = 0,
//                 SPH gas, when the store has a smoothing length; K = 1, collisionless (N-body),
//                 otherwise, as SWIFT writes dark matter. yt's SWIFT frontend takes PartType0 to
//                 be SPH gas and reads its "SmoothingLength" to select particles, so a gravity-only
//                 store in PartType0 would not load. The Header's NumPart_* count them in slot K.
//   /PartTypeK/<output_name>  one dataset per store field with an output name: real N,
//                 vec3 N x 3, symtensor N x 6 (xx, xy, xz, yy, yz, zz), integer N (int64), each
//                 with SWIFT's unit attributes. Only fields that exist in the store are written.
//                 Coordinates are the positions plus the Header attribute "Shift".
//   /PartType0/{SmoothingLength, Density, InternalEnergy, Potential},
//   /PartType1/Potential  hard links to the plural datasets, written only where the plural one
//                 exists: the singular names are the ones yt 4.1 knows (its SPH field list, which
//                 serves every particle type, attaches units only to the names it knows; Masses,
//                 Coordinates, Velocities and ParticleIDs it knows as written). The first three
//                 are gas quantities and are linked only for gas.
#include "ejecta/core/io/snapshot.hpp"

#include <hdf5.h>

#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <set>

#include "ejecta/core/io/atomic_file.hpp"
#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/fields.hpp"
#include "ejecta/sdk/format.hpp"
#include "ejecta/core/io/hdf5_util.hpp"

namespace ejecta::io {

namespace fs = std::filesystem;

namespace {

using namespace h5;  // NOLINT: the shared HDF5 plumbing (hdf5_util.hpp)

// String attributes as yt reads them (checkpoint.cpp writes its own, with its own messages).
// A fixed-length, NUL-terminated UTF-8 string (h5py returns bytes; yt calls .decode on them).
void attr_string(hid_t obj, const std::string& name, const std::string& v, const std::string& where) {
  const std::string what = "string type for attribute '" + name + "' of " + where;
  Handle type = make(H5Tcopy(H5T_C_S1), H5Tclose, "cannot create " + what);
  check(H5Tset_size(type, v.size() + 1), "cannot size " + what);
  check(H5Tset_strpad(type, H5T_STR_NULLTERM), "cannot set padding of " + what);
  check(H5Tset_cset(type, H5T_CSET_UTF8), "cannot set character set of " + what);
  write_attr(obj, name, type, type, {}, v.c_str(), where);
}

// A variable-length string: no 64 KiB attribute limit (the text lives in the global heap).
void attr_long_string(hid_t obj, const std::string& name, const std::string& v,
                      const std::string& where) {
  const std::string what = "string type for attribute '" + name + "' of " + where;
  Handle type = make(H5Tcopy(H5T_C_S1), H5Tclose, "cannot create " + what);
  check(H5Tset_size(type, H5T_VARIABLE), "cannot size " + what);
  check(H5Tset_cset(type, H5T_CSET_UTF8), "cannot set character set of " + what);
  const char* p = v.c_str();
  write_attr(obj, name, type, type, {}, &p, where);
}

// ---------------------------------------------------------------------------------------------
// Units: Ejecta stores SI. SWIFT's per-dataset metadata gives exponents of the code units and
// the factor to CGS; with U_M = 1 kg = 1000 g and U_L = 1 m = 100 cm that factor is
// 1000^M * 100^L. Plane angle (radian) has no CGS unit of its own: dimensionless, factor 1.

double cgs_factor(const sdk::Dimension& d) { return std::pow(10.0, 3 * d.mass + 2 * d.length); }

std::string cgs_expression(const sdk::Dimension& d) {
  std::string units, cgs;
  auto add = [](std::string& s, const char* sym, int e) {
    if (e == 0) return;
    if (!s.empty()) s += ' ';
    s += sym;
    if (e != 1) s += "^" + std::to_string(e);
  };
  add(units, "U_M", d.mass);
  add(units, "U_L", d.length);
  add(units, "U_t", d.time);
  add(units, "U_T", d.temperature);
  add(cgs, "g", d.mass);
  add(cgs, "cm", d.length);
  add(cgs, "s", d.time);
  add(cgs, "K", d.temperature);
  if (cgs.empty()) return "[ - ]";
  return units + " [ " + cgs + " ]";
}

void unit_attributes(hid_t dset, const sdk::FieldSpec& spec, const std::string& where) {
  const sdk::Dimension& d = spec.dimension;
  attr_float(dset, "U_M exponent", d.mass, where);
  attr_float(dset, "U_L exponent", d.length, where);
  attr_float(dset, "U_t exponent", d.time, where);
  attr_float(dset, "U_I exponent", 0.0F, where);
  attr_float(dset, "U_T exponent", d.temperature, where);
  attr_float(dset, "h-scale exponent", 0.0F, where);
  attr_float(dset, "a-scale exponent", 0.0F, where);
  const double f = cgs_factor(d);
  attr_double(dset, "Conversion factor to CGS (not including cosmological corrections)", f, where);
  attr_double(dset, "Conversion factor to physical CGS (including cosmological corrections)", f,
              where);
  attr_string(dset, "Expression for physical CGS units", cgs_expression(d), where);
  attr_string(dset, "Description", spec.description, where);
}

void unit_system_attributes(hid_t group, const std::string& where) {
  attr_double(group, "Unit mass in cgs (U_M)", 1000.0, where);
  attr_double(group, "Unit length in cgs (U_L)", 100.0, where);
  attr_double(group, "Unit time in cgs (U_t)", 1.0, where);
  attr_double(group, "Unit current in cgs (U_I)", 1.0, where);
  attr_double(group, "Unit temperature in cgs (U_T)", 1.0, where);
}

// Singular names yt 4.1 knows, linked to our (SWIFT-current) plural datasets. The gas names are
// linked only in PartType0; the potential is a property of any particle.
struct YtAlias {
  const char* plural;
  const char* singular;
  bool gas_only;
};
constexpr std::array<YtAlias, 4> kYtAliases{{
    {"SmoothingLengths", "SmoothingLength", true},
    {"Densities", "Density", true},
    {"InternalEnergies", "InternalEnergy", true},
    {"Potentials", "Potential", false},
}};

// The particle type: 0 (SPH gas) or 1 (collisionless); see particle_group.
int particle_type(const sdk::ParticleStore& store) {
  return store.has(sdk::field::smoothing_length.name) ? 0 : 1;
}

// The store's fields that go into snapshots, checked for names HDF5 and readers accept.
std::vector<sdk::FieldSpec> output_fields(const sdk::ParticleStore& store) {
  std::vector<sdk::FieldSpec> out;
  std::set<std::string> names;
  for (const auto& f : store.fields()) {
    if (f.output_name.empty()) continue;
    if (f.output_name.find('/') != std::string::npos || f.output_name == "." ||
        f.output_name == "..")
      throw sdk::RuntimeError("particle field '" + f.name + "' has output name '" + f.output_name +
                              "', which cannot name an HDF5 dataset");
    for (const auto& [plural, singular, gas_only] : kYtAliases)
      if (f.output_name == singular)
        throw sdk::RuntimeError("particle field '" + f.name + "' has output name '" +
                                f.output_name + "', which snapshots reserve for an alias of " +
                                plural);
    if (!names.insert(f.output_name).second)
      throw sdk::RuntimeError("two particle fields have the output name '" + f.output_name +
                              "'; snapshot datasets need distinct names");
    out.push_back(f);
  }
  return out;
}

void write_field(hid_t group, const std::string& group_name, const sdk::ParticleStore& store,
                 const sdk::FieldSpec& spec, const double (&shift)[3], const Where& w) {
  const std::string object = "/" + group_name + "/" + spec.output_name;
  const std::string where = w.at(object);
  const std::size_t n = store.size();
  const int c = sdk::components(spec.type);
  std::vector<hsize_t> dims{static_cast<hsize_t>(n)};
  if (c > 1) dims.push_back(static_cast<hsize_t>(c));
  Handle space = make_space(dims, "dataset " + where);

  const bool integer = spec.type == sdk::FieldType::integer;
  Handle dcpl = checksummed_dataset(dims, "dataset " + where);
  Handle dset = make(H5Dcreate2(group, spec.output_name.c_str(),
                                integer ? H5T_STD_I64LE : H5T_IEEE_F64LE, space, H5P_DEFAULT,
                                dcpl, H5P_DEFAULT),
                     H5Dclose, "cannot create dataset " + where);
  if (n > 0) {
    if (integer) {
      check(H5Dwrite(dset, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                     store.integer(spec.name).data()),
            "cannot write dataset " + where);
    } else if (c == 1) {
      check(H5Dwrite(dset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                     store.real(spec.name).data()),
            "cannot write dataset " + where);
    } else {
      // The store keeps one array per component; the file wants rows of c values.
      std::vector<double> rows(n * static_cast<std::size_t>(c));
      const bool shifted = spec.name == sdk::field::position.name;
      for (int k = 0; k < c; ++k) {
        const auto comp = store.component(spec.name, k);
        const double add = shifted ? shift[k] : 0.0;
        for (std::size_t i = 0; i < n; ++i) rows[i * c + k] = comp[i] + add;
      }
      check(H5Dwrite(dset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, rows.data()),
            "cannot write dataset " + where);
    }
  }
  unit_attributes(dset, spec, "dataset " + where);
  dset.close("cannot close dataset " + where);
}

void write_h5(const fs::path& tmp, const fs::path& final_path, const sdk::ParticleStore& store,
              const SnapshotInfo& info, const std::vector<sdk::FieldSpec>& fields) {
  const Where w{final_path.string()};
  const std::string file_what = "HDF5 file '" + tmp.string() + "' (for '" + w.file + "')";
  Handle file = create_file(tmp, file_what);
  const auto n = static_cast<std::uint64_t>(store.size());
  const int type = particle_type(store);
  const std::string group_name = particle_group(store);
  {
    Handle g = create_group(file, "Header", w.at("/Header"));
    const std::string where = "group " + w.at("/Header");
    // The particles are all of one type: its slot holds the count, the others 0.
    std::array<std::int64_t, 6> this_file{};
    std::array<std::uint32_t, 6> total{}, high_word{};
    this_file[type] = static_cast<std::int64_t>(n);
    total[type] = static_cast<std::uint32_t>(n & 0xffffffffULL);
    high_word[type] = static_cast<std::uint32_t>(n >> 32);
    attr_int64s<6>(g, "NumPart_ThisFile", this_file, where);
    attr_uint32s<6>(g, "NumPart_Total", total, where);
    attr_uint32s<6>(g, "NumPart_Total_HighWord", high_word, where);
    attr_doubles<6>(g, "MassTable", {0, 0, 0, 0, 0, 0}, where);
    attr_uint32s<6>(g, "Flag_Entropy_ICs", {0, 0, 0, 0, 0, 0}, where);
    attr_double(g, "Time", info.time, where);
    attr_double(g, "Redshift", 0.0, where);
    // Three sides, as SWIFT writes it (yt's SWIFT frontend takes it as the domain's right edge;
    // GADGET readers multiply it into a vector, which works with three equal sides too).
    attr_doubles<3>(g, "BoxSize", {info.box_size, info.box_size, info.box_size}, where);
    attr_doubles<3>(g, "Shift", {info.shift[0], info.shift[1], info.shift[2]}, where);
    attr_int32(g, "NumFilesPerSnapshot", 1, where);
    attr_double(g, "Omega0", 0.0, where);
    attr_double(g, "OmegaLambda", 0.0, where);
    attr_double(g, "HubbleParam", 1.0, where);
    attr_int32(g, "Flag_Sfr", 0, where);
    attr_int32(g, "Flag_Cooling", 0, where);
    attr_int32(g, "Flag_StellarAge", 0, where);
    attr_int32(g, "Flag_Metals", 0, where);
    attr_int32(g, "Flag_Feedback", 0, where);
    attr_int32(g, "Flag_DoublePrecision", 1, where);
    attr_int32(g, "Dimension", 3, where);
    attr_int64(g, "Step", info.step, where);
    attr_int64(g, "SnapshotIndex", info.index, where);
    attr_string(g, "Code", "SWIFT", where);  // so that yt's SWIFT frontend reads the units
    g.close("cannot close group " + w.at("/Header"));
  }
  for (const char* name : {"Units", "InternalCodeUnits"}) {
    const std::string object = std::string("/") + name;
    Handle g = create_group(file, name, w.at(object));
    unit_system_attributes(g, "group " + w.at(object));
    g.close("cannot close group " + w.at(object));
  }
  {
    Handle g = create_group(file, "Cosmology", w.at("/Cosmology"));
    attr_int32(g, "Cosmological run", 0, "group " + w.at("/Cosmology"));
    g.close("cannot close group " + w.at("/Cosmology"));
  }
  {
    Handle g = create_group(file, "RuntimePars", w.at("/RuntimePars"));
    attr_int32(g, "PeriodicBoundariesOn", 0, "group " + w.at("/RuntimePars"));
    g.close("cannot close group " + w.at("/RuntimePars"));
  }
  {
    Handle g = create_group(file, "Policy", w.at("/Policy"));
    const std::string where = "group " + w.at("/Policy");
    attr_int32(g, "cosmological integration", 0, where);
    attr_int32(g, "hydro", store.has("density") ? 1 : 0, where);
    attr_int32(g, "self gravity", store.has("potential") ? 1 : 0, where);
    g.close("cannot close group " + w.at("/Policy"));
  }
  for (const char* name : {"HydroScheme", "SubgridScheme"}) {  // yt's SWIFT frontend opens both
    const std::string object = std::string("/") + name;
    Handle g = create_group(file, name, w.at(object));
    g.close("cannot close group " + w.at(object));
  }
  {
    Handle g = create_group(file, "Parameters", w.at("/Parameters"));
    attr_long_string(g, "scenario", info.scenario_yaml, "group " + w.at("/Parameters"));
    g.close("cannot close group " + w.at("/Parameters"));
  }
  {
    Handle g = create_group(file, "Scene", w.at("/Scene"));
    const std::string where = "group " + w.at("/Scene");
    attr_double(g, "Spacing", info.scene.spacing, where);
    attr_double(g, "TotalMass", info.scene.total_mass, where);
    attr_double(g, "MeanDensity", info.scene.mean_density, where);
    attr_double(g, "Radius", info.scene.radius, where);
    attr_double(g, "EndTime", info.scene.end_time, where);
    attr_double(g, "TargetBody", info.scene.target_body, where);
    attr_double(g, "TargetMass", info.scene.target_mass, where);
    g.close("cannot close group " + w.at("/Scene"));
  }
  {
    Handle g = create_group(file, "Code", w.at("/Code"));
    attr_string(g, "Code", "Ejecta", "group " + w.at("/Code"));
    attr_string(g, "Version", info.code_version, "group " + w.at("/Code"));
    g.close("cannot close group " + w.at("/Code"));
  }
  {
    const std::string object = "/" + group_name;
    Handle g = create_group(file, group_name, w.at(object));
    std::set<std::string> written;
    for (const auto& spec : fields) {
      write_field(g, group_name, store, spec, info.shift, w);
      written.insert(spec.output_name);
    }
    for (const auto& [plural, singular, gas_only] : kYtAliases) {
      if (!written.contains(plural) || (gas_only && type != 0)) continue;
      check(H5Lcreate_hard(g, plural, g, singular, H5P_DEFAULT, H5P_DEFAULT),
            "cannot link " + w.at(object + "/" + singular) + " to " + plural);
    }
    g.close("cannot close group " + w.at(object));
  }
  file.close("cannot close " + file_what);
}

// ---------------------------------------------------------------------------------------------
// XDMF

std::string xml_escape(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (char ch : s) {
    switch (ch) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += ch;
    }
  }
  return out;
}

std::string data_item(const std::string& h5_name, const std::string& group,
                      const sdk::FieldSpec& spec, std::size_t n) {
  const int c = sdk::components(spec.type);
  std::string dims = std::to_string(n);
  if (c > 1) dims += " " + std::to_string(c);
  const bool integer = spec.type == sdk::FieldType::integer;
  return "<DataItem Dimensions=\"" + dims + "\" NumberType=\"" + (integer ? "Int" : "Float") +
         "\" Precision=\"8\" Format=\"HDF\">" +
         xml_escape(h5_name + ":/" + group + "/" + spec.output_name) + "</DataItem>";
}

const char* attribute_type(sdk::FieldType t) {
  switch (t) {
    case sdk::FieldType::vec3: return "Vector";
    case sdk::FieldType::symtensor: return "Tensor6";
    default: return "Scalar";
  }
}

// One uniform grid of n particles (a polyvertex cloud) whose arrays live in `h5_name`, group
// `group`.
void append_grid(std::string& out, const std::string& indent, const std::string& grid_name,
                 double time, const std::string& h5_name, const std::string& group, std::size_t n,
                 const std::vector<sdk::FieldSpec>& fields) {
  const std::string in1 = indent + "  ", in2 = indent + "    ";
  out += indent + "<Grid Name=\"" + xml_escape(grid_name) + "\" GridType=\"Uniform\">\n";
  out += in1 + "<Time Value=\"" + sdk::format_number(time, sdk::round_trip) + "\"/>\n";
  out += in1 + "<Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" + std::to_string(n) +
         "\" NodesPerElement=\"1\"/>\n";
  for (const auto& f : fields) {
    if (f.output_name != "Coordinates") continue;
    out += in1 + "<Geometry GeometryType=\"XYZ\">\n";
    out += in2 + data_item(h5_name, group, f, n) + "\n";
    out += in1 + "</Geometry>\n";
  }
  for (const auto& f : fields) {
    if (f.output_name == "Coordinates") continue;
    out += in1 + "<Attribute Name=\"" + xml_escape(f.output_name) + "\" AttributeType=\"" +
           attribute_type(f.type) + "\" Center=\"Node\">\n";
    out += in2 + data_item(h5_name, group, f, n) + "\n";
    out += in1 + "</Attribute>\n";
  }
  out += indent + "</Grid>\n";
}

std::string xdmf_header() {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
         "<Xdmf Version=\"3.0\" xmlns:xi=\"http://www.w3.org/2001/XInclude\">\n"
         "  <Domain>\n";
}
constexpr const char* kXdmfFooter = "  </Domain>\n</Xdmf>\n";
constexpr const char* kSeriesClose = "    </Grid>\n";  // the temporal collection's end

}  // namespace

std::string snapshot_file_name(std::int64_t index) {
  char name[32];
  std::snprintf(name, sizeof name, "snapshot_%04lld.h5", static_cast<long long>(index));
  return name;
}

std::string particle_group(const sdk::ParticleStore& store) {
  return "PartType" + std::to_string(particle_type(store));
}

void write_snapshot(const fs::path& h5_path, const sdk::ParticleStore& store,
                    const SnapshotInfo& info) {
  fs::path xmf_path = h5_path;
  xmf_path.replace_extension(".xmf");
  if (xmf_path == h5_path)
    throw sdk::RuntimeError("snapshot file '" + h5_path.string() +
                            "' has the extension of its XDMF sidecar; use .h5 or .hdf5");
  const std::vector<sdk::FieldSpec> fields = output_fields(store);

  write_atomic(h5_path, [&](const fs::path& tmp) {
    QuietHdf5 quiet;
    write_h5(tmp, h5_path, store, info, fields);
  });

  std::string xml = xdmf_header();
  append_grid(xml, "    ", h5_path.stem().string(), info.time, h5_path.filename().string(),
              particle_group(store), store.size(), fields);
  xml += kXdmfFooter;
  write_text_atomic(xmf_path, xml);
}

void write_time_series_xdmf(const fs::path& xmf_path, const std::vector<SnapshotRecord>& snapshots,
                            const sdk::ParticleStore& store) {
  // Every snapshot of a run holds the fields the store declares, in the same group, and the same
  // particle count.
  const std::vector<sdk::FieldSpec> fields = output_fields(store);
  const std::string group = particle_group(store);
  std::string xml = xdmf_header();
  xml += "    <Grid Name=\"TimeSeries\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const auto& s : snapshots)
    append_grid(xml, "      ", s.h5_path.stem().string(), s.time, s.h5_path.generic_string(),
                group, store.size(), fields);
  xml += std::string(kSeriesClose) + kXdmfFooter;
  write_text_atomic(xmf_path, xml);
}

void append_time_series_xdmf(const fs::path& xmf_path, const std::vector<SnapshotRecord>& snapshots,
                             const sdk::ParticleStore& store) {
  const std::string tail = std::string(kSeriesClose) + kXdmfFooter;
  std::error_code ec;
  const auto size = fs::file_size(xmf_path, ec);
  if (snapshots.size() < 2 || ec || size < tail.size() || !fs::is_regular_file(xmf_path, ec))
    return write_time_series_xdmf(xmf_path, snapshots, store);
  {
    std::fstream f(xmf_path, std::ios::in | std::ios::out | std::ios::binary);
    std::string last(tail.size(), '\0');
    const auto at = static_cast<std::streamoff>(size - tail.size());
    if (f && f.seekg(at) && f.read(last.data(), static_cast<std::streamsize>(last.size())) && last == tail) {
      const SnapshotRecord& s = snapshots.back();
      std::string xml;
      append_grid(xml, "      ", s.h5_path.stem().string(), s.time, s.h5_path.generic_string(), particle_group(store),
                  store.size(), output_fields(store));
      xml += tail;
      f.seekp(at);
      f.write(xml.data(), static_cast<std::streamsize>(xml.size()));
      f.flush();
      if (f) return;
      throw sdk::RuntimeError("cannot append to the time series '" + xmf_path.string() + "': " + std::strerror(errno));
    }
  }
  write_time_series_xdmf(xmf_path, snapshots, store);  // not the file this writer left
}

}  // namespace ejecta::io
