// Reading snapshots and diagnostics of a run for verification (run_output.hpp).
#include "ejecta/tools/verification/run_output.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <regex>
#include <sstream>
#include <type_traits>
#include <utility>

#include "ejecta/core/io/hdf5_util.hpp"
#include "ejecta/core/scenario.hpp"
#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/format.hpp"

namespace ejecta::core::verification {

namespace fs = std::filesystem;
using namespace io::h5;  // NOLINT: the shared HDF5 plumbing

namespace {

bool link_exists(hid_t group, const std::string& name) { return H5Lexists(group, name.c_str(), H5P_DEFAULT) > 0; }

// The dims of a dataset (rank 1 or 2).
std::vector<hsize_t> dataset_dims(hid_t dset, const std::string& where) {
  Handle space = make(H5Dget_space(dset), H5Sclose, "cannot get the dataspace of " + where);
  const int rank = H5Sget_simple_extent_ndims(space);
  if (rank < 0) fail("cannot get the rank of " + where);
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  if (rank > 0) check(H5Sget_simple_extent_dims(space, dims.data(), nullptr), "cannot get the shape of " + where);
  return dims;
}

// Reads dataset `name` of `group` as doubles (or int64 when T is), checking it holds n rows of
// `columns` values. Returns an empty vector when the dataset does not exist.
template <class T>
std::vector<T> read_rows(hid_t group, const std::string& group_name, const std::string& name, std::size_t n,
                         int columns, const Where& w) {
  if (!link_exists(group, name)) return {};
  const std::string where = "dataset " + w.at("/" + group_name + "/" + name);
  Handle dset = make(H5Dopen2(group, name.c_str(), H5P_DEFAULT), H5Dclose, "cannot open " + where);
  const std::vector<hsize_t> dims = dataset_dims(dset, where);
  const bool shape_ok = columns == 1 ? dims.size() == 1 && dims[0] == n
                                     : dims.size() == 2 && dims[0] == n && dims[1] == static_cast<hsize_t>(columns);
  if (!shape_ok) {
    std::string shape;
    for (auto d : dims) shape += (shape.empty() ? "" : " x ") + std::to_string(d);
    throw sdk::InputError(where + " has shape (" + shape + "), expected " + std::to_string(n) +
                          (columns == 1 ? "" : " x " + std::to_string(columns)));
  }
  std::vector<T> out(n * static_cast<std::size_t>(columns));
  if (!out.empty()) {
    const hid_t mem = std::is_same_v<T, std::int64_t> ? H5T_NATIVE_INT64 : H5T_NATIVE_DOUBLE;
    check_stored_size(dset, where);
    check_read(H5Dread(dset, mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), "cannot read " + where);
  }
  return out;
}

std::vector<double> read_doubles_attr(hid_t obj, const std::string& name, std::size_t count, const std::string& where) {
  const std::string what = "attribute '" + name + "' of " + where;
  if (H5Aexists(obj, name.c_str()) <= 0) throw sdk::InputError(where + " has no attribute '" + name + "'");
  Handle attr = make(H5Aopen(obj, name.c_str(), H5P_DEFAULT), H5Aclose, "cannot open " + what);
  Handle space = make(H5Aget_space(attr), H5Sclose, "cannot get the dataspace of " + what);
  const hssize_t points = H5Sget_simple_extent_npoints(space);
  if (points != static_cast<hssize_t>(count))
    throw sdk::InputError(what + " holds " + std::to_string(points) + " values, expected " + std::to_string(count));
  std::vector<double> v(count);
  check(H5Aread(attr, H5T_NATIVE_DOUBLE, v.data()), "cannot read " + what);
  return v;
}

Snapshot read_snapshot_h5(const fs::path& file) {
  const Where w{file.string()};
  const hid_t opened = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (opened < 0) throw sdk::InputError("cannot open snapshot '" + file.string() + "' (HDF5: " + h5_detail() + ")");
  Handle f(opened, H5Fclose);
  Snapshot s;
  s.path = file;
  if (!link_exists(f, "Header")) throw sdk::InputError("snapshot '" + file.string() + "' has no /Header group");
  {
    Handle header = make(H5Gopen2(f, "Header", H5P_DEFAULT), H5Gclose, "cannot open group " + w.at("/Header"));
    const std::string where = "group " + w.at("/Header");
    s.time = read_doubles_attr(header, "Time", 1, where)[0];
    if (H5Aexists(header, "Step") > 0) s.step = static_cast<std::int64_t>(read_doubles_attr(header, "Step", 1, where)[0]);
    const std::vector<double> shift = read_doubles_attr(header, "Shift", 3, where);
    std::string group_name;
    for (const char* g : {"PartType0", "PartType1"})
      if (link_exists(f, g)) {
        group_name = g;
        break;
      }
    if (group_name.empty())
      throw sdk::InputError("snapshot '" + file.string() + "' has neither a /PartType0 nor a /PartType1 group");
    Handle g = make(H5Gopen2(f, group_name.c_str(), H5P_DEFAULT), H5Gclose, "cannot open group " + w.at("/" + group_name));
    if (!link_exists(g, "Masses") || !link_exists(g, "Coordinates"))
      throw sdk::InputError("snapshot '" + file.string() + "' has no /" + group_name + "/Masses or /" + group_name +
                            "/Coordinates dataset");
    {
      Handle m = make(H5Dopen2(g, "Masses", H5P_DEFAULT), H5Dclose, "cannot open " + w.at("/" + group_name + "/Masses"));
      const auto dims = dataset_dims(m, "dataset " + w.at("/" + group_name + "/Masses"));
      if (dims.size() != 1) throw sdk::InputError("dataset " + w.at("/" + group_name + "/Masses") + " is not one-dimensional");
      s.mass.resize(dims[0]);
    }
    const std::size_t n = s.mass.size();
    // The Header's count of this particle type (GADGET/SWIFT NumPart_ThisFile), where written,
    // must be the datasets' length: a file edited or assembled by hand may disagree.
    if (H5Aexists(header, "NumPart_ThisFile") > 0) {
      const std::vector<double> counts = read_doubles_attr(header, "NumPart_ThisFile", 6, where);
      const double count = counts[group_name == "PartType0" ? 0 : 1];
      if (count != static_cast<double>(n))
        throw sdk::InputError("snapshot '" + file.string() + "': its Header says NumPart_ThisFile = " +
                              sdk::format_number(count) + " particles of " + group_name + ", but /" + group_name +
                              "/Masses holds " + std::to_string(n));
    }
    s.mass = read_rows<double>(g, group_name, "Masses", n, 1, w);
    auto vec3 = [&](const std::string& name, std::array<std::vector<double>, 3>& out, const std::vector<double>& add) {
      const std::vector<double> rows = read_rows<double>(g, group_name, name, n, 3, w);
      if (rows.empty()) return;
      for (int k = 0; k < 3; ++k) {
        out[k].resize(n);
        for (std::size_t i = 0; i < n; ++i) out[k][i] = rows[3 * i + k] - add[k];
      }
    };
    vec3("Coordinates", s.position, shift);
    vec3("Velocities", s.velocity, {0.0, 0.0, 0.0});
    s.density = read_rows<double>(g, group_name, "Densities", n, 1, w);
    s.pressure = read_rows<double>(g, group_name, "Pressures", n, 1, w);
    s.internal_energy = read_rows<double>(g, group_name, "InternalEnergies", n, 1, w);
    s.sound_speed = read_rows<double>(g, group_name, "SoundSpeeds", n, 1, w);
    s.smoothing_length = read_rows<double>(g, group_name, "SmoothingLengths", n, 1, w);
    s.potential = read_rows<double>(g, group_name, "Potentials", n, 1, w);
    s.id = read_rows<std::int64_t>(g, group_name, "ParticleIDs", n, 1, w);
    s.body = read_rows<std::int64_t>(g, group_name, "BodyIDs", n, 1, w);
    s.material = read_rows<std::int64_t>(g, group_name, "MaterialIDs", n, 1, w);
    s.bound = read_rows<std::int64_t>(g, group_name, "BoundFlags", n, 1, w);
  }
  if (link_exists(f, "Scene")) {
    Handle scene = make(H5Gopen2(f, "Scene", H5P_DEFAULT), H5Gclose, "cannot open group " + w.at("/Scene"));
    const std::string where = "group " + w.at("/Scene");
    auto one = [&](const char* name) { return read_doubles_attr(scene, name, 1, where)[0]; };
    s.has_scene = true;
    s.scene.spacing = one("Spacing");
    s.scene.total_mass = one("TotalMass");
    s.scene.mean_density = one("MeanDensity");
    s.scene.radius = one("Radius");
    s.scene.end_time = one("EndTime");
    s.scene.target_body = static_cast<int>(one("TargetBody"));
    s.scene.target_mass = one("TargetMass");
  }
  return s;
}

}  // namespace

std::vector<fs::path> snapshot_files(const fs::path& run_dir) {
  std::error_code ec;
  if (!fs::is_directory(run_dir, ec))
    throw sdk::InputError("run folder '" + run_dir.string() + "' " +
                          (fs::exists(run_dir, ec) ? "is not a folder" : "does not exist"));
  static const std::regex pattern(R"(snapshot_(\d+)\.h5)");
  std::vector<std::pair<long long, fs::path>> found;
  for (const auto& entry : fs::directory_iterator(run_dir, ec)) {
    std::smatch m;
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file() && std::regex_match(name, m, pattern)) found.emplace_back(std::stoll(m[1]), entry.path());
  }
  if (ec) throw sdk::InputError("cannot list run folder '" + run_dir.string() + "': " + ec.message());
  if (found.empty())
    throw sdk::InputError("run folder '" + run_dir.string() + "' holds no snapshot (snapshot_NNNN.h5)");
  std::sort(found.begin(), found.end());
  std::vector<fs::path> out;
  for (auto& [k, p] : found) out.push_back(std::move(p));
  return out;
}

Snapshot read_snapshot(const fs::path& file) {
  QuietHdf5 quiet;
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) throw sdk::InputError("snapshot '" + file.string() + "' does not exist");
  try {
    return read_snapshot_h5(file);
  } catch (const sdk::RuntimeError& e) {  // a damaged file is bad input to the verifier
    throw sdk::InputError("cannot read snapshot '" + file.string() + "': " + e.what());
  }
}

void require_dataset(const Snapshot& s, const std::vector<double>& data, const std::string& what) {
  if (data.empty() && s.size() > 0)
    throw sdk::InputError("snapshot '" + s.path.string() + "' has no " + what + " dataset");
}

std::vector<double> Diagnostics::column(const std::string& name) const {
  const auto it = std::find(columns.begin(), columns.end(), name);
  if (it == columns.end()) throw sdk::InputError("'" + path.string() + "' has no column '" + name + "'");
  const auto k = static_cast<std::size_t>(it - columns.begin());
  std::vector<double> out;
  out.reserve(rows.size());
  for (const auto& r : rows) out.push_back(k < r.size() ? r[k] : std::numeric_limits<double>::quiet_NaN());
  return out;
}

Diagnostics read_diagnostics(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw sdk::InputError("cannot open '" + file.string() + "' (the run's diagnostics)");
  Diagnostics d;
  d.path = file;
  std::string line;
  auto split = [](const std::string& text) {
    std::vector<std::string> cells;
    std::stringstream ss(text);
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
    if (!text.empty() && text.back() == ',') cells.emplace_back();
    return cells;
  };
  if (!std::getline(in, line) || line.empty()) throw sdk::InputError("'" + file.string() + "' is empty");
  d.columns = split(line);
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<double> row;
    for (const auto& cell : split(line)) {
      const auto v = parse_plain_number(cell);
      row.push_back(v ? *v : std::numeric_limits<double>::quiet_NaN());
    }
    d.rows.push_back(std::move(row));
  }
  if (d.rows.empty()) throw sdk::InputError("'" + file.string() + "' has no rows");
  return d;
}

void check_particles(const Snapshot& s) {
  const std::string file = "snapshot '" + s.path.string() + "'";
  if (s.size() == 0) throw sdk::InputError(file + " holds no particles: there is nothing to analyse");
  auto finite3 = [](const std::array<std::vector<double>, 3>& v, std::size_t i) {
    return v[0].empty() || (std::isfinite(v[0][i]) && std::isfinite(v[1][i]) && std::isfinite(v[2][i]));
  };
  auto text3 = [](const std::array<std::vector<double>, 3>& v, std::size_t i) {
    return "(" + sdk::format_number(v[0][i]) + ", " + sdk::format_number(v[1][i]) + ", " + sdk::format_number(v[2][i]) +
           ")";
  };
  for (std::size_t i = 0; i < s.size(); ++i) {
    std::string what;
    if (!finite3(s.position, i)) what = "a non-finite position " + text3(s.position, i);
    else if (!finite3(s.velocity, i)) what = "a non-finite velocity " + text3(s.velocity, i);
    else if (!(std::isfinite(s.mass[i]) && s.mass[i] > 0)) what = "mass " + sdk::format_number(s.mass[i]) + " (not positive and finite)";
    if (what.empty()) continue;
    throw sdk::InputError(file + ": particle " + std::to_string(i) +
                          (s.id.empty() ? std::string() : " (id " + std::to_string(s.id[i]) + ")") + " has " + what +
                          "; a snapshot Ejecta wrote never has (the run's guard stops first): the file was changed or "
                          "comes from elsewhere");
  }
}

}  // namespace ejecta::core::verification
