// Campaign layer (postproc/campaign.hpp, scene_text.hpp, tables.hpp) on synthetic run
// summaries: grouping by (state, suction, branch), per-group envelopes and their
// refusals, the fixed-Φ cohesion with the dry Φ, the drying/wetting comparison, the
// written tables (names, columns, atomic writes), the stored-scene reader and JSON text.
#include "postproc/campaign.hpp"
#include "postproc/errors.hpp"
#include "postproc/scene_text.hpp"
#include "postproc/tables.hpp"
#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <numbers>
#include <sstream>
#include <unistd.h>

namespace {
using namespace pendular::post;
namespace fs = std::filesystem;

constexpr double deg = std::numbers::pi / 180.0;

// A run whose peak state lies on τ = σ·tanΦ + c at confinement σ3 (the closed form
// σ1 = σ3(1 + sinΦ)/(1 − sinΦ) + 2c·cosΦ/(1 − sinΦ)).
RunSummary run(const std::string& path, GroupKey key, double sigma3, double phi, double c,
               double sr = 0, double km = 0, double fcap = 0) {
  RunSummary r;
  r.path = path;
  r.status = "completed";
  r.key = key;
  r.confinement = sigma3;
  r.rows = 100;
  r.eps1_end = 0.2;
  r.peak_found = true;
  r.peak_row = 30;
  const double sp = std::sin(phi * deg), cp = std::cos(phi * deg);
  r.sigma3_peak = sigma3;
  r.sigma1_peak = sigma3 * (1 + sp) / (1 - sp) + 2 * c * cp / (1 - sp);
  r.q_peak = r.sigma1_peak - r.sigma3_peak;
  r.p_peak = (r.sigma1_peak + 2 * r.sigma3_peak) / 3;
  r.eps1_peak = 0.05;
  r.sr_start = key.state == "wet" ? sr : NAN;
  r.sr_peak = r.sr_start;
  r.km_start = key.state == "wet" ? km + 1 : NAN;
  r.km_peak = key.state == "wet" ? km : NAN;
  r.fcap_peak = key.state == "wet" ? fcap : NAN;
  return r;
}

GroupKey dry() {
  return {};
}
GroupKey wet(double suction, const std::string& branch) {
  return {"wet", suction, branch};
}

const GroupResult& group(const Campaign& c, const std::string& label) {
  for (const GroupResult& g : c.groups)
    if (g.key.label() == label) return g;
  throw std::runtime_error("no group " + label);
}

// The dry Φ = 25°, c = 0 at three confinements; drying and wetting groups at 20 kPa with
// the same Φ and c = 6.5 and 5 kPa; a single wetting run at 50 kPa; a wetting group at 5
// kPa of two runs. A run without a peak in the dry group.
std::vector<RunSummary> campaign_runs() {
  std::vector<RunSummary> r;
  for (double s3 : {5e3, 10e3, 20e3})
    r.push_back(run("dry-" + std::to_string(int(s3)), dry(), s3, 25, 0));
  RunSummary hardening = run("dry-hardening", dry(), 40e3, 25, 0);
  hardening.peak_found = false;
  hardening.q_peak = hardening.sigma1_peak = hardening.sigma3_peak = NAN;
  r.push_back(hardening);
  for (double s3 : {5e3, 10e3, 20e3}) {
    r.push_back(run("dry20-" + std::to_string(int(s3)), wet(20e3, "drying"), s3, 25, 6.5e3, 8.0,
                    7.4, 3e-5));
    r.push_back(
        run("wet20-" + std::to_string(int(s3)), wet(20e3, "wetting"), s3, 25, 5e3, 4.0, 5.5, 2e-5));
  }
  r.push_back(run("wet50", wet(50e3, "wetting"), 10e3, 25, 3e3, 1.0, 3.0, 4e-5));
  r.push_back(run("wet5-a", wet(5e3, "wetting"), 5e3, 25, 4e3, 10.0, 6.0, 1e-5));
  r.push_back(run("wet5-b", wet(5e3, "wetting"), 20e3, 25, 4e3, 12.0, 6.2, 1.2e-5));
  return r;
}

TEST(Campaign, GroupsByStateSuctionAndBranch) {
  const Campaign c = analyse_campaign(campaign_runs(), {});
  ASSERT_EQ(c.groups.size(), 5u);
  // dry first, then by branch, then by suction
  EXPECT_EQ(c.groups[0].key.label(), "dry");
  EXPECT_EQ(c.groups[1].key.label(), "drying 20 kPa");
  EXPECT_EQ(c.groups[2].key.label(), "wetting 5 kPa");
  EXPECT_EQ(c.groups[3].key.label(), "wetting 20 kPa");
  EXPECT_EQ(c.groups[4].key.label(), "wetting 50 kPa");
  EXPECT_EQ(group(c, "dry").runs.size(), 4u);
  EXPECT_EQ(group(c, "dry").peak_runs.size(), 3u); // the hardening run is left out
  ASSERT_FALSE(c.warnings.empty());
  EXPECT_NE(c.warnings[0].find("dry-hardening"), std::string::npos) << c.warnings[0];
  EXPECT_NE(c.warnings[0].find("no peak"), std::string::npos) << c.warnings[0];
}

TEST(Campaign, EnvelopesPerGroupAndFixedPhiCohesion) {
  const Campaign c = analyse_campaign(campaign_runs(), {});
  const GroupResult& d = group(c, "dry");
  ASSERT_TRUE(d.fit);
  EXPECT_EQ(d.fit_status, "least_squares");
  EXPECT_NEAR(d.fit->phi_deg, 25, 1e-10);
  EXPECT_NEAR(d.fit->c, 0, 1e-8);
  EXPECT_NEAR(c.dry_phi_deg, 25, 1e-10);
  EXPECT_EQ(c.dry_phi_source, "dry group fit");
  const GroupResult& w20 = group(c, "wetting 20 kPa");
  ASSERT_TRUE(w20.fit && w20.fixed);
  EXPECT_NEAR(w20.fit->c, 5e3, 1e-7);
  EXPECT_NEAR(w20.fixed->c, 5e3, 1e-7);
  EXPECT_NEAR(w20.sr_start.mean, 4.0, 1e-12);
  EXPECT_NEAR(w20.km_peak.mean, 5.5, 1e-12);
  EXPECT_TRUE(!d.fixed); // the dry group itself gets no fixed-Φ fit
  // Two runs: an exact line, no uncertainty, said so.
  const GroupResult& w5 = group(c, "wetting 5 kPa");
  EXPECT_EQ(w5.fit_status, "exact_two_points");
  EXPECT_NE(w5.message.find("no standard error"), std::string::npos) << w5.message;
  EXPECT_NEAR(w5.sr_start.mean, 11.0, 1e-12);
  EXPECT_NEAR(w5.sr_start.sd, std::sqrt(2.0), 1e-12);
  // One run: envelope refused with a clear message, the fixed-Φ c still given (exact).
  const GroupResult& w50 = group(c, "wetting 50 kPa");
  EXPECT_EQ(w50.fit_status, "refused");
  EXPECT_FALSE(w50.fit);
  EXPECT_NE(w50.message.find("1 peak state(s)"), std::string::npos) << w50.message;
  EXPECT_NE(w50.message.find("at least 2"), std::string::npos) << w50.message;
  ASSERT_TRUE(w50.fixed);
  EXPECT_FALSE(w50.fixed->has_uncertainty);
  EXPECT_NEAR(w50.fixed->c, 3e3, 1e-7);
}

TEST(Campaign, DryingWettingComparison) {
  const Campaign c = analyse_campaign(campaign_runs(), {});
  ASSERT_EQ(c.comparisons.size(), 1u); // only 20 kPa has both branches
  EXPECT_EQ(c.comparisons[0].suction, 20e3);
  EXPECT_EQ(c.groups[c.comparisons[0].drying].key.branch, "drying");
  EXPECT_EQ(c.groups[c.comparisons[0].wetting].key.branch, "wetting");
}

TEST(Campaign, DryPhiOptionAndNoDryGroup) {
  std::vector<RunSummary> wet_only;
  for (RunSummary& r : campaign_runs())
    if (r.key.state == "wet") wet_only.push_back(r);
  const Campaign none = analyse_campaign(wet_only, {});
  EXPECT_TRUE(std::isnan(none.dry_phi_deg));
  EXPECT_NE(none.dry_phi_source.find("no dry group"), std::string::npos);
  EXPECT_FALSE(group(none, "wetting 20 kPa").fixed);
  CampaignOptions o;
  o.dry_phi_deg = 25.0;
  const Campaign given = analyse_campaign(wet_only, o);
  EXPECT_EQ(given.dry_phi_source, "option --dry-phi");
  ASSERT_TRUE(group(given, "drying 20 kPa").fixed);
  EXPECT_NEAR(group(given, "drying 20 kPa").fixed->c, 6.5e3, 1e-7);
}

TEST(Campaign, RefusesNoRunsAndDuplicates) {
  EXPECT_THROW(analyse_campaign({}, {}), InputError);
  std::vector<RunSummary> r = campaign_runs();
  r.push_back(r.front());
  try {
    analyse_campaign(r, {});
    FAIL() << "duplicate accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'dry-5000' is given twice"), std::string::npos)
        << e.what();
  }
}

// A group where no run has a peak: refused, not fitted to last values.
TEST(Campaign, GroupWithoutPeaksIsRefused) {
  std::vector<RunSummary> r = campaign_runs();
  for (RunSummary& x : r)
    if (x.key.label() == "wetting 50 kPa") x.peak_found = false;
  const Campaign c = analyse_campaign(r, {});
  const GroupResult& g = group(c, "wetting 50 kPa");
  EXPECT_EQ(g.fit_status, "refused");
  EXPECT_NE(g.message.find("0 peak state(s)"), std::string::npos) << g.message;
  EXPECT_FALSE(g.fixed);
}

// --- Written tables.

std::vector<std::vector<std::string>> read_csv(const fs::path& f) {
  std::ifstream in(f);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::string cell;
    bool quoted = false;
    for (char ch : line) {
      if (ch == '"')
        quoted = !quoted;
      else if (ch == ',' && !quoted)
        cells.push_back(cell), cell.clear();
      else
        cell += ch;
    }
    cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}
std::size_t column(const std::vector<std::string>& header, const std::string& name) {
  const auto it = std::find(header.begin(), header.end(), name);
  if (it == header.end()) throw std::runtime_error("no column " + name);
  return std::size_t(it - header.begin());
}

fs::path temp_dir(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("pendular-post-" + name + "-" + std::to_string(getpid()));
  fs::remove_all(d);
  return d;
}

TEST(CampaignTables, FilesColumnsAndValues) {
  const fs::path dir = temp_dir("tables");
  write_campaign(analyse_campaign(campaign_runs(), {}), dir);
  for (const std::string& f : campaign_files()) {
    EXPECT_TRUE(fs::exists(dir / f)) << f;
    EXPECT_FALSE(fs::exists(dir / (f + ".part"))) << f;
  }
  const auto peaks = read_csv(dir / "peaks.csv");
  ASSERT_EQ(peaks.size(), 1u + 13u);
  const auto& h = peaks[0];
  for (const char* name : {"run",
                           "label",
                           "state",
                           "branch",
                           "suction_Pa",
                           "confinement_Pa",
                           "peak_found",
                           "q_peak_Pa",
                           "eps1_peak",
                           "eps_v_peak",
                           "sigma1_Pa",
                           "sigma3_Pa",
                           "p_peak_Pa",
                           "dilatancy_peak",
                           "q_residual_Pa",
                           "Sr_start_percent",
                           "Sr_peak_percent",
                           "Km_start",
                           "Km_peak",
                           "mean_Fcap_peak_N"})
    EXPECT_NO_THROW(column(h, name)) << name;
  // The hardening run: flagged, its peak cells empty (not its last value).
  const auto& hard = peaks[4];
  EXPECT_EQ(hard[column(h, "run")], "dry-hardening");
  EXPECT_EQ(hard[column(h, "peak_found")], "0");
  EXPECT_EQ(hard[column(h, "q_peak_Pa")], "");
  EXPECT_EQ(hard[column(h, "sigma1_Pa")], "");

  const auto env = read_csv(dir / "envelopes.csv");
  ASSERT_EQ(env.size(), 1u + 5u);
  const auto& eh = env[0];
  EXPECT_EQ(env[1][column(eh, "label")], "dry");
  EXPECT_NEAR(std::stod(env[1][column(eh, "phi_deg")]), 25, 1e-8);
  EXPECT_EQ(env[2][column(eh, "fit")], "least_squares");
  // The two-point group: no standard errors (empty, never 0).
  EXPECT_EQ(env[3][column(eh, "label")], "wetting 5 kPa");
  EXPECT_EQ(env[3][column(eh, "fit")], "exact_two_points");
  EXPECT_EQ(env[3][column(eh, "phi_se_deg")], "");
  EXPECT_EQ(env[3][column(eh, "c_se_Pa")], "");
  EXPECT_EQ(env[5][column(eh, "fit")], "refused");
  EXPECT_EQ(env[5][column(eh, "c_Pa")], "");
  EXPECT_NEAR(std::stod(env[5][column(eh, "c_fixed_phi_Pa")]), 3e3, 1e-5);

  // c against Sr: the dry group at Sr = 0 first, then per branch in increasing Sr.
  const auto csr = read_csv(dir / "cohesion_vs_Sr.csv");
  ASSERT_EQ(csr.size(), 1u + 5u);
  const std::size_t sr = column(csr[0], "Sr_percent"), br = column(csr[0], "branch");
  EXPECT_EQ(csr[1][br], "none");
  EXPECT_EQ(csr[1][sr], "0");
  EXPECT_EQ(csr[2][br], "drying");
  EXPECT_EQ(csr[3][br], "wetting");
  EXPECT_LT(std::stod(csr[3][sr]), std::stod(csr[4][sr]));
  EXPECT_LT(std::stod(csr[4][sr]), std::stod(csr[5][sr]));
  EXPECT_EQ(read_csv(dir / "Km_peak_vs_Sr.csv").size(), 1u + 4u);
  EXPECT_EQ(read_csv(dir / "Fcap_peak_vs_Sr.csv").size(), 1u + 4u);
  EXPECT_EQ(read_csv(dir / "envelope_points.csv").size(), 1u + 3u + 3u + 3u + 2u + 1u);

  // Drying/wetting: c ratio 6.5/5 = 1.3 and Km ratio 7.4/5.5 (the paper's numbers).
  const auto dw = read_csv(dir / "drying_wetting.csv");
  ASSERT_EQ(dw.size(), 2u);
  EXPECT_NEAR(std::stod(dw[1][column(dw[0], "c_ratio")]), 1.3, 1e-9);
  EXPECT_NEAR(std::stod(dw[1][column(dw[0], "c_fixed_phi_ratio")]), 1.3, 1e-9);
  EXPECT_NEAR(std::stod(dw[1][column(dw[0], "Km_peak_ratio")]), 7.4 / 5.5, 1e-9);

  std::ifstream j(dir / "campaign.json");
  std::stringstream js;
  js << j.rdbuf();
  const std::string json = js.str();
  for (const char* key : {"\"settings\"", "\"peaks\"", "\"envelopes\"", "\"drying_wetting\"",
                          "\"paper_reference\"", "\"warnings\"", "\"phi_se_deg\": null"})
    EXPECT_NE(json.find(key), std::string::npos) << key;
  EXPECT_EQ(std::count(json.begin(), json.end(), '{'), std::count(json.begin(), json.end(), '}'));
  EXPECT_EQ(std::count(json.begin(), json.end(), '['), std::count(json.begin(), json.end(), ']'));
  EXPECT_EQ(json.find("nan"), std::string::npos);
  fs::remove_all(dir);
}

// A dry campaign still writes every table; the wet ones have a header and no rows.
TEST(CampaignTables, DryCampaignWritesEmptyWetTables) {
  const fs::path dir = temp_dir("dry");
  std::vector<RunSummary> r;
  for (double s3 : {5e3, 10e3, 20e3})
    r.push_back(run("d" + std::to_string(int(s3)), dry(), s3, 28, 0));
  write_campaign(analyse_campaign(r, {}), dir);
  const auto km = read_csv(dir / "Km_peak_vs_Sr.csv");
  ASSERT_EQ(km.size(), 1u);
  EXPECT_EQ(km[0][column(km[0], "Km_peak")], "Km_peak");
  EXPECT_EQ(read_csv(dir / "drying_wetting.csv").size(), 1u);
  fs::remove_all(dir);
}

TEST(Tables, CsvQuotingAndJsonEscaping) {
  const Record r = {{"run", "a,b \"c\""}, {"x_Pa", 1.5}, {"n", 3}, {"ok", true}, {"y", NAN}};
  EXPECT_EQ(csv_text(names(r), {r}), "run,x_Pa,n,ok,y\n\"a,b \"\"c\"\"\",1.5,3,1,\n");
  EXPECT_EQ(json_string("a\"b\\c\nd\x01"), "\"a\\\"b\\\\c\\nd\\u0001\"");
  EXPECT_EQ(json_number(NAN), "null");
  EXPECT_EQ(json_number(INFINITY), "null");
  EXPECT_EQ(json_number(0.1), "0.10000000000000001");
  EXPECT_THROW(csv_text({"other"}, {r}), std::logic_error);
}

TEST(SceneText, ReadsTheEffectiveScene) {
  const SceneText s("# effective scene (a.toml # b)\nstages = [\"generate\", \"wet\"]  # c\n\n"
                    "[loading]\nconfinement = 10000\n[capillary]\nbranch = \"dry#ing\"\n"
                    "suction = 2.5e4\npath = []\n",
                    "test");
  EXPECT_EQ(s.string_list("stages"), (std::vector<std::string>{"generate", "wet"}));
  EXPECT_EQ(s.number("loading.confinement"), 1e4);
  EXPECT_EQ(s.number("capillary.suction"), 2.5e4);
  EXPECT_EQ(s.string("capillary.branch"), "dry#ing");
  EXPECT_TRUE(s.string_list("capillary.path").empty());
  EXPECT_TRUE(s.has_section("capillary"));
  EXPECT_FALSE(s.has_section("particles"));
}

TEST(SceneText, RefusesByKey) {
  const SceneText s("[loading]\nconfinement = ten\nname = \"x\"\n", "'r.h5' attribute 'scene'");
  const auto message = [&](auto f) {
    try {
      f();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(message([&] { s.number("loading.confinement"); }),
            "'r.h5' attribute 'scene': key 'loading.confinement' = 'ten' is not a number");
  EXPECT_EQ(message([&] { s.number("loading.strain_rate"); }),
            "'r.h5' attribute 'scene': key 'loading.strain_rate' is missing");
  EXPECT_NE(message([&] { s.string_list("loading.name"); }).find("not a one-line array"),
            std::string::npos);
  EXPECT_NE(message([] { SceneText("[loading\n", "x"); }).find("malformed section header"),
            std::string::npos);
  EXPECT_NE(message([] { SceneText("what\n", "x"); }).find("expected 'key = value'"),
            std::string::npos);
}

} // namespace
