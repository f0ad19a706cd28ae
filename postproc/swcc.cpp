#include "postproc/swcc.hpp"
#include "postproc/errors.hpp"
#include "postproc/scene_text.hpp"
#include "runfile/run_reader.hpp"

namespace pendular::post {

const std::vector<std::string>& swcc_columns() {
  static const std::vector<std::string> c{
      "run",           "branch",  "level",   "suction_Pa",
      "Sr_percent",    "Km",      "menisci", "mean_capillary_force_N",
      "fused_menisci", "porosity"};
  return c;
}

std::vector<Record> swcc_rows(const std::string& run_path) {
  const runfile::RunReader run(run_path);
  const SceneText scene(run.scene(), "'" + run_path + "' attribute 'scene'");
  if (!scene.has_section("capillary"))
    throw InputError("'" + run_path +
                     "' is a dry run (no [capillary] section): a suction path "
                     "needs a wet run");
  if (!h5::exists(run.file(), "/suction_path"))
    throw InputError("'" + run_path +
                     "' has no /suction_path group: allowed: runs with a "
                     "suction_path stage");
  const runfile::Table path = run.suction_path(); // checked: equal lengths, 1-D, finite
  const auto& suction = path.at("suction");
  const auto &sr = path.at("saturation"), &km = path.at("menisci_per_particle"),
             &nm = path.at("menisci"), &force = path.at("mean_capillary_force"),
             &fused = path.at("fused_menisci"), &porosity = path.at("porosity");
  const std::string branch = scene.string("capillary.branch");
  std::vector<Record> rows;
  for (std::size_t i = 0; i < suction.size(); ++i)
    rows.push_back({{"run", run_path},
                    {"branch", branch},
                    {"level", i},
                    {"suction_Pa", suction[i]},
                    {"Sr_percent", sr[i]},
                    {"Km", km[i]},
                    {"menisci", nm[i]},
                    {"mean_capillary_force_N", force[i]},
                    {"fused_menisci", fused[i]},
                    {"porosity", porosity[i]}});
  return rows;
}

} // namespace pendular::post
