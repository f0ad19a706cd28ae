// `pendular-solve bridge ...`: single liquid-bridge questions from the command line.
//
//   pendular-solve bridge --radius-ratio R --suction-star U [--contact-angle-deg T]
//       (--separation-star S | --filling-angle-deg D | --rupture | --volume-star V
//       --separation-star S)
//       [--model exact|table|toroidal|willett-numeric|willett-analytic|rabinovich] [--json]
//   pendular-solve bridge --write-yade-tables DIR [--contact-angle-deg T] [--yade-...]
//
// Exit status: 0 on success (including "exists": false beyond rupture), 2 on invalid input
// with a message on stderr naming the option and its accepted range, 1 on a runtime failure.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace pendular::bridge {

struct BridgeCommandOptions {
  double radius_ratio = -1.0; ///< required unless writing YADE tables (sentinel: not given)
  double suction_star = -1.0;
  bool suction_given = false, radius_given = false;
  double contact_angle_deg = 0.0;
  double separation_star = 0.0;
  bool separation_given = false;
  double filling_angle_deg = 0.0;
  bool filling_given = false;
  bool rupture = false;
  double volume_star = 0.0;
  bool volume_given = false;
  std::string model = "exact";
  bool json = false;
  double tolerance = 1e-10;
  std::string table_file;  ///< model=table: read this HDF5 table instead of building one
  std::string profile_csv; ///< model=exact: write the meridian profile here
  // --write-yade-tables
  std::string yade_dir;
  std::vector<double> yade_radius_ratios{1.0, 1.1, 1.25, 1.5, 1.75, 2.0, 3.0, 4.0, 5.0, 10.0};
  int yade_suctions = 350, yade_separations = 80;
  double yade_min_filling_angle_deg = 0.7, yade_max_suction_star = 0.0;
  bool yade_legacy_columns = false;
};

/// Register the `bridge` subcommand on `app`; its callback runs it and sets `exit_code`.
void add_bridge_command(CLI::App& app, int& exit_code);

/// Run the command on parsed options (what the callback does), writing to out/err.
int run_bridge_command(const BridgeCommandOptions& o, std::ostream& out, std::ostream& err);

} // namespace pendular::bridge
