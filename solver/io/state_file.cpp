#include "io/state_file.hpp"
#include "io/scene.hpp"
#include "io/vector_rows.hpp"
#include "runfile/h5file.hpp"
#include <filesystem>

namespace pendular::io {

namespace {
template <class V> void put3(hid_t g, const char* name, const std::vector<V>& v) {
  const auto f = to_rows(v);
  h5::write_dataset(g, name, f.data(), {v.size(), 3});
}
void put1(hid_t g, const char* name, const std::vector<double>& v) {
  h5::write_dataset(g, name, v.data(), {v.size()});
}
} // namespace

namespace {
void write_state(const Simulation& sim, const std::string& part) {
  {
    h5::File f = h5::File::create(part);
    h5::Handle g = h5::group(f.id(), "/state", true);
    const hid_t s = g.get();
    h5::write_attr(s, "format_version", kStateFormatVersion);
    h5::write_attr(s, "step", sim.step_count);
    h5::write_attr(s, "time", sim.time);
    h5::write_attr(s, "timestep", sim.timestep);
    h5::write_attr(s, "friction_deg", sim.contact_law.friction_deg);
    h5::write_attr(s, "young_modulus", sim.contact_law.young_modulus);
    h5::write_attr(s, "stiffness_ratio", sim.contact_law.stiffness_ratio);
    h5::write_attr(s, "density", sim.density);
    h5::write_attr(s, "damping", sim.engine.damping);
    h5::write_attr(s, "wall_work", sim.energy.wall_work);
    h5::write_attr(s, "slip_dissipation", sim.energy.slip_dissipation);
    h5::write_attr(s, "damping_dissipation", sim.energy.damping_dissipation);
    h5::write_attr(s, "gravity_work", sim.energy.gravity_work);
    const Particles& P = sim.particles;
    put3(s, "position", P.position);
    put3(s, "velocity", P.velocity);
    put3(s, "angular_velocity", P.angular_velocity);
    put1(s, "radius", P.radius);
    put1(s, "mass", P.mass);
    const WallBox& w = sim.walls;
    h5::write_dataset(s, "box_min", w.lower.data(), {3});
    h5::write_dataset(s, "box_max", w.upper.data(), {3});
    // The servo of the next step reads the wall forces of the last evaluation.
    h5::write_dataset(s, "wall_force_min", w.lower_force.data(), {3});
    h5::write_dataset(s, "wall_force_max", w.upper_force.data(), {3});
    h5::write_dataset(s, "wall_stiffness_min", w.lower_stiffness.data(), {3});
    h5::write_dataset(s, "wall_stiffness_max", w.upper_stiffness.data(), {3});
    const ContactStore& c = sim.contacts;
    std::vector<std::int32_t> pairs(2 * c.size());
    std::vector<Vec3> shear(c.size());
    for (std::size_t k = 0; k < c.size(); ++k) {
      pairs[2 * k] = std::int32_t(c.first[k]);
      pairs[2 * k + 1] = std::int32_t(c.second[k]);
      shear[k] = c.friction[k].shear_force;
    }
    h5::write_dataset(s, "contact_pair", pairs.data(), {c.size(), 2});
    put3(s, "tangential_force", shear);
    put1(s, "contact_normal_force", c.normal_force);
    if (sim.capillary) { // wet state: meniscus history and the suction it was made at
      h5::write_dataset(s, "meniscus", c.meniscus.data(), {c.meniscus.size()});
      h5::write_attr(s, "suction", sim.capillary_params.suction);
    }
    g.reset();
    f.close(); // checked: a full disk shows here at the latest
  }
  if (!h5::readable(part, "/state", "format_version"))
    throw h5::Error("'" + part + "' does not read back as HDF5 after closing", part);
}
} // namespace

// Written as PATH.part, closed (checked) and read back, then renamed: a file under the
// final name is complete. On any failure the .part file is removed and nothing is renamed.
void save_state(const Simulation& sim, const std::string& path) {
  const std::string part = path + ".part";
  try {
    write_state(sim, part);
    std::filesystem::rename(part, path);
  } catch (const std::exception& e) {
    std::error_code ec;
    std::filesystem::remove(part, ec);
    throw std::runtime_error("cannot write state file '" + path + "': " + e.what());
  }
}

bool state_is_wet(const std::string& path) {
  h5::File f = h5::File::open_read(path);
  return h5::exists(f.id(), "/state/meniscus");
}

namespace {
// A state is read only whole: every dataset must have the shape that the particle count
// (radius) or the contact count (contact_pair) gives it, since the engine indexes them by
// those counts (a short dataset would be read past its end, an empty one would silently
// drop the history it holds).
std::string shape_text(const std::vector<hsize_t>& dims) {
  std::string t = "[";
  for (std::size_t i = 0; i < dims.size(); ++i) t += (i ? ", " : "") + std::to_string(dims[i]);
  return t + "]";
}

/// Refuses the file unless dataset `name` has the shape `want`; `counted` says where its rows
/// come from, for the message.
void require_shape(const std::string& path, const std::string& name,
                   const std::vector<hsize_t>& dims, const std::vector<hsize_t>& want,
                   const std::string& counted) {
  if (dims != want)
    throw h5::Error("'" + printable(path) + "': dataset /state/" + name + " has shape " +
                    shape_text(dims) + " but must be " + shape_text(want) + " (" + counted +
                    "): not a complete state");
}

std::vector<double> read_shaped(hid_t s, const std::string& path, const std::string& name,
                                const std::vector<hsize_t>& want, const std::string& counted) {
  std::vector<hsize_t> dims;
  auto v = h5::read_doubles(s, name, &dims);
  require_shape(path, name, dims, want, counted);
  return v;
}
} // namespace

void load_state(Simulation& sim, const std::string& path) {
  h5::File f = h5::File::open_read(path);
  const std::string shown = "'" + printable(path) + "'";
  if (!h5::exists(f.id(), "/state"))
    throw h5::Error(shown + " is not a pendular state file (no /state group)");
  h5::Handle g = h5::group(f.id(), "/state", false);
  const hid_t s = g.get();
  const std::int64_t version = h5::read_attr_int(s, "format_version");
  if (version != kStateFormatVersion)
    throw h5::Error(shown + " has state format_version " + std::to_string(version) +
                    "; this build reads " + std::to_string(kStateFormatVersion));
  // The particle count is the length of radius; every per-particle dataset follows it.
  std::vector<hsize_t> radius_dims;
  const std::vector<double> radius = h5::read_doubles(s, "radius", &radius_dims);
  if (radius_dims.size() != 1 || radius.empty())
    throw h5::Error(shown + ": dataset /state/radius has shape " + shape_text(radius_dims) +
                    " but must be [N] with N ≥ 1 particles: not a complete state");
  const hsize_t n = radius.size();
  const std::string per_particle = std::to_string(n) + " particles (radius)";
  const std::string per_box = "one value per axis";
  Particles& P = sim.particles;
  P = Particles{};
  P.position = from_rows<PaddedVec3>(read_shaped(s, path, "position", {n, 3}, per_particle));
  P.velocity = from_rows<PaddedVec3>(read_shaped(s, path, "velocity", {n, 3}, per_particle));
  P.angular_velocity =
      from_rows<PaddedVec3>(read_shaped(s, path, "angular_velocity", {n, 3}, per_particle));
  P.radius = radius;
  P.mass = read_shaped(s, path, "mass", {n}, per_particle);
  P.inertia.resize(n);
  for (std::size_t i = 0; i < n; ++i) P.inertia[i] = 0.4 * P.mass[i] * P.radius[i] * P.radius[i];
  P.force.assign(n, Vec3::Zero());
  P.torque.assign(n, Vec3::Zero());
  const auto lo = read_shaped(s, path, "box_min", {3}, per_box),
             hi = read_shaped(s, path, "box_max", {3}, per_box);
  const auto flo = read_shaped(s, path, "wall_force_min", {3}, per_box),
             fhi = read_shaped(s, path, "wall_force_max", {3}, per_box);
  const auto klo = read_shaped(s, path, "wall_stiffness_min", {3}, per_box),
             khi = read_shaped(s, path, "wall_stiffness_max", {3}, per_box);
  sim.walls = WallBox{};
  for (int a = 0; a < 3; ++a) {
    sim.walls.lower[a] = lo[a];
    sim.walls.upper[a] = hi[a];
    sim.walls.lower_force[a] = flo[a];
    sim.walls.upper_force[a] = fhi[a];
    sim.walls.lower_stiffness[a] = klo[a];
    sim.walls.upper_stiffness[a] = khi[a];
  }
  sim.step_count = h5::read_attr_int(s, "step");
  sim.time = h5::read_attr_double(s, "time");
  sim.timestep = h5::read_attr_double(s, "timestep");
  sim.density = h5::read_attr_double(s, "density");
  sim.contact_law.friction_deg = h5::read_attr_double(s, "friction_deg");
  sim.energy.wall_work = h5::read_attr_double(s, "wall_work");
  sim.energy.slip_dissipation = h5::read_attr_double(s, "slip_dissipation");
  sim.energy.damping_dissipation = h5::read_attr_double(s, "damping_dissipation");
  sim.energy.gravity_work = h5::read_attr_double(s, "gravity_work");

  // Contact history. The neighbour list is rebuilt at the first step after a restart, so
  // the candidate list may differ from the uninterrupted run's; forces do not, because
  // both lists contain every touching pair, histories are carried over by pair, and
  // per-particle sums run over touching pairs in (first, second) order in both.
  // The contact count is the rows of contact_pair; the history datasets follow it.
  std::vector<hsize_t> pair_dims;
  const auto pairs = h5::read_ints(s, "contact_pair", &pair_dims);
  if (pair_dims.size() != 2 || pair_dims[1] != 2)
    throw h5::Error(shown + ": dataset /state/contact_pair has shape " + shape_text(pair_dims) +
                    " but must be [M, 2] (one row a contact): not a complete state");
  const hsize_t m = pair_dims[0];
  const std::string per_contact = std::to_string(m) + " contacts (contact_pair)";
  const auto shear = from_rows(read_shaped(s, path, "tangential_force", {m, 3}, per_contact));
  std::vector<double> normal = read_shaped(s, path, "contact_normal_force", {m}, per_contact);
  // The store keeps pairs sorted by (first, second), each once (it merges lists in order).
  std::vector<std::uint32_t> first(m), second(m);
  for (std::size_t k = 0; k < m; ++k) {
    const std::int64_t i = pairs[2 * k], j = pairs[2 * k + 1];
    const bool after_previous =
        k == 0 || i > first[k - 1] || (i == first[k - 1] && j > second[k - 1]);
    if (i < 0 || i >= j || j >= std::int64_t(n) || !after_previous)
      throw h5::Error(shown + ": contact_pair row " + std::to_string(k) + " (" + std::to_string(i) +
                      ", " + std::to_string(j) +
                      ") is not a valid pair: allowed: 0 ≤ first < second < " + std::to_string(n) +
                      ", rows in increasing (first, second) order, each pair once");
    first[k] = std::uint32_t(i);
    second[k] = std::uint32_t(j);
  }
  sim.contacts = ContactStore{};
  sim.contacts.replace_pairs(std::move(first), std::move(second), n);
  sim.grid.invalidate(); // the next step rebuilds the list at the loaded positions
  for (std::size_t k = 0; k < m; ++k) sim.contacts.friction[k].shear_force = shear[k];
  sim.contacts.normal_force = std::move(normal);
  if (h5::exists(s, "meniscus")) {
    std::vector<hsize_t> dims;
    const auto flags = h5::read_ints(s, "meniscus", &dims);
    require_shape(path, "meniscus", dims, {m}, per_contact);
    sim.contacts.meniscus.assign(flags.begin(), flags.end());
    sim.contacts.menisci_enabled = true;
  }
}

} // namespace pendular::io
