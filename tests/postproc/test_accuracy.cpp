// Accuracy-cost study (postproc/accuracy.hpp) on synthetic runs: the knob of a run is
// found from its scene against the reference, errors are |mean − ref|/|ref| with the
// stated references (the run; the largest N for sample size; the worst single run for the
// floor), the inertial number is I = ε̇·(Rmin + Rmax)·√(ρ/σ3), envelopes recover Φ and c
// exactly from states on a Mohr-Coulomb line, recommendations pick the cheapest value
// within the tolerance and leave out quantities the floor cannot resolve.
#include "postproc/accuracy.hpp"
#include "postproc/errors.hpp"
#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <numbers>
#include <unistd.h>

namespace {
using namespace pendular::post;

constexpr double deg = std::numbers::pi / 180.0;

std::map<std::string, std::string> base_scene(bool wet) {
  std::map<std::string, std::string> s = {{"particles.count", "1000"},
                                          {"particles.seed", "1"},
                                          {"particles.radius_min", "1.75e-5"},
                                          {"particles.radius_max", "3.5e-5"},
                                          {"particles.density", "2600"},
                                          {"engine.timestep_safety", "0.2"},
                                          {"engine.damping", "0.2"},
                                          {"engine.skin_ratio", "0.3"},
                                          {"loading.strain_rate", "11.2"},
                                          {"loading.confinement", "10000"},
                                          {"loading.max_axial_strain", "0.06"},
                                          {"stages", "[\"friction\", \"triaxial\"]"}};
  if (wet) {
    s["capillary.model"] = "\"table\"";
    s["capillary.table_refinement"] = "4";
    s["capillary.suction"] = "30000";
  }
  return s;
}

// A run at confinement sigma3 whose peak lies on the envelope (phi, c); q_scale scales
// the deviator (a knob's error), wall its wall time.
AccuracyRun run(const std::string& path, bool wet, std::map<std::string, std::string> changes,
                double wall, double q_scale = 1.0, double phi = 30, double c = 0) {
  AccuracyRun r;
  r.scene = base_scene(wet);
  for (const auto& [k, v] : changes) r.scene[k] = v;
  RunSummary& s = r.summary;
  s.path = path;
  s.status = "completed";
  s.key = wet ? GroupKey{"wet", 30000, "wetting"} : GroupKey{};
  s.confinement = std::stod(r.scene.at("loading.confinement"));
  s.peak_found = true;
  const double sp = std::sin(phi * deg), cp = std::cos(phi * deg);
  s.sigma3_peak = s.confinement;
  s.sigma1_peak = s.confinement * (1 + sp) / (1 - sp) + 2 * c * cp / (1 - sp);
  s.q_peak = q_scale * (s.sigma1_peak - s.sigma3_peak);
  s.eps1_peak = 0.02;
  s.sr_start = s.sr_peak = wet ? 1.8 : NAN;
  s.km_start = s.km_peak = wet ? 5.3 : NAN;
  r.wall_seconds = wall;
  return r;
}

const KnobPoint& point(const AccuracyStudy& s, const std::string& state, const std::string& knob,
                       const std::string& value) {
  for (const KnobPoint& p : s.points)
    if (p.state == state && p.knob == knob && p.value == value) return p;
  throw std::runtime_error("no point " + state + " " + knob + " " + value);
}

const Recommendation& recommendation(const AccuracyStudy& s, const std::string& knob,
                                     const std::string& quantity) {
  for (const Recommendation& r : s.recommended)
    if (r.knob == knob && r.quantity == quantity) return r;
  throw std::runtime_error("no recommendation " + knob + " " + quantity);
}

TEST(Accuracy, KnobsAreReadFromTheScenesAndErrorsAreRelativeToTheReference) {
  std::vector<AccuracyRun> runs = {
      run("ref", false, {}, 100.0),
      run("s05", false, {{"engine.timestep_safety", "0.5"}}, 40.0, 1.01),
      run("s08", false, {{"engine.timestep_safety", "0.8"}}, 25.0, 1.05),
      run("rate", false, {{"loading.strain_rate", "37.4"}}, 30.0, 0.99),
      run("damp", false, {{"engine.damping", "0.7"}}, 100.0, 1.0),
      run("odd", false, {{"engine.damping", "0.7"}, {"engine.skin_ratio", "1"}}, 90.0),
  };
  const AccuracyStudy s = analyse_accuracy(std::move(runs), {"ref"}, 0.02);
  // q_peak is the first quantity: errors are the imposed scalings.
  EXPECT_NEAR(point(s, "dry", "timestep_safety", "0.5").errors[0], 0.01, 1e-12);
  EXPECT_NEAR(point(s, "dry", "timestep_safety", "0.8").errors[0], 0.05, 1e-12);
  EXPECT_EQ(point(s, "dry", "timestep_safety", "0.2").errors[0], 0.0);
  EXPECT_TRUE(point(s, "dry", "timestep_safety", "0.2").reference);
  EXPECT_NEAR(point(s, "dry", "damping", "0.7").errors[0], 0.0, 1e-15);
  // Two keys at once are not one knob: "settings", named by both keys.
  EXPECT_EQ(point(s, "dry", "settings", "engine.damping=0.7, engine.skin_ratio=1").runs.size(), 1u);
  // I = ε̇·(Rmin + Rmax)·√(ρ/σ3) = 37.4 · 5.25e-5 · √(2600/1e4).
  bool found = false;
  for (const KnobPoint& p : s.points)
    if (p.knob == "inertial_number" && !p.reference) {
      EXPECT_NEAR(p.x, 37.4 * 5.25e-5 * std::sqrt(0.26), 1e-15);
      EXPECT_NEAR(p.errors[0], 0.01, 1e-12);
      found = true;
    }
  EXPECT_TRUE(found);
  // Cheapest within 2 %: 0.5 (1 % at 40 s), not 0.8 (5 %); speed-up 100/40.
  const Recommendation& r = recommendation(s, "timestep_safety", "all");
  EXPECT_EQ(r.value, "0.5");
  EXPECT_NEAR(r.speedup, 2.5, 1e-12);
  EXPECT_NEAR(r.error, 0.01, 1e-12);
}

TEST(Accuracy, KnobsWithAConvergedEndAreComparedWithThatEnd) {
  // The time step converges as it shrinks: its axis is measured against 0.1, not against
  // the study's reference at 0.2 (2 % above it here); damping has no converged end.
  std::vector<AccuracyRun> runs = {
      run("ref", false, {}, 100.0),
      run("s01", false, {{"engine.timestep_safety", "0.1"}}, 200.0, 1.0 / 1.02),
      run("s05", false, {{"engine.timestep_safety", "0.5"}}, 40.0, 1.01 / 1.02),
      run("d04", false, {{"engine.damping", "0.4"}}, 100.0, 1.03),
  };
  const AccuracyStudy s = analyse_accuracy(std::move(runs), {"ref"}, 0.02);
  EXPECT_TRUE(point(s, "dry", "timestep_safety", "0.1").reference);
  EXPECT_FALSE(point(s, "dry", "timestep_safety", "0.2").reference);
  EXPECT_NEAR(point(s, "dry", "timestep_safety", "0.2").errors[0], 0.02, 1e-12);
  EXPECT_NEAR(point(s, "dry", "timestep_safety", "0.5").errors[0], 0.01, 1e-12);
  EXPECT_TRUE(point(s, "dry", "damping", "0.2").reference);
  EXPECT_NEAR(point(s, "dry", "damping", "0.4").errors[0], 0.03, 1e-12);
  // Cheapest within 2 % of the converged end: 0.5 (1 %), 5× faster than 0.1.
  const Recommendation& r = recommendation(s, "timestep_safety", "q_peak");
  EXPECT_EQ(r.value, "0.5");
  EXPECT_NEAR(r.speedup, 5.0, 1e-12);
}

TEST(Accuracy, SampleSizeIsComparedWithTheLargestNAndPoolsSeeds) {
  std::vector<AccuracyRun> runs = {run("ref", true, {}, 10.0)};
  // N = 500: seeds at −6 % and +2 % (mean −2 %); N = 4000 (largest): +1 % and +3 % (+2 %).
  runs.push_back(
      run("n500a", true, {{"particles.count", "500"}, {"particles.seed", "1"}}, 5, 0.94));
  runs.push_back(
      run("n500b", true, {{"particles.count", "500"}, {"particles.seed", "2"}}, 5, 1.02));
  runs.push_back(
      run("n4ka", true, {{"particles.count", "4000"}, {"particles.seed", "1"}}, 40, 1.01));
  runs.push_back(
      run("n4kb", true, {{"particles.count", "4000"}, {"particles.seed", "2"}}, 40, 1.03));
  runs.push_back(run("seed2", true, {{"particles.seed", "2"}}, 10.0, 1.0));
  const AccuracyStudy s = analyse_accuracy(std::move(runs), {"ref"}, 0.02);
  const KnobPoint& n500 = point(s, "wet", "sample_size", "N=500");
  const KnobPoint& n1000 = point(s, "wet", "sample_size", "N=1000");
  const KnobPoint& n4000 = point(s, "wet", "sample_size", "N=4000");
  EXPECT_EQ(n500.runs.size(), 2u);
  EXPECT_EQ(n1000.runs.size(), 2u); // the reference and its second seed
  EXPECT_TRUE(n4000.reference);
  EXPECT_FALSE(n1000.reference);
  EXPECT_NEAR(n500.errors[0], 0.04 / 1.02, 1e-12);
  EXPECT_NEAR(n1000.errors[0], 0.02 / 1.02, 1e-12);
  EXPECT_NEAR(n500.values[0].sd / n500.values[0].mean, std::sqrt(0.0032) / 0.98, 1e-12);
  EXPECT_NEAR(n4000.wall_seconds, 40.0, 1e-12);
  // Cheapest N within 2 % of N = 4000: N = 1000 (1.96 %); speed-up 40/10.
  const Recommendation& r = recommendation(s, "sample_size", "q_peak");
  EXPECT_EQ(r.value, "N=1000");
  EXPECT_NEAR(r.speedup, 4.0, 1e-12);
}

TEST(Accuracy, FloorIsTheWorstNullPerturbationAndUnresolvedQuantitiesAreLeftOut) {
  std::vector<AccuracyRun> runs = {
      run("ref", false, {}, 100.0),
      run("f1", false, {{"engine.timestep_safety", "0.2000002"}}, 100.0, 1.005),
      run("f2", false, {{"engine.timestep_safety", "0.2000004"}}, 100.0, 0.99),
      run("s05", false, {{"engine.timestep_safety", "0.5"}}, 40.0, 1.005),
      run("s08", false, {{"engine.timestep_safety", "0.8"}}, 25.0, 1.015),
  };
  runs[1].summary.eps1_peak = 0.025; // the floor moves ε1 at peak by 25 %
  runs[3].summary.eps1_peak = 0.03;
  runs[4].summary.eps1_peak = 0.03;
  const AccuracyStudy s = analyse_accuracy(std::move(runs), {"ref"}, 0.02);
  const KnobPoint& f = point(s, "dry", "floor", "perturbed");
  EXPECT_EQ(f.runs.size(), 3u);
  EXPECT_NEAR(f.errors[0], 0.01, 1e-12);
  EXPECT_NEAR(f.errors[1], 0.25, 1e-12);
  // ε1 at peak is left out of "all"; on q_peak, 0.5 (0.5 % + floor 1 % ≤ 2 %) qualifies and
  // 0.8 (1.5 %, within 2 % alone) does not once the floor is added.
  const Recommendation& r = recommendation(s, "timestep_safety", "all");
  EXPECT_EQ(r.value, "0.5");
  EXPECT_EQ(r.left_out, "eps1_peak");
  EXPECT_EQ(recommendation(s, "timestep_safety", "q_peak").value, "0.5");
  EXPECT_EQ(recommendation(s, "timestep_safety", "eps1_peak").value, ""); // floor 25 %

  // A floor beyond the tolerance on every quantity: nothing is recommended on "all"
  // (not the cheapest value by default).
  std::vector<AccuracyRun> noisy = {
      run("ref", false, {}, 100.0),
      run("f1", false, {{"engine.timestep_safety", "0.2000002"}}, 100.0, 1.05),
      run("s05", false, {{"engine.timestep_safety", "0.5"}}, 40.0, 1.0),
  };
  noisy[1].summary.eps1_peak = 0.03;
  const AccuracyStudy n = analyse_accuracy(std::move(noisy), {"ref"}, 0.02);
  EXPECT_EQ(recommendation(n, "timestep_safety", "all").value, "");
  EXPECT_EQ(recommendation(n, "timestep_safety", "all").left_out, "q_peak eps1_peak");
}

TEST(Accuracy, EnvelopesRecoverPhiAndCohesionPerSetting) {
  std::vector<AccuracyRun> runs;
  for (const char* c : {"10000", "5000", "20000"}) {
    const std::string id = std::string("ref") + c;
    runs.push_back(run(id, true, {{"loading.confinement", c}}, 10, 1.0, 29.0, 2000.0));
  }
  for (const char* c : {"10000", "5000", "20000"})
    runs.push_back(run(std::string("fast") + c, true,
                       {{"loading.confinement", c}, {"engine.timestep_safety", "0.3"}}, 5, 1.0,
                       30.0, 2500.0));
  const AccuracyStudy s = analyse_accuracy(std::move(runs), {"ref10000"}, 0.02);
  ASSERT_EQ(s.envelopes.size(), 2u);
  for (const AccuracyEnvelope& e : s.envelopes) {
    ASSERT_TRUE(e.fit) << e.settings << ": " << e.status;
    EXPECT_EQ(e.runs.size(), 3u);
    const bool ref = e.settings == "reference";
    EXPECT_NEAR(e.fit->phi_deg, ref ? 29.0 : 30.0, 1e-9);
    EXPECT_NEAR(e.fit->c, ref ? 2000.0 : 2500.0, 1e-6);
    EXPECT_NEAR(e.dphi_deg, ref ? 0.0 : 1.0, 1e-9);
    EXPECT_NEAR(e.dc, ref ? 0.0 : 500.0, 1e-6);
  }
}

TEST(Accuracy, RefusesMissingOrDoubledReferencesAndRepeatedRuns) {
  const auto study = [](std::vector<AccuracyRun> r, std::vector<std::string> refs) {
    return analyse_accuracy(std::move(r), refs, 0.02);
  };
  EXPECT_THROW(study({run("a", false, {}, 1)}, {"b"}), InputError);
  EXPECT_THROW(study({run("a", false, {}, 1), run("b", false, {}, 1)}, {"a", "b"}), InputError);
  EXPECT_THROW(study({run("a", false, {}, 1), run("w", true, {}, 1)}, {"a"}), InputError);
  EXPECT_THROW(study({run("a", false, {}, 1), run("a", false, {}, 1)}, {"a"}), InputError);
  EXPECT_THROW(analyse_accuracy({run("a", false, {}, 1)}, {"a"}, 0.0), InputError);
}

TEST(Accuracy, WritesTablesAndJsonLast) {
  std::vector<AccuracyRun> runs = {
      run("ref", false, {}, 100.0),
      run("s05", false, {{"engine.timestep_safety", "0.5"}}, 40, 1.01)};
  const AccuracyStudy s = analyse_accuracy(std::move(runs), {"ref"}, 0.02);
  const auto dir =
      std::filesystem::temp_directory_path() / ("pendular-accuracy-" + std::to_string(getpid()));
  write_accuracy(s, dir);
  for (const char* f : {"accuracy.csv", "knob_dry_timestep_safety.csv", "recommended.csv",
                        "accuracy.md", "accuracy.json"})
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  std::ifstream in(dir / "knob_dry_timestep_safety.csv");
  std::string header, row1;
  std::getline(in, header);
  std::getline(in, row1);
  EXPECT_EQ(header.rfind("state,knob,value,x,reference,runs,without_peak,wall_s,q_peak_Pa", 0), 0u);
  EXPECT_EQ(row1.rfind("dry,timestep_safety,0.2,0.2,1,1,0,100,", 0), 0u) << row1;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    EXPECT_NE(e.path().extension(), ".part");
  std::filesystem::remove_all(dir);
}

} // namespace
