#include "app/run_command.hpp"
#include "app/build_info.hpp"
#include "app/run_folder.hpp"
#include "engine/parallel.hpp"
#include "io/progress.hpp"
#include "io/run_recorder.hpp"
#include "io/scene.hpp"
#include "io/state_file.hpp"
#include "loading/equilibrium.hpp"
#include "loading/generation.hpp"
#include "loading/initial_overlap.hpp"
#include "loading/triaxial.hpp"
#include "loading/wetting.hpp"
#include "runfile/schema.hpp"
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

namespace pendular::app {

namespace {

std::string now_iso() {
  char buf[32];
  const std::time_t t = std::time(nullptr);
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

class Log {
public:
  explicit Log(const std::string& path) : f_(path, std::ios::app) {}
  template <class... A> void line(const char* fmt, A... a) {
    char buf[1024];
    std::snprintf(buf, sizeof buf, fmt, a...);
    f_ << now_iso() << " " << buf << "\n";
    f_.flush();
  }

private:
  std::ofstream f_;
};

loading::EquilibriumParams equilibrium_params(const io::Scene& s, double target) {
  loading::EquilibriumParams p;
  p.target_stress = target;
  p.max_strain_rate = s.compaction.strain_rate;
  p.servo_gain = s.loading.servo_gain;
  p.stress_tolerance = s.equilibrium.stress_tolerance;
  p.unbalanced_threshold = s.equilibrium.unbalanced_threshold;
  p.check_interval = s.equilibrium.check_interval;
  p.max_steps = s.equilibrium.max_steps;
  return p;
}

physics::CapillaryParams capillary_params(const io::Scene& s) {
  physics::CapillaryParams p;
  p.suction = s.capillary.suction;
  p.surface_tension = s.capillary.surface_tension;
  p.contact_angle_deg = s.capillary.contact_angle_deg;
  p.branch = s.capillary.branch == "drying" ? physics::HydraulicBranch::drying
                                            : physics::HydraulicBranch::wetting;
  p.detect_fusion = s.capillary.detect_fusion;
  p.model = s.capillary.model == "exact"      ? bridge::BridgeModel::exact
            : s.capillary.model == "toroidal" ? bridge::BridgeModel::toroidal
                                              : bridge::BridgeModel::table;
  return p;
}

// Named members: the parameters are five numbers of one type, which a positional fill
// would swap silently if the struct were reordered.
loading::GenerationParams generation_params(const io::Scene& s) {
  return {.count = s.particles.count,
          .seed = std::uint64_t(s.particles.seed),
          .radius_min = s.particles.radius_min,
          .radius_max = s.particles.radius_max,
          .density = s.particles.density,
          .solid_fraction = s.generation.solid_fraction};
}

// Whether random sequential placement fits a small cloud depends on the radii its seed
// draws (2 to 5 spheres at the default radii are placed by some seeds only), so no rule
// between keys can tell. The placement is deterministic and cheap (10,000 spheres in
// 0.04 s), so clouds up to this count are placed once before anything is created, and a
// cloud that cannot be placed is refused; larger ones are judged by the scene's rules
// (docs/scenes.md, "Rules between keys").
constexpr std::int64_t kTrialGenerationMax = 100000;

int refuse(const std::string& message) {
  std::cerr << "pendular-solve: " << io::printable(message) << "\n"; // it quotes user input
  return 2;
}

// The stages, in order, recording into `writer` (and VTK); `status` becomes step_limit when
// engine.max_steps stops a stage. Throws on a numerical failure or a failed write.
void run_stages(const RunOptions& o, const io::Scene& scene, Simulation& sim,
                runfile::RunWriter& writer, io::Progress& progress, Log& log, std::string& status) {
  const auto& stages = scene.stages;
  io::RunRecorder recorder(writer, stages, o.out_dir, scene.output.vtk, scene.capillary.enabled);
  loading::StageDriver driver(sim, &recorder, &progress, scene.engine.max_steps,
                              scene.output.series_interval);
  for (std::size_t k = 0; k < stages.size() && status == runfile::kStatusCompleted; ++k) {
    const std::string& name = stages[k];
    const int index = static_cast<int>(k);
    const auto t0 = std::chrono::steady_clock::now();
    const std::int64_t step0 = sim.step_count;
    const double time0 = sim.time;
    log.line("stage %d '%s' starts at step %lld", index, name.c_str(),
             static_cast<long long>(step0));
    driver.begin(index, name);
    loading::StageEnd end = loading::StageEnd::Completed;
    if (name == "generate") {
      loading::generate_cloud(sim, generation_params(scene));
      sim.prepare();
      writer.set_attr("particles", std::int64_t(sim.particles.size()));
      writer.set_attr("timestep", sim.timestep);
      driver.begin(index, name);
      driver.sample();
    } else if (name == "compact") {
      end = loading::compact_isotropic(driver, equilibrium_params(scene, scene.compaction.stress),
                                       scene.material.compaction_friction_deg);
    } else if (name == "friction") {
      end = loading::switch_friction(driver, equilibrium_params(scene, scene.loading.confinement),
                                     scene.material.friction_deg);
    } else if (name == "wet") {
      end = loading::wet_state(driver, equilibrium_params(scene, scene.loading.confinement),
                               capillary_params(scene), scene.capillary.table_refinement);
    } else if (name == "suction_path") {
      end = loading::suction_path(driver, equilibrium_params(scene, scene.loading.confinement),
                                  capillary_params(scene), scene.capillary.path,
                                  scene.capillary.table_refinement, &recorder);
    } else if (name == "triaxial") {
      loading::TriaxialParams tp{scene.loading.confinement,
                                 scene.loading.strain_rate,
                                 scene.loading.max_axial_strain,
                                 scene.loading.servo_gain,
                                 scene.loading.servo_integral_gain,
                                 scene.loading.servo_speed_factor,
                                 scene.output.snapshot_strain_interval};
      end = loading::triaxial_compression(driver, tp);
    } else if (name == "save_state") {
      const std::filesystem::path p(scene.output.state_file);
      const std::string target =
          p.is_absolute() ? p.string() : (std::filesystem::path(o.out_dir) / p).string();
      io::save_state(sim, target);
      log.line("state saved to %s", target.c_str());
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const std::string end_text = end == loading::StageEnd::Completed ? "completed" : "step_limit";
    if (name != "save_state") driver.snapshot(name);
    recorder.stage_done(index, step0, sim.step_count - step0, sim.time - time0, wall, o.threads,
                        end_text);
    progress.finish_line();
    log.line("stage %d '%s' %s: %lld steps, %.3f s simulated, %.2f s wall, porosity %.4f", index,
             name.c_str(), end_text.c_str(), static_cast<long long>(sim.step_count - step0),
             sim.time - time0, wall, sim.porosity());
    if (end == loading::StageEnd::StepLimit) status = runfile::kStatusStepLimit;
  }
}

// After a failure: the run file becomes run.failed.h5 when it can be completed (closed,
// read back); when the failure was in writing the run file itself, or it cannot be
// completed, it is removed and no run.failed.h5 is left.
void keep_what_was_recorded(std::optional<runfile::RunWriter>& writer, const std::exception& e,
                            Log& log) {
  if (!writer) { // the run file could not even be created (its .part is removed)
    std::cerr << "pendular-solve: no run.failed.h5: the run file could not be created\n";
    return;
  }
  const auto* h5_error = dynamic_cast<const h5::Error*>(&e);
  if (h5_error && h5_error->file == writer->part_path()) {
    writer->discard();
    std::cerr << "pendular-solve: no run.failed.h5: writing the run file failed, so "
              << writer->part_path() << " was removed\n";
    log.line("run file removed (its write failed)");
    return;
  }
  try {
    const std::string kept = writer->finish(runfile::kStatusFailed, e.what());
    std::cerr << "pendular-solve: what was recorded is in " << kept << "\n";
  } catch (const std::exception& e2) {
    std::cerr << "pendular-solve: no run.failed.h5: the run file could not be completed ("
              << e2.what() << "), so " << writer->part_path() << " was removed\n";
    log.line("run file removed: %s", e2.what());
  }
}

} // namespace

int run_scene(const RunOptions& o) {
  // ---- Validation: nothing is created before all of this passes. ----
  io::Scene scene;
  try {
    scene = io::load_scene(o.scene_path, o.overrides);
  } catch (const io::SceneError& e) {
    return refuse(e.what());
  }
  // A key given by --set more than once: the last value is used, and the effective scene
  // says so in a comment line, shown here too so that a slip in a command line is seen.
  for (std::size_t at = scene.text.find("# --set "); at != std::string::npos;
       at = scene.text.find("# --set ", at + 1))
    std::cerr << "pendular-solve: note: "
              << scene.text.substr(at + 2, scene.text.find('\n', at) - at - 2) << "\n";
  if (o.threads < 1 || o.threads > 1024)
    return refuse("option '--threads' = '" + std::to_string(o.threads) +
                  "' is invalid: allowed: an integer in [1, 1024]");
  const auto& stages = scene.stages;
  const bool generates = std::find(stages.begin(), stages.end(), "generate") != stages.end();
  if (!o.from_state.empty() && generates)
    return refuse("key 'stages' contains 'generate' but --from '" + o.from_state +
                  "' already provides the particles: allowed: stages without 'generate' when "
                  "--from is given");
  if (o.from_state.empty() && (stages.empty() || stages.front() != "generate"))
    return refuse(
        "key 'stages' = '" + (stages.empty() ? std::string() : stages.front()) +
        "...' does not start with 'generate' and no --from state is given: allowed: start with "
        "'generate', or pass --from STATE");
  if (generates && stages.front() != "generate")
    return refuse("key 'stages': 'generate' must be the first stage");
  if (std::count(stages.begin(), stages.end(), "generate") > 1)
    return refuse("key 'stages': 'generate' may appear once");
  if (generates && scene.particles.count <= kTrialGenerationMax) {
    Simulation trial;
    try {
      loading::generate_cloud(trial, generation_params(scene));
    } catch (const loading::StageFailure& e) {
      return refuse("key 'particles.count' = '" + std::to_string(scene.particles.count) +
                    "' cannot be placed with particles.seed = " +
                    std::to_string(scene.particles.seed) + " (" + e.what() +
                    "): allowed: a cloud the generation can place (another particles.seed or "
                    "particles.count, a lower generation.solid_fraction, a wider radius "
                    "range)");
    }
  }

  if (scene.capillary.enabled && std::count(stages.begin(), stages.end(), "suction_path")) {
    const auto& path = scene.capillary.path;
    const bool drying = scene.capillary.branch == "drying";
    for (std::size_t i = 1; i < path.size(); ++i)
      if (drying ? !(path[i] > path[i - 1]) : !(path[i] < path[i - 1]))
        return refuse(std::string("key 'capillary.path' is not ") +
                      (drying ? "increasing" : "decreasing") + " at entry " + std::to_string(i) +
                      ": allowed: a " + (drying ? "drying" : "wetting") + " path applies " +
                      (drying ? "increasing" : "decreasing") + " suctions");
  }

  Simulation sim;
  sim.contact_law = {scene.material.young_modulus, scene.material.stiffness_ratio,
                     scene.material.friction_deg};
  sim.engine = {scene.engine.damping, scene.engine.timestep_safety, scene.engine.skin_ratio,
                scene.engine.gravity};
  sim.density = scene.particles.density;
  if (!o.from_state.empty()) {
    bool wet_state = false;
    try {
      io::load_state(sim, o.from_state);
      wet_state = io::state_is_wet(o.from_state);
    } catch (const std::exception& e) {
      return refuse("option '--from' = '" + o.from_state + "' is invalid: " + e.what());
    }
    // The initial-state rule (docs/physics.md, "Initial overlaps"): finite particles, and
    // no overlap larger than loading::kMaxRunOverlap of the smaller radius, the limit a
    // running state is held to.
    if (const std::string bad = loading::check_initial_state(sim.particles, sim.walls);
        !bad.empty())
      return refuse("option '--from' = '" + o.from_state + "' is invalid: " + bad);
    if (wet_state && !scene.capillary.enabled)
      return refuse("option '--from' = '" + o.from_state +
                    "' holds a wet state (menisci) but the scene has no [capillary] section: "
                    "allowed: a wet scene");
    sim.prepare();
    if (wet_state) // continue the wet state at the scene's suction, existing menisci kept
      sim.set_capillary(loading::build_capillary_table(sim, capillary_params(scene),
                                                       scene.capillary.table_refinement),
                        capillary_params(scene), false);
  }

  std::error_code ec;
  std::filesystem::create_directories(o.out_dir, ec);
  if (ec) return refuse("option '--out' = '" + o.out_dir + "' cannot be created: " + ec.message());
  // The folder is this run's from here on: locked before anything is written in it, then
  // cleared of an earlier run's results (the --from input excepted, already read).
  RunFolderLock lock;
  if (const std::string busy = lock.acquire(o.out_dir); !busy.empty()) return refuse(busy);
  std::vector<std::string> removed;
  try {
    removed = remove_stale_outputs(o.out_dir, scene.output.state_file, o.from_state);
  } catch (const std::exception& e) {
    std::cerr << "pendular-solve: cannot clear an earlier run's outputs from '" << o.out_dir
              << "': " << e.what() << "\n";
    return 1;
  }
  parallel::set_threads(o.threads);

  // ---- The run. ----
  Log log(o.out_dir + "/run.log");
  log.line("pendular-solve %s: run %s -> %s, %d thread(s)%s%s", code_version(),
           o.scene_path.c_str(), o.out_dir.c_str(), o.threads,
           o.from_state.empty() ? "" : ", from ", o.from_state.c_str());
  if (!removed.empty()) {
    std::string names;
    for (const std::string& r : removed) names += " " + r;
    log.line("removed an earlier run's outputs:%s", names.c_str());
  }
  const std::string run_path = o.out_dir + "/run.h5";
  h5::QuietErrors quiet_hdf5; // failures are reported in one line, with the system's reason
  std::optional<runfile::RunWriter> writer;
  // Progress lines go to run.log whether or not the run is quiet: batch runs pass --quiet.
  io::Progress progress(!o.quiet, scene.output.progress_interval,
                        [&log](const std::string& text) { log.line("%s", text.c_str()); });
  std::string status = runfile::kStatusCompleted;
  try {
    writer.emplace(run_path);
    writer->set_attr("code_version", std::string(code_version()));
    writer->set_attr("scene", scene.text);
    writer->set_attr("scene_origin", o.scene_path);
    writer->set_attr("threads", std::int64_t(o.threads));
    writer->set_attr("started_at", now_iso());
    writer->set_attr("from_state", o.from_state);
    if (!o.from_state.empty()) {
      writer->set_attr("particles", std::int64_t(sim.particles.size()));
      writer->set_attr("timestep", sim.timestep);
    }
    run_stages(o, scene, sim, *writer, progress, log, status);
    writer->set_attr("finished_at", now_iso());
  } catch (const std::exception& e) {
    progress.finish_line();
    log.line("FAILED: %s", e.what());
    std::cerr << "pendular-solve: run failed at step " << sim.step_count << ": " << e.what()
              << "\n";
    keep_what_was_recorded(writer, e, log);
    return 1;
  }
  try {
    writer->finish(status);
  } catch (const std::exception& e) {
    log.line("FAILED: %s", e.what());
    std::cerr << "pendular-solve: cannot complete " << run_path << ": " << e.what()
              << "; no run.h5 was written\n";
    return 1;
  }
  log.line("run %s: %s", status.c_str(), run_path.c_str());
  return 0;
}

} // namespace pendular::app
