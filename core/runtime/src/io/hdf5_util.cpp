#include "ejecta/core/io/hdf5_util.hpp"

#include <algorithm>

#include "ejecta/sdk/error.hpp"

namespace ejecta::io::h5 {

namespace {

// A damaged file's metadata can make H5Fclose fail, leaving the file open in the library (a
// fuzzed checkpoint does). HDF5's own exit handler then loops over it and prints "HDF5: infinite
// loop closing library" and a trace after our clear refusal. Every file Ejecta writes is closed
// explicitly before it is renamed into place (atomic_file.hpp), so the handler has nothing of
// ours to flush: it is switched off when libejecta_core loads, before the first HDF5 call.
[[maybe_unused]] const bool kNoExitHandler = (H5dont_atexit(), true);

}  // namespace

std::string h5_detail() {
  std::string msg;
  H5Ewalk2(
      H5E_DEFAULT, H5E_WALK_UPWARD,
      [](unsigned n, const H5E_error2_t* err, void* data) -> herr_t {
        if (n == 0 && err && err->desc) *static_cast<std::string*>(data) = err->desc;
        return 0;
      },
      &msg);
  return msg.empty() ? std::string("unknown HDF5 error") : msg;
}

void fail(const std::string& what) {
  throw sdk::RuntimeError(what + " (HDF5: " + h5_detail() + ")");
}

void check(herr_t status, const std::string& what) {
  if (status < 0) fail(what);
}

void check_read(herr_t status, const std::string& what) {
  if (status < 0) throw sdk::InputError(what + " (HDF5: " + h5_detail() + "): the file is damaged");
}

void check_stored_size(hid_t dset, const std::string& where) {
  Handle type = make(H5Dget_type(dset), H5Tclose, "cannot get the type of " + where);
  Handle space = make(H5Dget_space(dset), H5Sclose, "cannot get the dataspace of " + where);
  Handle dcpl = make(H5Dget_create_plist(dset), H5Pclose, "cannot get the creation properties of " + where);
  const auto element = static_cast<hsize_t>(H5Tget_size(type));
  const hssize_t points = H5Sget_simple_extent_npoints(space);
  if (element == 0 || points < 0) fail("cannot get the size of " + where);
  auto damaged = [&](hsize_t stored, const std::string& expected) {
    throw sdk::InputError(where + " stores " + std::to_string(stored) + " bytes where " + expected +
                          ": the file is damaged");
  };
  const H5D_layout_t layout = H5Pget_layout(dcpl);
  switch (layout) {
    case H5D_CONTIGUOUS:
    case H5D_COMPACT: {
      const hsize_t stored = H5Dget_storage_size(dset), need = element * static_cast<hsize_t>(points);
      if (stored != need && !(stored == 0 && points > 0 && layout == H5D_CONTIGUOUS))
        damaged(stored, "its shape needs " + std::to_string(need));
      return;  // an unallocated contiguous dataset reads as its fill value
    }
    case H5D_CHUNKED: {
      const int filters = H5Pget_nfilters(dcpl);
      if (filters < 0) fail("cannot list the filters of " + where);
      for (int k = 0; k < filters; ++k) {
        unsigned flags = 0, config = 0;
        std::size_t nvalues = 0;
        if (H5Pget_filter2(dcpl, static_cast<unsigned>(k), &flags, &nvalues, nullptr, 0, nullptr, &config) !=
            H5Z_FILTER_FLETCHER32)
          return;  // a pipeline we cannot predict the sizes of
      }
      const int rank = H5Pget_chunk(dcpl, 0, nullptr);
      if (rank <= 0) fail("cannot get the chunk shape of " + where);
      std::vector<hsize_t> chunk(static_cast<std::size_t>(rank));
      if (H5Pget_chunk(dcpl, rank, chunk.data()) != rank) fail("cannot get the chunk shape of " + where);
      hsize_t need = element;
      for (auto c : chunk) need *= c;
      need += 4 * static_cast<hsize_t>(filters);
      hsize_t chunks = 0;
      check_read(H5Dget_num_chunks(dset, space, &chunks), "cannot count the chunks of " + where);
      std::vector<hsize_t> offset(chunk.size());
      for (hsize_t i = 0; i < chunks; ++i) {
        unsigned mask = 0;
        haddr_t address = 0;
        hsize_t stored = 0;
        check_read(H5Dget_chunk_info(dset, space, i, offset.data(), &mask, &address, &stored),
                   "cannot read the chunk index of " + where);
        if (stored != need)
          damaged(stored, "chunk " + std::to_string(i) + " needs " + std::to_string(need));
      }
      return;
    }
    default:
      throw sdk::InputError(where + " has a storage layout Ejecta does not write: the file is damaged");
  }
}

Handle make(hid_t id, Handle::Closer closer, const std::string& what) {
  if (id < 0) fail(what);
  return Handle(id, closer);
}

Handle make_space(const std::vector<hsize_t>& dims, const std::string& what) {
  if (dims.empty()) return make(H5Screate(H5S_SCALAR), H5Sclose, "cannot create dataspace for " + what);
  return make(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose,
              "cannot create dataspace for " + what);
}

Handle checksummed_dataset(const std::vector<hsize_t>& dims, const std::string& what) {
  Handle dcpl = make(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, "cannot create dataset properties for " + what);
  if (dims.empty() || std::find(dims.begin(), dims.end(), hsize_t{0}) != dims.end()) return dcpl;
  // The whole dataset, halving its longest side until a chunk holds at most 2^20 values
  // (HDF5 limits a chunk to 4 GB; smaller chunks also bound the reader's memory).
  std::vector<hsize_t> chunk = dims;
  auto values = [&] {
    hsize_t v = 1;
    for (auto d : chunk) v *= d;
    return v;
  };
  while (values() > (hsize_t{1} << 20)) {
    auto longest = std::max_element(chunk.begin(), chunk.end());
    *longest = (*longest + 1) / 2;
  }
  check(H5Pset_chunk(dcpl, static_cast<int>(chunk.size()), chunk.data()), "cannot chunk " + what);
  check(H5Pset_fletcher32(dcpl), "cannot add a checksum to " + what);
  return dcpl;
}

Handle create_file(const std::filesystem::path& tmp, const std::string& what) {
  Handle fapl = make(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "cannot create file access list");
  check(H5Pset_libver_bounds(fapl, H5F_LIBVER_V18, H5F_LIBVER_LATEST), "cannot set format bounds");
  check(H5Pset_fclose_degree(fapl, H5F_CLOSE_SEMI), "cannot set file close degree");
  return make(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl), H5Fclose,
              "cannot create " + what);
}

Handle create_group(hid_t parent, const std::string& name, const std::string& where, hid_t gcpl) {
  return make(H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, gcpl, H5P_DEFAULT), H5Gclose,
              "cannot create group " + where);
}

void write_attr(hid_t obj, const std::string& name, hid_t file_type, hid_t mem_type,
                const std::vector<hsize_t>& dims, const void* data, const std::string& where) {
  const std::string what = "attribute '" + name + "' of " + where;
  Handle space = make_space(dims, what);
  Handle attr = make(H5Acreate2(obj, name.c_str(), file_type, space, H5P_DEFAULT, H5P_DEFAULT),
                     H5Aclose, "cannot create " + what);
  check(H5Awrite(attr, mem_type, data), "cannot write " + what);
  attr.close("cannot close " + what);
}

void attr_double(hid_t obj, const std::string& name, double v, const std::string& where) {
  write_attr(obj, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {}, &v, where);
}
void attr_float(hid_t obj, const std::string& name, float v, const std::string& where) {
  write_attr(obj, name, H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, {}, &v, where);
}
void attr_int32(hid_t obj, const std::string& name, std::int32_t v, const std::string& where) {
  write_attr(obj, name, H5T_STD_I32LE, H5T_NATIVE_INT32, {}, &v, where);
}
void attr_int64(hid_t obj, const std::string& name, std::int64_t v, const std::string& where) {
  write_attr(obj, name, H5T_STD_I64LE, H5T_NATIVE_INT64, {}, &v, where);
}
void attr_uint64(hid_t obj, const std::string& name, std::uint64_t v, const std::string& where) {
  write_attr(obj, name, H5T_STD_U64LE, H5T_NATIVE_UINT64, {}, &v, where);
}

}  // namespace ejecta::io::h5
