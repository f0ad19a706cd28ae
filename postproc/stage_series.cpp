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
  for (const std::string& s : run.stages()) // "NN_name"
    if (s.size() > 3 && s.substr(3) == stage) index = std::stoi(s.substr(0, 2));
  if (index < 0) throw InputError("'" + run.path() + "' has no stage '" + stage + "'");
  const std::vector<double> stage_col = run.series("stage");
  StageSeries out;
  out.run_path = run.path();
  for (const std::string& name : run.series_columns()) {
    const std::vector<double> all = run.series(name);
    std::vector<double>& dst = out.columns[name];
    for (std::size_t i = 0; i < all.size() && i < stage_col.size(); ++i)
      if (stage_col[i] == index) dst.push_back(all[i]);
  }
  if (out.size() == 0)
    throw InputError("'" + run.path() + "' has no series rows for stage '" + stage + "'");
  return out;
}

} // namespace pendular::post
