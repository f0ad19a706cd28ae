// Malformed run files through every command that reads them. Each case is a copy of a real
// run (real_runs.hpp) damaged in one way; pendular-post (summary, envelope, campaign,
// accuracy; swcc for the suction path) and pendular-render (curves; network when the root
// is damaged; when it is built) must refuse it with exit status 2 and a message naming the
// file, the dataset or attribute and what was expected, and write no output. Unchecked,
// these faults crash (a column read past its end, an array attribute read into a scalar:
// exit 139) or give wrong results with exit 0 (a 2-D q read flattened finds no peak, rows
// of a stage index naming no stage are dropped, a short /suction_path column is read past
// its end).
#include "postproc/run_summary.hpp"
#include "real_runs.hpp"
#include "runfile/h5file.hpp"
#include <functional>
#include <limits>

namespace {
using namespace pendular;
using namespace pendular::test;
namespace fs = std::filesystem;

using Edit = std::function<void(hid_t file)>;

// Replaces dataset `path` by the one `make` writes.
void replace(hid_t file, const std::string& path, const std::function<void()>& make) {
  ASSERT_GE(H5Ldelete(file, path.c_str(), H5P_DEFAULT), 0) << path;
  make();
}

std::vector<double> column(hid_t file, const std::string& name) {
  return h5::read_doubles(file, "/series/" + name);
}

// A fixed-length string dataset of `rows` entries (a column of text where numbers belong).
void write_strings(hid_t file, const std::string& path, std::size_t rows) {
  h5::Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), 4);
  const hsize_t dims = rows;
  h5::Handle space(H5Screate_simple(1, &dims, nullptr), H5Sclose);
  h5::Handle d(H5Dcreate2(file, path.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT,
                          H5P_DEFAULT),
               H5Dclose);
  const std::string text(4 * rows, 'x');
  ASSERT_GE(H5Dwrite(d.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, text.data()), 0);
}

// An int64 array attribute of 3 values where a scalar belongs.
void write_int_array_attr(hid_t obj, const std::string& name) {
  if (H5Aexists(obj, name.c_str()) > 0) H5Adelete(obj, name.c_str());
  const hsize_t dims = 3;
  h5::Handle space(H5Screate_simple(1, &dims, nullptr), H5Sclose);
  h5::Handle a(H5Acreate2(obj, name.c_str(), H5T_STD_I64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT),
               H5Aclose);
  const std::int64_t v[3] = {1, 1, 1};
  ASSERT_GE(H5Awrite(a.get(), H5T_NATIVE_INT64, v), 0);
}

struct Case {
  std::string name;
  Edit edit;
  std::vector<std::string> expect; // in the message, besides the file's path
  bool whole_file = false;         // the root is damaged: refused by readers of snapshots too
};

std::string triaxial_stage(hid_t file) {
  for (const std::string& s : h5::children(file, "/stages"))
    if (s.substr(3) == "triaxial") return s;
  return "";
}

std::vector<Case> cases() {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  return {
      {"short_eps1",
       [](hid_t f) {
         std::vector<double> v = column(f, "eps1");
         v.resize(10); // of some 600: reads far past its end
         replace(f, "/series/eps1",
                 [&] { h5::write_dataset(f, "/series/eps1", v.data(), {v.size()}); });
       },
       {"dataset /series/eps1 has", "rows", "one value per row"}},
      {"q_2d",
       [](hid_t f) {
         const std::vector<double> q = column(f, "q");
         std::vector<double> two(2 * q.size());
         for (std::size_t i = 0; i < q.size(); ++i) two[2 * i] = q[i], two[2 * i + 1] = 1e9 * i;
         replace(f, "/series/q", [&] {
           h5::write_dataset(f, "/series/q", two.data(), {q.size(), 2});
         });
       },
       {"dataset /series/q", "2 dimensions", "expected a 1-D column"}},
      {"nan_q",
       [=](hid_t f) {
         std::vector<double> q = column(f, "q");
         q[q.size() - 5] = nan;
         replace(f, "/series/q", [&] { h5::write_dataset(f, "/series/q", q.data(), {q.size()}); });
       },
       {"dataset /series/q", "row", "not finite", "completed run"}},
      {"string_q",
       [](hid_t f) {
         const std::size_t n = column(f, "q").size();
         replace(f, "/series/q", [&] { write_strings(f, "/series/q", n); });
       },
       {"dataset /series/q holds strings", "expected numbers"}},
      {"empty_series",
       [](hid_t f) {
         for (const std::string& c : h5::children(f, "/series"))
           replace(f, "/series/" + c,
                   [&] { h5::write_dataset(f, "/series/" + c, (const double*)nullptr, {0}); });
       },
       {"group /series holds 0 rows"}},
      {"no_series",
       [](hid_t f) { ASSERT_GE(H5Ldelete(f, "/series", H5P_DEFAULT), 0); },
       {"group /series is missing"}},
      {"stage_out_of_range",
       [](hid_t f) {
         std::vector<double> s = column(f, "stage");
         s.back() = 9;
         replace(f, "/series/stage",
                 [&] { h5::write_dataset(f, "/series/stage", s.data(), {s.size()}); });
       },
       {"dataset /series/stage", "stage 9", "no group /stages/09_"}},
      {"status_number",
       [](hid_t f) {
         h5::Handle root = h5::group(f, "/", false);
         h5::write_attr(root.get(), "status", std::int64_t(1));
       },
       {"attribute /@status", "expected a string"},
       true},
      {"format_version_array",
       [](hid_t f) {
         h5::Handle root = h5::group(f, "/", false);
         write_int_array_attr(root.get(), "format_version");
       },
       {"attribute /@format_version", "3 values", "expected one"},
       true},
      {"stage_without_wall_seconds",
       [](hid_t f) {
         const std::string g = "/stages/" + triaxial_stage(f);
         ASSERT_GE(H5Adelete_by_name(f, g.c_str(), "wall_seconds", H5P_DEFAULT), 0);
       },
       {"attribute /stages/", "_triaxial@wall_seconds is missing"}},
  };
}

fs::path damaged(const std::string& source, const Case& c) {
  const fs::path f = damaged_copy(RealRuns::dir / "malformed", source, c.name);
  h5::File file = h5::File::open_rw(f.string());
  c.edit(file.id());
  return f;
}

// Every reading command on `file`: status 2, the file and every `expect` named, no output.
// `whole_file`: pendular-render network too, which reads a snapshot, not the series.
void expect_every_command_refuses(const fs::path& file, const std::vector<std::string>& expect,
                                  bool whole_file) {
  const fs::path out = file.parent_path() / "out";
  const std::string f = sh_quote(file);
  std::vector<std::pair<std::string, fs::path>> commands = {
      {std::string(PENDULAR_POST) + " summary " + f, ""},
      {std::string(PENDULAR_POST) + " summary --sample " + f + " " +
           sh_quote(RealRuns::dir / "dry" / "run.h5"),
       ""},
      {std::string(PENDULAR_POST) + " envelope " + f + " " + f, ""},
      {std::string(PENDULAR_POST) + " campaign " + f + " --out " + sh_quote(out), out},
      {std::string(PENDULAR_POST) + " accuracy " + f + " --reference " + f + " --out " +
           sh_quote(out),
       out},
  };
#ifdef PENDULAR_RENDER
  const fs::path png = file.parent_path() / "q.png"; // render wants an existing directory
  commands.push_back(
      {std::string(PENDULAR_RENDER) + " curves " + f + " --x eps1 --y q --out " + sh_quote(png),
       png});
  if (whole_file)
    commands.push_back(
        {std::string(PENDULAR_RENDER) + " network " + f + " --out " + sh_quote(png), png});
#endif
  for (const auto& [command, output] : commands) {
    SCOPED_TRACE(command);
    const Result r = shell(command);
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find(file.string()), std::string::npos) << r.output;
    for (const std::string& e : expect) EXPECT_NE(r.output.find(e), std::string::npos) << r.output;
    if (!output.empty()) {
      EXPECT_FALSE(fs::exists(output)) << output;
    }
    EXPECT_EQ(r.output.find("Segmentation"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("sigma3_kPa"), std::string::npos) << "a table before the refusal";
  }
}

TEST_F(RealRuns, MalformedSeriesStagesAndAttributesAreRefusedByEveryCommand) {
  for (const Case& c : cases()) {
    SCOPED_TRACE(c.name);
    expect_every_command_refuses(damaged(run("dry"), c), c.expect, c.whole_file);
  }
}

// envelope prints nothing before a refusal: not the runs it excludes (no peak) when a
// later file is refused.
TEST_F(RealRuns, EnvelopePrintsNothingBeforeARefusal) {
  const Case hardening{"hardening",
                       [](hid_t f) {
                         std::vector<double> q = column(f, "q"); // rising to the end: no peak
                         for (std::size_t i = 0; i < q.size(); ++i) q[i] = double(i);
                         replace(f, "/series/q",
                                 [&] { h5::write_dataset(f, "/series/q", q.data(), {q.size()}); });
                       },
                       {}};
  const fs::path no_peak = damaged(run("dry"), hardening);
  const post::RunSummary alone = post::summarise_run(no_peak.string(), {});
  EXPECT_FALSE(alone.peak_found); // the case is real: envelope excludes this run
  const fs::path bad = damaged(run("dry"), cases().front());
  const Result r =
      shell(std::string(PENDULAR_POST) + " envelope " + sh_quote(no_peak) + " " + sh_quote(bad));
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_EQ(r.output.find("excluded"), std::string::npos) << r.output;
}

// Not HDF5 at all, and an HDF5 file cut in half (what a full disk or a killed copy leaves).
TEST_F(RealRuns, TruncatedAndNonHdf5FilesAreRefusedByEveryCommand) {
  const fs::path text = RealRuns::dir / "malformed" / "text" / "run.h5";
  fs::create_directories(text.parent_path());
  std::ofstream(text) << "not HDF5\n";
  expect_every_command_refuses(text, {"not an HDF5 file"}, true);
  const fs::path cut = damaged_copy(RealRuns::dir / "malformed", run("dry"), "truncated");
  fs::resize_file(cut, fs::file_size(cut) / 2);
  expect_every_command_refuses(cut, {"not an HDF5 file"}, true);
}

// swcc reads /suction_path, which has the same rules as /series: a short column is refused.
TEST_F(RealRuns, SwccRefusesAShortSuctionPathColumn) {
  const fs::path f = damaged_copy(RealRuns::dir / "malformed", run("wet"), "suction_path");
  {
    h5::File file = h5::File::open_rw(f.string());
    h5::Handle g = h5::group(file.id(), "/suction_path", true);
    const std::vector<double> five(5, 1.0), two(2, 1.0);
    for (const char* c : {"suction", "saturation", "menisci_per_particle", "menisci",
                          "mean_capillary_force", "fused_menisci", "step", "stage"})
      h5::write_dataset(g.get(), c, five.data(), {5});
    h5::write_dataset(g.get(), "porosity", two.data(), {2});
  }
  const fs::path csv = f.parent_path() / "swcc.csv";
  const Result r =
      shell(std::string(PENDULAR_POST) + " swcc " + sh_quote(f) + " --out " + sh_quote(csv));
  EXPECT_EQ(r.status, 2) << r.output;
  for (const std::string& e :
       {f.string(), std::string("dataset /suction_path/porosity has 2 rows")})
    EXPECT_NE(r.output.find(e), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(csv));
}

} // namespace
