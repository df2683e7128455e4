// Checkpoints: every field of the store bit for bit, its spec, and the scheduler's state.
//
// Layout (format "ejecta-checkpoint", version 2; version 1, without the checksum, is still read):
//   /                 attributes format = "ejecta-checkpoint", format_version = 2 (int64),
//                     particles = N (uint64), code = "Ejecta", checksum (uint64): the CRC-32 of
//                     every part HDF5's own Fletcher-32 (on the field datasets) does not cover:
//                     N, each field's spec, and the whole of /State (state_checksum below)
//   /Fields/<name>    one dataset per field, in declaration order (link creation order is
//                     tracked): real and integer fields N values, vec3 3 x N and symtensor 6 x N
//                     (component-major, as the store keeps them). float64 is written and read
//                     without conversion, so NaN payloads, infinities and denormals survive.
//                     Attributes: name, type ("real", "vec3", "symtensor", "integer"),
//                     dimension (int32[5]: mass, length, time, temperature, angle exponents),
//                     output_name, description. Link names are the field names with '%' and '/'
//                     escaped; readers use the "name" attribute.
//   /State            attributes step (int64), time (float64)
//   /State/reals      one float64 attribute per key
//   /State/integers   one int64 attribute per key
//   /State/texts/<k>  one scalar dataset per text (a fixed-length, NUL-padded string holding the
//                     exact bytes; attributes key and length): texts such as the diagnostics so
//                     far outgrow HDF5's 64 KiB attribute limit.
#include "ejecta/core/io/checkpoint.hpp"

#include <hdf5.h>

#include <array>
#include <boost/crc.hpp>
#include <cstring>
#include <optional>
#include <utility>
#include <vector>

#include "ejecta/core/io/atomic_file.hpp"
#include "ejecta/sdk/error.hpp"
#include "ejecta/core/io/hdf5_util.hpp"

namespace ejecta::io {

namespace fs = std::filesystem;

namespace {

constexpr const char* kFormat = "ejecta-checkpoint";
constexpr std::int64_t kFormatVersion = 2;
constexpr std::int64_t kFirstChecksummedVersion = 2;

using namespace h5;  // NOLINT: the shared HDF5 plumbing (hdf5_util.hpp)

// String types and attributes as checkpoints store them (snapshot.cpp writes its own, with its
// own messages).
Handle string_type(std::size_t size, H5T_str_t pad, const std::string& what) {
  Handle type = make(H5Tcopy(H5T_C_S1), H5Tclose, "cannot create string type for " + what);
  check(H5Tset_size(type, size), "cannot size string type for " + what);
  check(H5Tset_strpad(type, pad), "cannot set string padding for " + what);
  check(H5Tset_cset(type, H5T_CSET_UTF8), "cannot set character set for " + what);
  return type;
}

void attr_string(hid_t obj, const std::string& name, const std::string& v, const std::string& where) {
  Handle type = string_type(v.size() + 1, H5T_STR_NULLTERM, "attribute '" + name + "' of " + where);
  write_attr(obj, name, type, type, {}, v.c_str(), where);
}

// A group whose links can be listed in creation order if asked (the fields' declaration order).
Handle make_group(hid_t parent, const std::string& name, const std::string& where,
                  bool track_order = false) {
  Handle gcpl = make(H5Pcreate(H5P_GROUP_CREATE), H5Pclose, "cannot create group property list");
  if (track_order)
    check(H5Pset_link_creation_order(gcpl, H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED),
          "cannot track link order of group " + where);
  return create_group(parent, name, where, gcpl);
}

Handle open_group(hid_t parent, const std::string& name, const std::string& where) {
  return make(H5Gopen2(parent, name.c_str(), H5P_DEFAULT), H5Gclose, "cannot open group " + where);
}

// --- reading ---------------------------------------------------------------------------------

bool has_attr(hid_t obj, const std::string& name, const std::string& where) {
  const htri_t r = H5Aexists(obj, name.c_str());
  if (r < 0) fail("cannot look for attribute '" + name + "' of " + where);
  return r > 0;
}

Handle open_attr(hid_t obj, const std::string& name, const std::string& where) {
  return make(H5Aopen(obj, name.c_str(), H5P_DEFAULT), H5Aclose,
              "cannot open attribute '" + name + "' of " + where);
}

H5T_class_t type_class_of_attr(hid_t attr, const std::string& what) {
  Handle type = make(H5Aget_type(attr), H5Tclose, "cannot get the type of " + what);
  return H5Tget_class(type);
}

hssize_t attr_points(hid_t attr, const std::string& what) {
  Handle space = make(H5Aget_space(attr), H5Sclose, "cannot get the dataspace of " + what);
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  if (n < 0) fail("cannot count the values of " + what);
  return n;
}

// Reads a string attribute, fixed- or variable-length. nullopt when it is not a string.
std::optional<std::string> read_string_attr(hid_t obj, const std::string& name,
                                            const std::string& where) {
  const std::string what = "attribute '" + name + "' of " + where;
  Handle attr = open_attr(obj, name, where);
  Handle type = make(H5Aget_type(attr), H5Tclose, "cannot get the type of " + what);
  if (H5Tget_class(type) != H5T_STRING || attr_points(attr, what) != 1) return std::nullopt;
  const htri_t variable = H5Tis_variable_str(type);
  if (variable < 0) fail("cannot inspect the string type of " + what);
  if (variable > 0) {
    Handle mem = make(H5Tcopy(H5T_C_S1), H5Tclose, "cannot create string type for " + what);
    check(H5Tset_size(mem, H5T_VARIABLE), "cannot size string type for " + what);
    char* p = nullptr;
    check(H5Aread(attr, mem, &p), "cannot read " + what);
    std::string s = p ? p : "";
    H5free_memory(p);
    return s;
  }
  const std::size_t size = H5Tget_size(type);
  if (size == 0) fail("cannot get the size of " + what);
  std::string buf(size, '\0');
  check(H5Aread(attr, type, buf.data()), "cannot read " + what);
  buf.resize(std::strlen(buf.c_str()));  // NUL-terminated or NUL-padded
  return buf;
}

template <class T>
std::optional<T> read_number_attr(hid_t obj, const std::string& name, hid_t mem_type,
                                  H5T_class_t want, const std::string& where) {
  const std::string what = "attribute '" + name + "' of " + where;
  Handle attr = open_attr(obj, name, where);
  if (type_class_of_attr(attr, what) != want || attr_points(attr, what) != 1) return std::nullopt;
  T v{};
  check(H5Aread(attr, mem_type, &v), "cannot read " + what);
  return v;
}

// The i-th name of an HDF5 "get name by index" call (H5Aget_name_by_idx, H5Lget_name_by_idx
// share one signature): ask for the length, then fill.
using NameByIndex = ssize_t (*)(hid_t, const char*, H5_index_t, H5_iter_order_t, hsize_t, char*, size_t, hid_t);
std::vector<std::string> names_by_index(NameByIndex get, hid_t obj, H5_index_t index, hsize_t count,
                                        const std::string& what, const std::string& where) {
  std::vector<std::string> names;
  for (hsize_t i = 0; i < count; ++i) {
    const std::string fail_text = "cannot get the name of " + what + " " + std::to_string(i) + " of " + where;
    const ssize_t len = get(obj, ".", index, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
    if (len < 0) fail(fail_text);
    std::string name(static_cast<std::size_t>(len) + 1, '\0');
    if (get(obj, ".", index, H5_ITER_INC, i, name.data(), name.size(), H5P_DEFAULT) < 0) fail(fail_text);
    name.resize(static_cast<std::size_t>(len));
    names.push_back(std::move(name));
  }
  return names;
}

// Names of the attributes of obj (any order).
std::vector<std::string> attr_names(hid_t obj, const std::string& where) {
  H5O_info_t info;
  check(H5Oget_info2(obj, &info, H5O_INFO_NUM_ATTRS), "cannot inspect " + where);
  return names_by_index(H5Aget_name_by_idx, obj, H5_INDEX_NAME, info.num_attrs, "attribute", where);
}

// Names of the links in a group, in creation order where tracked, else by name.
std::vector<std::string> link_names(hid_t group, const std::string& where) {
  H5G_info_t info;
  check(H5Gget_info(group, &info), "cannot inspect group " + where);
  const H5_index_t index = info.max_corder > 0 ? H5_INDEX_CRT_ORDER : H5_INDEX_NAME;
  return names_by_index(H5Lget_name_by_idx, group, index, info.nlinks, "link", "group " + where);
}

// ---------------------------------------------------------------------------------------------

// A field or text key as an HDF5 link name: '/' separates paths and "." is the group itself.
std::string link_name(const std::string& key) {
  std::string out;
  for (char ch : key) {
    if (ch == '%') out += "%25";
    else if (ch == '/') out += "%2F";
    else out += ch;
  }
  if (out.empty() || out == "." || out == "..") out.insert(0, "%");  // cannot come from a key
  return out;
}

const char* type_name(sdk::FieldType t) {
  switch (t) {
    case sdk::FieldType::real: return "real";
    case sdk::FieldType::vec3: return "vec3";
    case sdk::FieldType::symtensor: return "symtensor";
    case sdk::FieldType::integer: return "integer";
  }
  return "?";
}

std::optional<sdk::FieldType> type_from_name(const std::string& s) {
  for (auto t : {sdk::FieldType::real, sdk::FieldType::vec3, sdk::FieldType::symtensor,
                 sdk::FieldType::integer})
    if (s == type_name(t)) return t;
  return std::nullopt;
}

std::vector<hsize_t> field_dims(sdk::FieldType t, std::size_t n) {
  const int c = sdk::components(t);
  if (c == 1) return {static_cast<hsize_t>(n)};
  return {static_cast<hsize_t>(c), static_cast<hsize_t>(n)};
}

// Selects row `row` of a (c x n) dataspace, or all of a 1-D one.
void select_row(hid_t space, int row, std::size_t n, bool two_d, const std::string& what) {
  if (!two_d) {
    check(H5Sselect_all(space), "cannot select " + what);
    return;
  }
  const hsize_t start[2] = {static_cast<hsize_t>(row), 0};
  const hsize_t count[2] = {1, static_cast<hsize_t>(n)};
  check(H5Sselect_hyperslab(space, H5S_SELECT_SET, start, nullptr, count, nullptr),
        "cannot select row " + std::to_string(row) + " of " + what);
}

// CRC-32 over N, the field specs in order and the scheduler state, each value as its bytes and
// each text with its length first (so that no two different states share a byte stream).
std::uint64_t state_checksum(std::size_t n, const std::vector<sdk::FieldSpec>& specs, const CheckpointState& st) {
  boost::crc_32_type crc;
  auto bytes = [&](const void* p, std::size_t size) { crc.process_bytes(p, size); };
  auto u64 = [&](std::uint64_t v) { bytes(&v, sizeof v); };
  auto i64 = [&](std::int64_t v) { bytes(&v, sizeof v); };
  auto f64 = [&](double v) { bytes(&v, sizeof v); };
  auto text = [&](const std::string& t) {
    u64(t.size());
    bytes(t.data(), t.size());
  };
  u64(n);
  u64(specs.size());
  for (const auto& f : specs) {
    text(f.name);
    i64(static_cast<std::int64_t>(f.type));
    for (int d : {f.dimension.mass, f.dimension.length, f.dimension.time, f.dimension.temperature, f.dimension.angle})
      i64(d);
    text(f.output_name);
    text(f.description);
  }
  i64(st.step);
  f64(st.time);
  u64(st.reals.size());
  for (const auto& [k, v] : st.reals) text(k), f64(v);
  u64(st.integers.size());
  for (const auto& [k, v] : st.integers) text(k), i64(v);
  u64(st.texts.size());
  for (const auto& [k, v] : st.texts) text(k), text(v);
  return crc.checksum();
}

void write_fields(hid_t file, const sdk::ParticleStore& store, const Where& w) {
  Handle g = make_group(file, "Fields", w.at("/Fields"), /*track_order=*/true);
  const std::size_t n = store.size();
  for (const auto& spec : store.fields()) {
    const std::string object = "/Fields/" + link_name(spec.name);
    const std::string where = "dataset " + w.at(object);
    const bool integer = spec.type == sdk::FieldType::integer;
    const int c = sdk::components(spec.type);
    Handle space = make_space(field_dims(spec.type, n), where);
    Handle dcpl = checksummed_dataset(field_dims(spec.type, n), where);
    Handle dset = make(H5Dcreate2(g, link_name(spec.name).c_str(),
                                  integer ? H5T_STD_I64LE : H5T_IEEE_F64LE, space, H5P_DEFAULT,
                                  dcpl, H5P_DEFAULT),
                       H5Dclose, "cannot create " + where);
    if (n > 0) {
      if (integer) {
        check(H5Dwrite(dset, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                       store.integer(spec.name).data()),
              "cannot write " + where);
      } else {
        const hsize_t mem_dims[1] = {static_cast<hsize_t>(n)};
        Handle mem = make(H5Screate_simple(1, mem_dims, nullptr), H5Sclose,
                          "cannot create memory dataspace for " + where);
        for (int k = 0; k < c; ++k) {
          select_row(space, k, n, c > 1, where);
          check(H5Dwrite(dset, H5T_NATIVE_DOUBLE, mem, space, H5P_DEFAULT,
                         store.component(spec.name, k).data()),
                "cannot write component " + std::to_string(k) + " of " + where);
        }
      }
    }
    attr_string(dset, "name", spec.name, where);
    attr_string(dset, "type", type_name(spec.type), where);
    const std::array<std::int32_t, 5> d{spec.dimension.mass, spec.dimension.length,
                                        spec.dimension.time, spec.dimension.temperature,
                                        spec.dimension.angle};
    write_attr(dset, "dimension", H5T_STD_I32LE, H5T_NATIVE_INT32, {5}, d.data(), where);
    attr_string(dset, "output_name", spec.output_name, where);
    attr_string(dset, "description", spec.description, where);
    dset.close("cannot close " + where);
  }
  g.close("cannot close group " + w.at("/Fields"));
}

void write_state(hid_t file, const CheckpointState& state, const Where& w) {
  Handle g = make_group(file, "State", w.at("/State"));
  attr_int64(g, "step", state.step, "group " + w.at("/State"));
  attr_double(g, "time", state.time, "group " + w.at("/State"));
  {
    Handle r = make_group(g, "reals", w.at("/State/reals"));
    for (const auto& [k, v] : state.reals) {
      if (k.empty()) throw sdk::RuntimeError("checkpoint state: a real value has an empty key");
      attr_double(r, k, v, "group " + w.at("/State/reals"));
    }
    r.close("cannot close group " + w.at("/State/reals"));
  }
  {
    Handle r = make_group(g, "integers", w.at("/State/integers"));
    for (const auto& [k, v] : state.integers) {
      if (k.empty()) throw sdk::RuntimeError("checkpoint state: an integer value has an empty key");
      attr_int64(r, k, v, "group " + w.at("/State/integers"));
    }
    r.close("cannot close group " + w.at("/State/integers"));
  }
  {
    Handle t = make_group(g, "texts", w.at("/State/texts"));
    for (const auto& [k, v] : state.texts) {
      const std::string object = "/State/texts/" + link_name(k);
      const std::string where = "dataset " + w.at(object);
      // NUL-padded and read back with its length: any bytes survive, embedded NULs included.
      Handle type = string_type(std::max<std::size_t>(v.size(), 1), H5T_STR_NULLPAD, where);
      Handle space = make_space({}, where);
      Handle dset = make(H5Dcreate2(t, link_name(k).c_str(), type, space, H5P_DEFAULT,
                                    H5P_DEFAULT, H5P_DEFAULT),
                         H5Dclose, "cannot create " + where);
      std::string padded = v;
      if (padded.empty()) padded.push_back('\0');
      check(H5Dwrite(dset, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, padded.data()),
            "cannot write " + where);
      attr_string(dset, "key", k, where);
      attr_uint64(dset, "length", v.size(), where);
      dset.close("cannot close " + where);
    }
    t.close("cannot close group " + w.at("/State/texts"));
  }
  g.close("cannot close group " + w.at("/State"));
}

[[noreturn]] void corrupt(const fs::path& path, const std::string& why) {
  throw sdk::InputError(path.string() + " is a damaged Ejecta checkpoint: " + why);
}

struct FieldEntry {
  std::string link;
  sdk::FieldSpec spec;
};

FieldEntry read_field_spec(hid_t fields, const std::string& link, std::size_t n,
                           const fs::path& path, const Where& w) {
  const std::string where = "dataset " + w.at("/Fields/" + link);
  Handle dset = make(H5Dopen2(fields, link.c_str(), H5P_DEFAULT), H5Dclose, "cannot open " + where);
  auto text = [&](const char* name) {
    if (!has_attr(dset, name, where)) corrupt(path, where + " has no '" + name + "' attribute");
    auto s = read_string_attr(dset, name, where);
    if (!s) corrupt(path, "attribute '" + std::string(name) + "' of " + where + " is not a string");
    return *s;
  };
  FieldEntry e;
  e.link = link;
  e.spec.name = text("name");
  const std::string type = text("type");
  const auto t = type_from_name(type);
  if (!t) corrupt(path, where + " has unknown field type '" + type + "'");
  e.spec.type = *t;
  e.spec.output_name = text("output_name");
  e.spec.description = text("description");
  {
    if (!has_attr(dset, "dimension", where)) corrupt(path, where + " has no 'dimension' attribute");
    Handle attr = open_attr(dset, "dimension", where);
    const std::string what = "attribute 'dimension' of " + where;
    if (type_class_of_attr(attr, what) != H5T_INTEGER || attr_points(attr, what) != 5)
      corrupt(path, what + " is not 5 integers");
    std::array<std::int32_t, 5> d{};
    check(H5Aread(attr, H5T_NATIVE_INT32, d.data()), "cannot read " + what);
    e.spec.dimension = {static_cast<std::int8_t>(d[0]), static_cast<std::int8_t>(d[1]),
                        static_cast<std::int8_t>(d[2]), static_cast<std::int8_t>(d[3]),
                        static_cast<std::int8_t>(d[4])};
  }
  // The stored array must be exactly what this spec and N need, stored as the writer stores it.
  Handle ftype = make(H5Dget_type(dset), H5Tclose, "cannot get the type of " + where);
  const bool integer = e.spec.type == sdk::FieldType::integer;
  if (H5Tget_class(ftype) != (integer ? H5T_INTEGER : H5T_FLOAT) || H5Tget_size(ftype) != 8)
    corrupt(path, where + " does not hold " + (integer ? "64-bit integers" : "64-bit floats"));
  Handle space = make(H5Dget_space(dset), H5Sclose, "cannot get the dataspace of " + where);
  const int rank = H5Sget_simple_extent_ndims(space);
  if (rank < 0) fail("cannot get the rank of " + where);
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  if (rank > 0 && H5Sget_simple_extent_dims(space, dims.data(), nullptr) < 0)
    fail("cannot get the shape of " + where);
  if (dims != field_dims(e.spec.type, n))
    corrupt(path, where + " does not have the shape of a " + type + " field of " +
                      std::to_string(n) + " particles");
  return e;
}

void read_field_values(hid_t fields, const FieldEntry& e, sdk::ParticleStore& store,
                       const Where& w) {
  const std::string where = "dataset " + w.at("/Fields/" + e.link);
  const std::size_t n = store.size();
  if (n == 0) return;
  Handle dset = make(H5Dopen2(fields, e.link.c_str(), H5P_DEFAULT), H5Dclose, "cannot open " + where);
  check_stored_size(dset, where);
  if (e.spec.type == sdk::FieldType::integer) {
    check_read(H5Dread(dset, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                  store.integer(e.spec.name).data()),
          "cannot read " + where);
    return;
  }
  const int c = sdk::components(e.spec.type);
  Handle space = make(H5Dget_space(dset), H5Sclose, "cannot get the dataspace of " + where);
  const hsize_t mem_dims[1] = {static_cast<hsize_t>(n)};
  Handle mem = make(H5Screate_simple(1, mem_dims, nullptr), H5Sclose,
                    "cannot create memory dataspace for " + where);
  for (int k = 0; k < c; ++k) {
    select_row(space, k, n, c > 1, where);
    check_read(H5Dread(dset, H5T_NATIVE_DOUBLE, mem, space, H5P_DEFAULT,
                  store.component(e.spec.name, k).data()),
          "cannot read component " + std::to_string(k) + " of " + where);
  }
}

CheckpointState read_state(hid_t file, const fs::path& path, const Where& w) {
  CheckpointState state;
  Handle g = open_group(file, "State", w.at("/State"));
  const std::string gwhere = "group " + w.at("/State");
  if (!has_attr(g, "step", gwhere) || !has_attr(g, "time", gwhere))
    corrupt(path, gwhere + " lacks 'step' or 'time'");
  auto step = read_number_attr<std::int64_t>(g, "step", H5T_NATIVE_INT64, H5T_INTEGER, gwhere);
  auto time = read_number_attr<double>(g, "time", H5T_NATIVE_DOUBLE, H5T_FLOAT, gwhere);
  if (!step || !time) corrupt(path, "'step' or 'time' of " + gwhere + " has the wrong type");
  state.step = *step;
  state.time = *time;
  {
    Handle r = open_group(g, "reals", w.at("/State/reals"));
    const std::string where = "group " + w.at("/State/reals");
    for (const auto& k : attr_names(r, where)) {
      auto v = read_number_attr<double>(r, k, H5T_NATIVE_DOUBLE, H5T_FLOAT, where);
      if (!v) corrupt(path, "attribute '" + k + "' of " + where + " is not a real number");
      state.reals[k] = *v;
    }
  }
  {
    Handle r = open_group(g, "integers", w.at("/State/integers"));
    const std::string where = "group " + w.at("/State/integers");
    for (const auto& k : attr_names(r, where)) {
      auto v = read_number_attr<std::int64_t>(r, k, H5T_NATIVE_INT64, H5T_INTEGER, where);
      if (!v) corrupt(path, "attribute '" + k + "' of " + where + " is not an integer");
      state.integers[k] = *v;
    }
  }
  {
    Handle t = open_group(g, "texts", w.at("/State/texts"));
    for (const auto& link : link_names(t, w.at("/State/texts"))) {
      const std::string where = "dataset " + w.at("/State/texts/" + link);
      Handle dset = make(H5Dopen2(t, link.c_str(), H5P_DEFAULT), H5Dclose, "cannot open " + where);
      if (!has_attr(dset, "key", where) || !has_attr(dset, "length", where))
        corrupt(path, where + " lacks 'key' or 'length'");
      auto key = read_string_attr(dset, "key", where);
      auto length = read_number_attr<std::uint64_t>(dset, "length", H5T_NATIVE_UINT64, H5T_INTEGER, where);
      if (!key || !length) corrupt(path, "'key' or 'length' of " + where + " has the wrong type");
      Handle type = make(H5Dget_type(dset), H5Tclose, "cannot get the type of " + where);
      const htri_t variable = H5Tis_variable_str(type);
      if (H5Tget_class(type) != H5T_STRING || variable != 0)
        corrupt(path, where + " is not a fixed-length string");
      const std::size_t size = H5Tget_size(type);
      if (*length > size) corrupt(path, where + " is shorter than its 'length'");
      std::string buf(size, '\0');
      check_stored_size(dset, where);
      check_read(H5Dread(dset, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()), "cannot read " + where);
      buf.resize(static_cast<std::size_t>(*length));
      state.texts[*key] = std::move(buf);
    }
  }
  return state;
}

}  // namespace

void write_checkpoint(const fs::path& path, const sdk::ParticleStore& store,
                      const CheckpointState& state) {
  write_atomic(path, [&](const fs::path& tmp) {
    QuietHdf5 quiet;
    const Where w{path.string()};
    const std::string file_what =
        "HDF5 file '" + tmp.string() + "' (for checkpoint '" + w.file + "')";
    Handle file = create_file(tmp, file_what);
    const std::string root = "group " + w.at("/");
    attr_string(file, "format", kFormat, root);
    attr_int64(file, "format_version", kFormatVersion, root);
    attr_uint64(file, "particles", store.size(), root);
    attr_string(file, "code", "Ejecta", root);
    attr_uint64(file, "checksum", state_checksum(store.size(), store.fields(), state), root);
    write_fields(file, store, w);
    write_state(file, state, w);
    file.close("cannot close " + file_what);
  });
}

namespace {

// read_checkpoint once the file is open: the header and every field checked before the store
// is touched.
CheckpointState read_opened_checkpoint(Handle& file, const fs::path& path, sdk::ParticleStore* store_or_null,
                                      const Where& w) {
  const std::string root = "group " + w.at("/");
  std::optional<std::string> format;
  if (has_attr(file, "format", root)) format = read_string_attr(file, "format", root);
  if (!format)
    throw sdk::InputError(path.string() + " is not an Ejecta checkpoint (an HDF5 file without the '" +
                          kFormat + "' format attribute)");
  if (*format != kFormat)
    throw sdk::InputError(path.string() + " is not an Ejecta checkpoint (its format attribute is '" +
                          *format + "', not '" + kFormat + "')");
  std::optional<std::int64_t> version;
  if (has_attr(file, "format_version", root))
    version = read_number_attr<std::int64_t>(file, "format_version", H5T_NATIVE_INT64, H5T_INTEGER, root);
  if (!version) corrupt(path, "no integer 'format_version' attribute");
  if (*version < 1 || *version > kFormatVersion)
    throw sdk::InputError(path.string() + " is an Ejecta checkpoint of format version " +
                          std::to_string(*version) + "; this build reads versions 1 to " +
                          std::to_string(kFormatVersion));
  std::optional<std::uint64_t> particles;
  if (has_attr(file, "particles", root))
    particles = read_number_attr<std::uint64_t>(file, "particles", H5T_NATIVE_UINT64, H5T_INTEGER, root);
  if (!particles) corrupt(path, "no integer 'particles' attribute");
  const auto n = static_cast<std::size_t>(*particles);

  // Read and check everything before touching the store.
  Handle fields = open_group(file, "Fields", w.at("/Fields"));
  std::vector<FieldEntry> entries;
  for (const auto& link : link_names(fields, w.at("/Fields")))
    entries.push_back(read_field_spec(fields, link, n, path, w));
  CheckpointState state = read_state(file, path, w);
  if (*version >= kFirstChecksummedVersion) {
    std::optional<std::uint64_t> stored;
    if (has_attr(file, "checksum", root))
      stored = read_number_attr<std::uint64_t>(file, "checksum", H5T_NATIVE_UINT64, H5T_INTEGER, root);
    if (!stored) corrupt(path, "no integer 'checksum' attribute");
    std::vector<sdk::FieldSpec> specs;
    for (const auto& e : entries) specs.push_back(e.spec);
    if (*stored != state_checksum(n, specs, state))
      corrupt(path, "the checksum of its header, field descriptions and run state (" + w.at("/State") +
                        ": step, time, counters, diagnostics so far, resolved scenario) does not match: " +
                        "a part was changed after it was written");
  }

  if (!store_or_null) return state;  // read_checkpoint_state: the state alone, checked
  sdk::ParticleStore& store = *store_or_null;
  // The store decides what "agrees" means; try each spec against a copy of the declared one
  // first, so that a conflict leaves the store as it was.
  for (const auto& e : entries) {
    if (!store.has(e.spec.name)) continue;
    sdk::ParticleStore probe;
    probe.declare(store.spec(e.spec.name));
    try {
      probe.declare(e.spec);
    } catch (const sdk::RuntimeError& err) {
      throw sdk::InputError("cannot restart from " + path.string() + ": its field '" + e.spec.name +
                            "' does not match the field this run declares: " + err.what());
    }
  }
  for (const auto& e : entries) store.declare(e.spec);
  store.resize(n);
  for (const auto& e : entries) read_field_values(fields, e, store, w);
  fields.reset();
  file.close("cannot close HDF5 file '" + path.string() + "'");
  return state;
}

}  // namespace

namespace {

CheckpointState read_checkpoint_file(const fs::path& path, sdk::ParticleStore* store) {
  QuietHdf5 quiet;
  const Where w{path.string()};
  std::error_code ec;
  if (!fs::exists(path, ec)) throw sdk::InputError("checkpoint " + path.string() + " does not exist");
  if (fs::is_directory(path, ec))
    throw sdk::InputError(path.string() + " is not an Ejecta checkpoint (it is a folder)");
  const htri_t is_hdf5 = H5Fis_hdf5(path.c_str());
  if (is_hdf5 < 0)  // unreadable (permissions, ...)
    throw sdk::InputError(path.string() + " cannot be read as an Ejecta checkpoint (HDF5: " +
                          h5_detail() + ")");
  if (is_hdf5 == 0)
    throw sdk::InputError(path.string() + " is not an Ejecta checkpoint (not an HDF5 file)");

  const hid_t opened = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (opened < 0)  // truncated or damaged: the user's file, not our failure
    throw sdk::InputError(path.string() + " cannot be read as an Ejecta checkpoint (HDF5: " +
                          h5_detail() + ")");
  Handle file(opened, H5Fclose);
  try {
    return read_opened_checkpoint(file, path, store, w);
  } catch (const sdk::RuntimeError& e) {
    // HDF5 refused a read in a file that opened: a damaged file is bad input, not our failure.
    corrupt(path, e.what());
  }
}

}  // namespace

CheckpointState read_checkpoint(const fs::path& path, sdk::ParticleStore& store) {
  return read_checkpoint_file(path, &store);
}

CheckpointState read_checkpoint_state(const fs::path& path) { return read_checkpoint_file(path, nullptr); }

}  // namespace ejecta::io
