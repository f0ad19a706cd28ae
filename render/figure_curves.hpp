#pragma once
// Curves of run series across runs: q–ε1, εv–ε1, Km–ε1, Sr–Δu along a suction path, ...

#include "chart_figure.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace pendular::render {

struct RunCurve {
  std::filesystem::path file; // run.h5
  std::string label;          // legend text; default: the run's directory name
};

// One series per (run, y column), over the rows of the stage `stage` picks in each run
// (stage_choice.hpp: "" the last loading stage, "all" every row, an index or a name).
// Throws InputError naming the file and the column or stage when one is missing.
ChartSpec curves_chart(const std::vector<RunCurve>& runs, const std::string& x,
                       const std::vector<std::string>& ys, const std::string& stage);

} // namespace pendular::render
