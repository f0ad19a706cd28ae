#include "io/run_recorder.hpp"
#include "engine/capillary_state.hpp"
#include "io/vector_rows.hpp"

namespace pendular::io {

RunRecorder::RunRecorder(runfile::RunWriter& writer, std::vector<std::string> stage_names,
                         const std::string& out_dir, bool vtk, bool wet)
    : writer_(writer), stage_names_(std::move(stage_names)), wet_(wet) {
  if (vtk) vtk_ = std::make_unique<VtkSeriesWriter>(out_dir);
  std::vector<runfile::ColumnSpec> columns({{"step", "-"},
                                            {"time", "s"},
                                            {"stage", "index into /stages"},
                                            {"eps1", "-"},
                                            {"eps2", "-"},
                                            {"eps3", "-"},
                                            {"eps_v", "-"},
                                            {"sigma1", "Pa"},
                                            {"sigma2", "Pa"},
                                            {"sigma3", "Pa"},
                                            {"q", "Pa"},
                                            {"p", "Pa"},
                                            {"porosity", "-"},
                                            {"coordination", "-"},
                                            {"unbalanced", "-"},
                                            {"kinetic_energy", "J"},
                                            {"elastic_energy", "J"},
                                            {"wall_work", "J"},
                                            {"slip_dissipation", "J"},
                                            {"damping_dissipation", "J"}});
  if (wet_)
    columns.insert(columns.end(), {{"suction", "Pa"},
                                   {"saturation", "%"},
                                   {"menisci_per_particle", "-"},
                                   {"menisci", "-"},
                                   {"mean_capillary_force", "N"},
                                   {"fused_menisci", "-"},
                                   {"capillary_stress1", "Pa"},
                                   {"capillary_stress2", "Pa"},
                                   {"capillary_stress3", "Pa"}});
  writer_.declare_series(columns);
}

void RunRecorder::sample(const Simulation& sim, const loading::Measurements& m, int stage_index) {
  std::vector<double> row{double(sim.step_count),
                          sim.time,
                          double(stage_index),
                          m.eps1,
                          m.eps2,
                          m.eps3,
                          m.eps_v,
                          m.sigma1,
                          m.sigma2,
                          m.sigma3,
                          m.q,
                          m.p,
                          m.porosity,
                          m.coordination,
                          m.unbalanced,
                          m.kinetic_energy,
                          sim.elastic_energy(),
                          sim.energy.wall_work,
                          sim.energy.slip_dissipation,
                          sim.energy.damping_dissipation};
  if (wet_) {
    const CapillaryState c = capillary_state(sim, false);
    const double suction = sim.capillary ? sim.capillary_params.suction : 0.0;
    row.insert(row.end(), {suction, c.saturation_percent, c.menisci_per_particle, double(c.menisci),
                           c.mean_force, double(c.fused), c.stress1, c.stress2, c.stress3});
  }
  writer_.append_series(row);
}

void RunRecorder::suction_level(const Simulation& sim, double suction, int stage_index) {
  if (path_columns_.empty()) {
    h5::Handle g = h5::group(writer_.root(), "/suction_path", true);
    const std::vector<runfile::ColumnSpec> specs{{"suction", "Pa"},
                                                 {"saturation", "%"},
                                                 {"menisci_per_particle", "-"},
                                                 {"menisci", "-"},
                                                 {"mean_capillary_force", "N"},
                                                 {"fused_menisci", "-"},
                                                 {"porosity", "-"},
                                                 {"step", "-"},
                                                 {"stage", "index into /stages"}};
    for (const auto& c : specs) path_columns_.emplace_back(g.get(), c.name, c.units);
  }
  const CapillaryState c = capillary_state(sim, false);
  const double values[] = {suction,           c.saturation_percent,   c.menisci_per_particle,
                           double(c.menisci), c.mean_force,           double(c.fused),
                           sim.porosity(),    double(sim.step_count), double(stage_index)};
  for (std::size_t k = 0; k < path_columns_.size(); ++k) path_columns_[k].append(values[k]);
  writer_.flush();
}

void RunRecorder::snapshot(const Simulation& sim, const std::string& label, int stage_index) {
  h5::Handle g = writer_.new_snapshot(label);
  const hid_t s = g.get();
  h5::write_attr(s, "step", sim.step_count);
  h5::write_attr(s, "time", sim.time);
  h5::write_attr(s, "stage",
                 stage_index >= 0 && std::size_t(stage_index) < stage_names_.size()
                     ? stage_names_[std::size_t(stage_index)]
                     : std::string("?"));
  h5::write_attr(s, "label", label);
  const Particles& P = sim.particles;
  const std::size_t n = P.size();
  auto put3 = [&](const char* name, const auto& v) {
    const std::vector<double> rows = to_rows(v);
    h5::write_dataset(s, name, rows.empty() ? nullptr : rows.data(), {v.size(), 3});
  };
  put3("position", P.position);
  put3("velocity", P.velocity);
  put3("angular_velocity", P.angular_velocity);
  h5::write_dataset(s, "radius", P.radius.data(), {n});
  h5::write_dataset(s, "box_min", sim.walls.lower.data(), {3});
  h5::write_dataset(s, "box_max", sim.walls.upper.data(), {3});
  const ContactStore& c = sim.contacts;
  std::vector<std::int32_t> pairs;
  std::vector<double> fn;
  std::vector<Vec3> ft;
  for (std::size_t k = 0; k < c.size(); ++k) {
    if (c.normal_force[k] <= 0.0) continue;
    pairs.push_back(std::int32_t(c.first[k]));
    pairs.push_back(std::int32_t(c.second[k]));
    fn.push_back(c.normal_force[k]);
    ft.push_back(c.friction[k].shear_force);
  }
  h5::write_dataset(s, "contact_pair", pairs.data(), {fn.size(), 2});
  h5::write_dataset(s, "contact_normal_force", fn.data(), {fn.size()});
  put3("contact_tangential_force", ft);
  if (sim.capillary) {
    const CapillaryState c = capillary_state(sim, true);
    const std::size_t k = c.records.size();
    std::vector<std::int32_t> mp;
    std::vector<double> vol, force, d1, d2;
    std::vector<std::uint8_t> fused;
    for (const MeniscusRecord& r : c.records) {
      mp.push_back(std::int32_t(r.first));
      mp.push_back(std::int32_t(r.second));
      vol.push_back(r.volume);
      force.push_back(r.force);
      d1.push_back(r.delta1_deg);
      d2.push_back(r.delta2_deg);
      fused.push_back(r.fused);
    }
    h5::write_attr(s, "suction", sim.capillary_params.suction);
    h5::write_dataset(s, "meniscus_pair", mp.data(), {k, 2});
    h5::write_dataset(s, "meniscus_volume", vol.data(), {k});
    h5::write_dataset(s, "meniscus_force", force.data(), {k});
    h5::write_dataset(s, "meniscus_delta1_deg", d1.data(), {k});
    h5::write_dataset(s, "meniscus_delta2_deg", d2.data(), {k});
    h5::write_dataset(s, "meniscus_fused", fused.data(), {k});
  }
  writer_.flush();
  if (vtk_) {
    char name[32];
    std::snprintf(name, sizeof name, "%04d", writer_.snapshot_count() - 1);
    vtk_->write(sim, std::string(name) + "_" + label);
  }
}

void RunRecorder::stage_done(int stage_index, std::int64_t start_step, std::int64_t steps,
                             double simulated_time, double wall_seconds, int threads,
                             const std::string& end) {
  h5::Handle g = writer_.stage_group(stage_index, stage_names_.at(std::size_t(stage_index)));
  h5::write_attr(g.get(), "name", stage_names_.at(std::size_t(stage_index)));
  h5::write_attr(g.get(), "start_step", start_step);
  h5::write_attr(g.get(), "steps", steps);
  h5::write_attr(g.get(), "simulated_time", simulated_time);
  h5::write_attr(g.get(), "wall_seconds", wall_seconds);
  h5::write_attr(g.get(), "threads", std::int64_t(threads));
  h5::write_attr(g.get(), "end", end);
  writer_.flush();
}

} // namespace pendular::io
