// Post-processing of real run files: the solver (PENDULAR_SOLVE) runs a dry and a wet
// triaxial on 80 spheres at fast rates (a few seconds each), and the reduction is checked
// against the raw series, then pendular-post (PENDULAR_POST) is run on them and on
// damaged copies: an unknown format_version, a missing dataset, an unfinished run and a
// file that is not HDF5 are each refused with exit status 2 and a message naming them.
#include "postproc/errors.hpp"
#include "postproc/peak.hpp"
#include "postproc/run_summary.hpp"
#include "real_runs.hpp"
#include "runfile/h5file.hpp"
#include "runfile/run_reader.hpp"
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <gtest/gtest.h>
#include <sstream>
#include <unistd.h>

namespace {
using namespace pendular;
using namespace pendular::test;
namespace fs = std::filesystem;

// The dry run's peak state against its raw series: the smoothed maximum of q, and the
// identities the smoothing must keep (it is linear): q = σ1 − (σ2 + σ3)/2 and
// p = (σ1 + σ2 + σ3)/3 at any row, so at the peak q_peak = σ1 − σ3 and p = (σ1 + 2σ3)/3
// with σ3 the lateral mean, to rounding.
TEST_F(RealRuns, DryRunPeakStateFromTheRawSeries) {
  const post::RunSummary s = post::summarise_run(run("dry"), {});
  EXPECT_EQ(s.status, "completed");
  EXPECT_EQ(s.key.state, "dry");
  EXPECT_EQ(s.key.branch, "none");
  EXPECT_EQ(s.confinement, 10e3);
  const std::vector<double> q = triaxial(run("dry"), "q"), eps1 = triaxial(run("dry"), "eps1");
  EXPECT_EQ(s.rows, q.size());
  EXPECT_NEAR(s.eps1_end, 0.15, 0.01);
  ASSERT_TRUE(s.peak_found) << "tiny dry sample hardening to the end";
  const std::vector<double> smooth = post::centred_moving_average(q, 9);
  const auto top = std::max_element(smooth.begin(), smooth.end());
  EXPECT_EQ(s.peak_row, std::size_t(top - smooth.begin()));
  EXPECT_EQ(s.q_peak, *top);
  EXPECT_NEAR(s.q_peak, s.sigma1_peak - s.sigma3_peak, 1e-9 * s.sigma1_peak);
  EXPECT_NEAR(s.p_peak, (s.sigma1_peak + 2 * s.sigma3_peak) / 3, 1e-9 * s.sigma1_peak);
  EXPECT_NEAR(s.sigma3_peak, 10e3, 0.1 * 10e3); // the servo holds the confinement
  EXPECT_GT(s.q_peak, 0);
  EXPECT_GT(s.eps1_peak, 0);
  EXPECT_LT(s.eps1_peak, s.eps1_end);
  EXPECT_TRUE(std::isfinite(s.dilatancy_peak));
  EXPECT_GE(s.residual_rows, 1u);
  EXPECT_TRUE(std::isnan(s.sr_start) && std::isnan(s.km_peak) && std::isnan(s.fcap_peak));
  // residual q: the mean of q over the last 20 % of ε1
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < q.size(); ++i)
    if (eps1[i] >= eps1.front() + 0.8 * (eps1.back() - eps1.front())) sum += q[i], ++n;
  EXPECT_EQ(s.residual_rows, n);
  EXPECT_NEAR(s.q_residual, sum / double(n), 1e-9 * s.q_peak);
}

TEST_F(RealRuns, WetRunKeyAndCapillaryQuantities) {
  const post::RunSummary s = post::summarise_run(run("wet"), {});
  EXPECT_EQ(s.key.state, "wet");
  EXPECT_EQ(s.key.suction, 20e3);
  EXPECT_EQ(s.key.branch, "drying");
  EXPECT_EQ(s.key.label(), "drying 20 kPa");
  const std::vector<double> sr = triaxial(run("wet"), "saturation");
  const std::vector<double> km = triaxial(run("wet"), "menisci_per_particle");
  EXPECT_EQ(s.sr_start, sr.front());
  EXPECT_EQ(s.km_start, km.front());
  EXPECT_GT(s.sr_start, 0);
  EXPECT_GT(s.km_start, 0);
  if (s.peak_found) {
    EXPECT_EQ(s.sr_peak, post::centred_moving_average(sr, 9)[s.peak_row]);
    EXPECT_GT(s.fcap_peak, 0);
    EXPECT_GT(s.km_peak, 0);
  } else {
    EXPECT_TRUE(std::isnan(s.km_peak));
  }
}

TEST_F(RealRuns, CampaignCommandWritesTheTables) {
  const fs::path out = dir / "tables";
  const Result r = shell(std::string(PENDULAR_POST) + " campaign " + sh_quote(run("dry")) + " " +
                         sh_quote(run("wet")) + " --out " + sh_quote(out));
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* f :
       {"peaks.csv", "envelopes.csv", "envelope_points.csv", "cohesion_vs_Sr.csv",
        "Km_peak_vs_Sr.csv", "Fcap_peak_vs_Sr.csv", "drying_wetting.csv", "campaign.json"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  std::ifstream in(out / "peaks.csv");
  std::string header, dry_row, wet_row, extra;
  std::getline(in, header), std::getline(in, dry_row), std::getline(in, wet_row);
  EXPECT_FALSE(std::getline(in, extra));
  EXPECT_EQ(header.rfind("run,label,state,branch,suction_Pa,confinement_Pa,", 0), 0u) << header;
  EXPECT_NE(dry_row.find(",dry,dry,none,0,10000,"), std::string::npos) << dry_row;
  EXPECT_NE(wet_row.find(",drying 20 kPa,wet,drying,20000,10000,"), std::string::npos) << wet_row;
  // One run per group: both envelopes refused, said on stderr, the tables still written.
  EXPECT_NE(r.output.find("envelope refused"), std::string::npos) << r.output;
}

// A damaged copy of the dry run, refused with exit status 2 and a message naming `expect`.
void expect_refused(const std::string& file, const std::vector<std::string>& expect) {
  const Result r = shell(std::string(PENDULAR_POST) + " campaign " + sh_quote(file) + " --out " +
                         sh_quote(fs::path(file).parent_path() / "out"));
  EXPECT_EQ(r.status, 2) << r.output;
  for (const std::string& e : expect) EXPECT_NE(r.output.find(e), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(fs::path(file).parent_path() / "out" / "campaign.json"));
}

TEST_F(RealRuns, UnknownFormatVersionIsRefused) {
  const fs::path f = damaged_copy(dir, run("dry"), "version");
  {
    h5::File file = h5::File::open_rw(f.string());
    h5::Handle root = h5::group(file.id(), "/", false);
    h5::write_attr(root.get(), "format_version", std::int64_t(99));
  }
  EXPECT_THROW(post::summarise_run(f.string(), {}), runfile::FormatVersionError);
  expect_refused(f.string(), {f.string(), "format_version 99", "format_version 1 only"});
}

TEST_F(RealRuns, MissingDatasetIsRefused) {
  const fs::path f = damaged_copy(dir, run("dry"), "dataset");
  {
    h5::File file = h5::File::open_rw(f.string());
    ASSERT_GE(H5Ldelete(file.id(), "/series/eps_v", H5P_DEFAULT), 0);
  }
  EXPECT_THROW(post::summarise_run(f.string(), {}), post::InputError);
  expect_refused(f.string(), {f.string(), "no series column 'eps_v'"});
}

TEST_F(RealRuns, UnfinishedRunAndNonRunFilesAreRefused) {
  const fs::path f = damaged_copy(dir, run("dry"), "running");
  {
    h5::File file = h5::File::open_rw(f.string());
    h5::Handle root = h5::group(file.id(), "/", false);
    h5::write_attr(root.get(), "status", "running");
  }
  expect_refused(f.string(), {f.string(), "'status' is 'running'"});
  const fs::path text = dir / "text" / "run.h5";
  fs::create_directories(text.parent_path());
  std::ofstream(text) << "not HDF5\n";
  expect_refused(text.string(), {text.string(), "not an HDF5 file"});
  // A run without a triaxial stage (its stage group removed from a copy).
  const fs::path g = damaged_copy(dir, run("dry"), "stage");
  {
    h5::File file = h5::File::open_rw(g.string());
    std::string triaxial;
    for (const std::string& s : h5::children(file.id(), "/stages"))
      if (s.substr(3) == "triaxial") triaxial = s;
    ASSERT_GE(H5Ldelete(file.id(), ("/stages/" + triaxial).c_str(), H5P_DEFAULT), 0);
  }
  expect_refused(g.string(), {g.string(), "no stage 'triaxial'"});
  // A file that does not exist (refused by the command line parser).
  const Result none = shell(std::string(PENDULAR_POST) + " campaign /nonexistent/run.h5 --out " +
                            sh_quote(dir / "none"));
  EXPECT_EQ(none.status, 2) << none.output;
}

// The group key from the stored scene: a [capillary] section alone does not make a run
// wet (no wet stage, no suction during the triaxial: dry), and a run continued from a wet
// state (only a triaxial stage, but a non-zero suction column) is wet.
TEST_F(RealRuns, GroupKeyFromTheStoredScene) {
  const auto with_scene = [&](const std::string& source, const std::string& name,
                              const std::function<std::string(std::string)>& edit) {
    const fs::path f = damaged_copy(dir, source, name);
    h5::File file = h5::File::open_rw(f.string());
    h5::Handle root = h5::group(file.id(), "/", false);
    h5::write_attr(root.get(), "scene", edit(h5::read_attr_string(root.get(), "scene")));
    return f.string();
  };
  const std::string dry_with_section = with_scene(run("dry"), "section", [](std::string s) {
    return s + "\n[capillary]\nsuction = 20000\nbranch = \"wetting\"\n";
  });
  EXPECT_EQ(post::summarise_run(dry_with_section, {}).key.label(), "dry");
  const std::string continued = with_scene(run("wet"), "continued", [](std::string s) {
    const auto b = s.find("stages = ["), e = s.find(']', b);
    return s.replace(b, e - b + 1, "stages = [\"triaxial\"]");
  });
  EXPECT_EQ(post::summarise_run(continued, {}).key.label(), "drying 20 kPa");
  const std::string garbled = with_scene(run("dry"), "garbled", [](std::string s) {
    const auto b = s.find("confinement = ");
    return s.replace(b, 14, "confinement = x");
  });
  expect_refused(garbled, {garbled, "attribute 'scene'", "loading.confinement", "not a number"});
}

// The envelope subcommand refuses runs of different groups and a single peak state.
TEST_F(RealRuns, EnvelopeCommandRefusals) {
  const Result mixed = shell(std::string(PENDULAR_POST) + " envelope " + sh_quote(run("dry")) +
                             " " + sh_quote(run("wet")));
  EXPECT_EQ(mixed.status, 2) << mixed.output;
  EXPECT_NE(mixed.output.find("'drying 20 kPa'"), std::string::npos) << mixed.output;
  const Result one = shell(std::string(PENDULAR_POST) + " envelope " + sh_quote(run("dry")));
  EXPECT_EQ(one.status, 2) << one.output;
  EXPECT_NE(one.output.find("1 peak state(s) given; an envelope (Phi and c) needs at least 2"),
            std::string::npos)
      << one.output;
}

} // namespace
