#pragma once
// The soil-water characteristic curve of suction-path runs: one row per equilibrated
// suction level of /suction_path (docs/file-formats.md), with the run's hydraulic branch
// read from its stored scene. Paper: "Hydraulic properties" (Sr and K_m against Δu).
#include "postproc/tables.hpp"
#include <string>
#include <vector>

namespace pendular::post {

/// The CSV columns, in order (units in the names).
const std::vector<std::string>& swcc_columns();

/// Rows of one run: throws InputError naming the file when it has no suction path or
/// no [capillary] section.
std::vector<Record> swcc_rows(const std::string& run_path);

} // namespace pendular::post
