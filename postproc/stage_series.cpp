#include "postproc/stage_series.hpp"
#include "postproc/errors.hpp"

namespace pendular::post {

const std::vector<double>& StageSeries::at(const std::string& name) const {
  const auto it = columns.find(name);
  if (it == columns.end())
    throw InputError("'" + run_path + "' has no series column '" + name + "'");
  return it->second;
}

StageSeries read_stage(const runfile::RunReader& run, const std::string& stage) {
  int index = -1;
  for (const runfile::StageRecord& s : run.stage_records()) // in index order: the last wins
    if (s.name == stage) index = s.index;
  if (index < 0) throw InputError("'" + run.path() + "' has no stage '" + stage + "'");
  // Checked: equal lengths, 1-D, finite where the run's status says so, stage indices.
  const runfile::Table t = run.series_table();
  const std::vector<double>& stage_col = t.at("stage");
  StageSeries out;
  out.run_path = run.path();
  for (const auto& [name, all] : t.columns) {
    std::vector<double>& dst = out.columns[name];
    for (std::size_t i = 0; i < t.rows; ++i)
      if (stage_col[i] == index) dst.push_back(all[i]);
  }
  if (out.size() == 0)
    throw InputError("'" + run.path() + "' has no series rows for stage '" + stage + "'");
  return out;
}

} // namespace pendular::post
