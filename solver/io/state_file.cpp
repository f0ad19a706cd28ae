#include "io/state_file.hpp"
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

void load_state(Simulation& sim, const std::string& path) {
  h5::File f = h5::File::open_read(path);
  if (!h5::exists(f.id(), "/state"))
    throw h5::Error("'" + path + "' is not a pendular state file (no /state group)");
  h5::Handle g = h5::group(f.id(), "/state", false);
  const hid_t s = g.get();
  const std::int64_t version = h5::read_attr_int(s, "format_version");
  if (version != kStateFormatVersion)
    throw h5::Error("'" + path + "' has state format_version " + std::to_string(version) +
                    "; this build reads " + std::to_string(kStateFormatVersion));
  Particles& P = sim.particles;
  P = Particles{};
  P.position = from_rows<PaddedVec3>(h5::read_doubles(s, "position"));
  P.velocity = from_rows<PaddedVec3>(h5::read_doubles(s, "velocity"));
  P.angular_velocity = from_rows<PaddedVec3>(h5::read_doubles(s, "angular_velocity"));
  P.radius = h5::read_doubles(s, "radius");
  P.mass = h5::read_doubles(s, "mass");
  const std::size_t n = P.radius.size();
  if (P.position.size() != n || P.mass.size() != n || P.velocity.size() != n)
    throw h5::Error("'" + path + "': particle datasets have inconsistent lengths");
  P.inertia.resize(n);
  for (std::size_t i = 0; i < n; ++i) P.inertia[i] = 0.4 * P.mass[i] * P.radius[i] * P.radius[i];
  P.force.assign(n, Vec3::Zero());
  P.torque.assign(n, Vec3::Zero());
  const auto lo = h5::read_doubles(s, "box_min"), hi = h5::read_doubles(s, "box_max");
  sim.walls = WallBox{};
  for (int a = 0; a < 3; ++a) {
    sim.walls.lower[a] = lo.at(a);
    sim.walls.upper[a] = hi.at(a);
  }
  const auto flo = h5::read_doubles(s, "wall_force_min"),
             fhi = h5::read_doubles(s, "wall_force_max");
  const auto klo = h5::read_doubles(s, "wall_stiffness_min"),
             khi = h5::read_doubles(s, "wall_stiffness_max");
  for (int a = 0; a < 3; ++a) {
    sim.walls.lower_force[a] = flo.at(a);
    sim.walls.upper_force[a] = fhi.at(a);
    sim.walls.lower_stiffness[a] = klo.at(a);
    sim.walls.upper_stiffness[a] = khi.at(a);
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
  const auto pairs = h5::read_ints(s, "contact_pair");
  const auto shear = from_rows(h5::read_doubles(s, "tangential_force"));
  std::vector<std::uint32_t> first(pairs.size() / 2), second(pairs.size() / 2);
  for (std::size_t k = 0; k < first.size(); ++k) {
    first[k] = std::uint32_t(pairs[2 * k]);
    second[k] = std::uint32_t(pairs[2 * k + 1]);
    if (first[k] >= n || second[k] >= n || first[k] >= second[k])
      throw h5::Error("'" + path + "': contact_pair row " + std::to_string(k) +
                      " is not a valid pair");
  }
  sim.contacts = ContactStore{};
  sim.contacts.replace_pairs(std::move(first), std::move(second), n);
  sim.grid.invalidate(); // the next step rebuilds the list at the loaded positions
  for (std::size_t k = 0; k < shear.size() && k < sim.contacts.size(); ++k)
    sim.contacts.friction[k].shear_force = shear[k];
  sim.contacts.normal_force = h5::read_doubles(s, "contact_normal_force");
  sim.contacts.normal_force.resize(sim.contacts.size(), 0.0);
  if (h5::exists(s, "meniscus")) {
    const auto flags = h5::read_ints(s, "meniscus");
    if (flags.size() != sim.contacts.size())
      throw h5::Error("'" + path + "': meniscus has " + std::to_string(flags.size()) +
                      " entries for " + std::to_string(sim.contacts.size()) + " pairs");
    sim.contacts.meniscus.assign(flags.begin(), flags.end());
    sim.contacts.menisci_enabled = true;
  }
}

} // namespace pendular::io
