#pragma once
// The raw bytes of every particle dataset of a snapshot, for tests that compare runs bit for bit
// (restarts, thread counts, global against individual steps).
#include <gtest/gtest.h>
#include <hdf5.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace ejecta::test {

// Every dataset of the particle group (PartType0 for SPH gas, PartType1 for N-body) as raw bytes.
inline std::map<std::string, std::vector<unsigned char>> particle_datasets(const std::filesystem::path& file) {
  std::map<std::string, std::vector<unsigned char>> out;
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  EXPECT_GE(f, 0) << file;
  if (f < 0) return out;
  const char* group = H5Lexists(f, "PartType0", H5P_DEFAULT) > 0 ? "/PartType0" : "/PartType1";
  const hid_t g = H5Gopen2(f, group, H5P_DEFAULT);
  hsize_t n = 0;
  H5Gget_num_objs(g, &n);
  for (hsize_t i = 0; i < n; ++i) {
    char name[256];
    H5Gget_objname_by_idx(g, i, name, sizeof name);
    const hid_t d = H5Dopen2(g, name, H5P_DEFAULT);
    const hid_t t = H5Dget_type(d);
    const hsize_t bytes = H5Dget_storage_size(d);
    std::vector<unsigned char> buf(bytes);
    if (bytes) H5Dread(d, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data());
    out[name] = std::move(buf);
    H5Tclose(t);
    H5Dclose(d);
  }
  H5Gclose(g);
  H5Fclose(f);
  return out;
}


}  // namespace ejecta::test
