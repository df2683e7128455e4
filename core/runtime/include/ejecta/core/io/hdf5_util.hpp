#pragma once
// HDF5 plumbing shared by the snapshot and checkpoint writers/readers (the runtime's io/ and
// the tools' run reader): RAII handles, checked calls, and messages that name the file and the
// object. Every failure
// throws sdk::RuntimeError with the caller's message plus HDF5's own innermost one.
#include <hdf5.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace ejecta::io::h5 {

// The innermost (most specific) message on HDF5's error stack of this thread, or
// "unknown HDF5 error": HDF5's outer messages only say which API call failed.
std::string h5_detail();

// Throws sdk::RuntimeError "<what> (HDF5: <h5_detail()>)".
[[noreturn]] void fail(const std::string& what);

// For calls that return a negative herr_t on failure.
void check(herr_t status, const std::string& what);

// For reading data from a file the user gave: a failure there means the file is damaged (a
// checksum mismatch, a chunk cut short), which is bad input rather than our failure, so it
// throws sdk::InputError "<what> (HDF5: <detail>): the file is damaged".
void check_read(herr_t status, const std::string& what);

// Owns an HDF5 id and closes it with the matching H5?close, so that no id leaks when an error
// throws (the files are opened with H5F_CLOSE_SEMI: a leaked id would make closing fail).
// Before reading a dataset of a file the user gave: refuses one whose stored bytes cannot be
// what its shape and type need, with sdk::InputError "<where> stores N bytes where ...: the file
// is damaged". HDF5 1.10 itself reads a chunk whose recorded size was damaged past the end of
// its buffer (found by the fuzzer, tests/fuzz/corpus/snapshot/checkpoint_fuzzed_chunk_size.h5),
// so the sizes are checked first: contiguous and compact data must hold exactly the extent;
// each chunk of a chunked dataset whose filters are all Fletcher32 (what Ejecta writes) must
// hold exactly a chunk plus 4 bytes of checksum per filter. Other filter pipelines (a file
// written by h5py with compression) cannot be predicted and are left to HDF5.
void check_stored_size(hid_t dset, const std::string& where);

class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  Handle(Handle&& o) noexcept : id_(std::exchange(o.id_, H5I_INVALID_HID)), closer_(o.closer_) {}
  Handle& operator=(Handle&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = std::exchange(o.id_, H5I_INVALID_HID);
      closer_ = o.closer_;
    }
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() { reset(); }

  operator hid_t() const { return id_; }  // NOLINT: handles are passed straight to the C API
  // Closes now, ignoring a failure (the destructor's way; also for read-only objects).
  void reset() noexcept {
    if (id_ >= 0 && closer_) closer_(id_);
    id_ = H5I_INVALID_HID;
  }
  // Closes now and reports a failure (for a file, a failed close can mean unflushed data).
  void close(const std::string& what) {
    if (id_ < 0) return;
    const hid_t id = std::exchange(id_, H5I_INVALID_HID);
    check(closer_(id), what);
  }

 private:
  hid_t id_ = H5I_INVALID_HID;
  Closer closer_ = nullptr;
};

// Wraps the id an H5?create/open call returned, or fails with `what` if it is negative.
Handle make(hid_t id, Handle::Closer closer, const std::string& what);

// Turns off HDF5's printing of its error stack (per thread in a thread-safe build) for the
// lifetime of the guard; we report errors ourselves. The previous handler is restored.
class QuietHdf5 {
 public:
  QuietHdf5() {
    H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~QuietHdf5() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }
  QuietHdf5(const QuietHdf5&) = delete;
  QuietHdf5& operator=(const QuietHdf5&) = delete;

 private:
  H5E_auto2_t func_ = nullptr;
  void* data_ = nullptr;
};

// Names an object in a file for messages: "'/PartType0/Masses' in 'out/snapshot_0001.h5'".
// `file` is the final path the user knows, not the temporary one being written.
struct Where {
  std::string file;
  std::string at(const std::string& object) const { return "'" + object + "' in '" + file + "'"; }
};

// A dataspace of the given shape; scalar when dims is empty.
Handle make_space(const std::vector<hsize_t>& dims, const std::string& what);

// A dataset creation property list for particle data: chunked (at most 2^20 values a chunk)
// with HDF5's Fletcher32 checksum, so that a damaged file is refused when it is read ("data
// error detected by Fletcher32 checksum") instead of handing back wrong numbers. h5py, yt and
// ParaView read such datasets transparently. An empty dataset cannot be chunked: contiguous.
Handle checksummed_dataset(const std::vector<hsize_t>& dims, const std::string& what);

// Creates a new HDF5 file at `tmp` in the 1.8 object format at least (dense attribute storage,
// compact groups), closing with H5F_CLOSE_SEMI so that an object left open shows up as an error
// on close. `what` names the file for messages ("HDF5 file '<tmp>' (for '<final>')"); creation
// fails with "cannot create <what>".
Handle create_file(const std::filesystem::path& tmp, const std::string& what);

// Creates group `name` under `parent`; `where` names it for messages (Where::at).
Handle create_group(hid_t parent, const std::string& name, const std::string& where,
                    hid_t gcpl = H5P_DEFAULT);

// Writes attribute `name` of obj with the given file and memory types and shape (scalar when
// dims is empty); `where` names obj for messages ("group '/Header' in 'out/x.h5'").
void write_attr(hid_t obj, const std::string& name, hid_t file_type, hid_t mem_type,
                const std::vector<hsize_t>& dims, const void* data, const std::string& where);

// Typed shorthands for write_attr: scalar attributes in explicit little-endian file types, so
// files are the same on every machine.
void attr_double(hid_t obj, const std::string& name, double v, const std::string& where);
void attr_float(hid_t obj, const std::string& name, float v, const std::string& where);
void attr_int32(hid_t obj, const std::string& name, std::int32_t v, const std::string& where);
void attr_int64(hid_t obj, const std::string& name, std::int64_t v, const std::string& where);
void attr_uint64(hid_t obj, const std::string& name, std::uint64_t v, const std::string& where);

// ... and 1-D array attributes of K values.
template <std::size_t K>
void attr_doubles(hid_t obj, const std::string& name, const std::array<double, K>& v,
                  const std::string& where) {
  write_attr(obj, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {K}, v.data(), where);
}
template <std::size_t K>
void attr_uint32s(hid_t obj, const std::string& name, const std::array<std::uint32_t, K>& v,
                  const std::string& where) {
  write_attr(obj, name, H5T_STD_U32LE, H5T_NATIVE_UINT32, {K}, v.data(), where);
}
template <std::size_t K>
void attr_int64s(hid_t obj, const std::string& name, const std::array<std::int64_t, K>& v,
                 const std::string& where) {
  write_attr(obj, name, H5T_STD_I64LE, H5T_NATIVE_INT64, {K}, v.data(), where);
}

}  // namespace ejecta::io::h5
