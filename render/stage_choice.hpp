#pragma once
// Which stage of a run's series a curve shows: `--stage` of `pendular-render curves`.

#include "runfile_reader.hpp"

#include <optional>
#include <string>

namespace pendular::render {

// The stage name the default looks for: the compression the paper's curves are drawn over.
inline constexpr const char* kLoadingStageName = "triaxial";

// The stage index whose rows to keep, or nullopt for every row. `request`:
//   ""          the last loading stage: the last stage named `triaxial` that has series
//               rows; without one, the last stage that has series rows;
//   "all"       the whole series;
//   "N"         stage index N (one or two digits);
//   "NN_name"   the stage whose /stages group is named so;
//   "name"      the last stage with that name (a run may repeat a stage kind).
// Throws InputError, naming the run, the request and the stages the run has, when the run
// has no such stage or the stage has no row in /series.
std::optional<int> choose_stage(const Series& series, const std::string& request);

} // namespace pendular::render
