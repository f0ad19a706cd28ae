#include "runfile_fixture.hpp"

#include <hdf5.h>

#include <stdexcept>
#include <unistd.h>

namespace pendular::render::test {

namespace {

void check(herr_t status, const std::string& what) {
  if (status < 0) throw std::runtime_error("fixture: HDF5 failed: " + what);
}

void write_array(hid_t group, const std::string& name, hid_t file_type, hid_t mem_type,
                 const void* data, std::size_t rows, std::size_t cols) {
  const hsize_t dims[2] = {rows, cols};
  const hid_t space = H5Screate_simple(cols ? 2 : 1, dims, nullptr);
  const hid_t d =
      H5Dcreate2(group, name.c_str(), file_type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (d < 0) throw std::runtime_error("fixture: cannot create " + name);
  if (rows) check(H5Dwrite(d, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), name);
  H5Dclose(d);
  H5Sclose(space);
}

void write_doubles(hid_t g, const FixtureSnapshot& s, const std::string& name, const double* data,
                   std::size_t rows, std::size_t cols = 0) {
  if (s.omit.count(name)) return;
  write_array(g, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, data, rows, cols);
}

void write_pairs(hid_t g, const FixtureSnapshot& s, const std::string& name,
                 const std::vector<std::array<int, 2>>& pairs) {
  if (s.omit.count(name)) return;
  write_array(g, name, H5T_STD_I32LE, H5T_NATIVE_INT, pairs.data(), pairs.size(), 2);
}

template <typename T>
void write_scalar_attribute(hid_t loc, const char* name, hid_t file_type, hid_t mem_type, T value) {
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t a = H5Acreate2(loc, name, file_type, space, H5P_DEFAULT, H5P_DEFAULT);
  check(H5Awrite(a, mem_type, &value), name);
  H5Aclose(a);
  H5Sclose(space);
}

void write_string_attribute(hid_t loc, const char* name, const std::string& value) {
  // Variable-length UTF-8, as h5py and most writers store strings.
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  H5Tset_cset(type, H5T_CSET_UTF8);
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t a = H5Acreate2(loc, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  const char* p = value.c_str();
  check(H5Awrite(a, type, &p), name);
  H5Aclose(a);
  H5Sclose(space);
  H5Tclose(type);
}

} // namespace

void write_run_file(const std::filesystem::path& file,
                    const std::vector<FixtureSnapshot>& snapshots,
                    const std::map<std::string, std::vector<double>>& series, long format_version,
                    const std::map<int, std::string>& stage_names) {
  const hid_t f = H5Fcreate(file.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (f < 0) throw std::runtime_error("fixture: cannot create " + file.string());
  write_scalar_attribute(f, "format_version", H5T_STD_I64LE, H5T_NATIVE_LONG, format_version);
  write_string_attribute(f, "status", "completed");

  const hid_t snaps = H5Gcreate2(f, "snapshots", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  for (const auto& s : snapshots) {
    const hid_t g = H5Gcreate2(snaps, s.name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    write_scalar_attribute(g, "step", H5T_STD_I64LE, H5T_NATIVE_INT64, s.step);
    write_scalar_attribute(g, "time", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, s.time);
    write_string_attribute(g, "stage", s.stage);
    const std::size_t n = s.position.size();
    const std::vector<std::array<double, 3>> velocity(n, {0, 0, 0});
    write_doubles(g, s, "position", s.position.data()->data(), n, 3);
    write_doubles(g, s, "radius", s.radius.data(), s.radius.size());
    write_doubles(g, s, "velocity", velocity.data()->data(), n, 3);
    write_doubles(g, s, "box_min", s.box_min.data(), 3);
    write_doubles(g, s, "box_max", s.box_max.data(), 3);
    write_pairs(g, s, "contact_pair", s.contact_pair);
    write_doubles(g, s, "contact_normal_force", s.contact_normal_force.data(),
                  s.contact_normal_force.size());
    if (s.wet) {
      write_pairs(g, s, "meniscus_pair", s.meniscus_pair);
      const std::size_t k = s.meniscus_pair.size();
      write_doubles(g, s, "meniscus_volume", s.meniscus_volume.data(), k);
      write_doubles(g, s, "meniscus_force", s.meniscus_force.data(), k);
      write_doubles(g, s, "meniscus_delta1_deg", s.meniscus_delta1_deg.data(), k);
      write_doubles(g, s, "meniscus_delta2_deg", s.meniscus_delta2_deg.data(), k);
      if (!s.omit.count("meniscus_fused"))
        write_array(g, "meniscus_fused", H5T_STD_U8LE, H5T_NATIVE_UINT8, s.meniscus_fused.data(), k,
                    0);
    }
    H5Gclose(g);
  }
  H5Gclose(snaps);

  if (!series.empty()) {
    // The row identity every run has (step, time, stage 0 unless given) and the stage's
    // group, so that the file passes the reader's checks of /series and /stages.
    const std::size_t rows = series.begin()->second.size();
    std::map<std::string, std::vector<double>> all = series;
    for (const char* c : {"step", "time", "stage"}) all.emplace(c, std::vector<double>(rows, 0.0));
    const hid_t g = H5Gcreate2(f, "series", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    for (const auto& [name, v] : all)
      write_array(g, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, v.data(), v.size(), 0);
    H5Gclose(g);
    std::set<int> indices;
    for (double k : all.at("stage")) indices.insert(static_cast<int>(k));
    for (const auto& entry : stage_names) indices.insert(entry.first);
    const hid_t stages = H5Gcreate2(f, "stages", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    for (int k : indices) {
      const auto named = stage_names.find(k);
      const std::string stage = named != stage_names.end() ? named->second : "triaxial";
      const std::string name = (k < 10 ? "0" : "") + std::to_string(k) + "_" + stage;
      const hid_t st = H5Gcreate2(stages, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
      write_string_attribute(st, "name", stage);
      for (const char* a : {"start_step", "steps", "threads"})
        write_scalar_attribute(st, a, H5T_STD_I64LE, H5T_NATIVE_INT64, std::int64_t(1));
      for (const char* a : {"simulated_time", "wall_seconds"})
        write_scalar_attribute(st, a, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, 1.0);
      write_string_attribute(st, "end", "completed");
      H5Gclose(st);
    }
    H5Gclose(stages);
  }
  H5Fclose(f);
}

FixtureSnapshot two_bridge_snapshot() {
  FixtureSnapshot s;
  s.name = "drying";
  s.step = 500;
  s.time = 1e-3;
  s.stage = "drying";
  s.position = {{0, 0, 0}, {1e-4, 0, 0}, {2e-4, 0, 0}};
  s.radius = {2.5e-5, 2.5e-5, 2.5e-5};
  s.box_min = {-5e-5, -5e-5, -5e-5};
  s.box_max = {2.5e-4, 5e-5, 5e-5};
  s.wet = true;
  s.meniscus_pair = {{0, 1}, {1, 2}};
  s.meniscus_volume = {2e-16, 1.5e-15};
  s.meniscus_force = {1e-6, 9e-6};
  s.meniscus_delta1_deg = {15, 30};
  s.meniscus_delta2_deg = {15, 30};
  s.meniscus_fused = {0, 0};
  return s;
}

std::filesystem::path fresh_directory(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("pendular-render-test-" + std::to_string(getpid())) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

} // namespace pendular::render::test
