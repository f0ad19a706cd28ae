// CSV tables and the axis-label table: what post-processing writes is read as intended, bad
// tables are refused naming the problem, and unit suffixes become the displayed units.
#include "csv_table.hpp"
#include "errors.hpp"
#include "quantity_labels.hpp"
#include "runfile_fixture.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

using namespace pendular::render;
using namespace pendular::render::test;

namespace {

std::filesystem::path write_text(const std::string& name, const std::string& text) {
  const auto file = fresh_directory("csv-" + name) / (name + ".csv");
  std::ofstream(file) << text;
  return file;
}

std::string message_of(const std::filesystem::path& file) {
  try {
    read_csv(file);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

} // namespace

// Comments and blank lines skipped, quotes removed, text and numbers in one table, empty
// cells as NaN (a missing peak, say).
TEST(CsvTable, ReadsMixedColumns) {
  const auto f = write_text("mixed", "# swcc\nsuction_Pa,Sr_percent,branch\n1000,20.5,drying\n\n"
                                     "2000,,\"wetting\"\n");
  const Table t = read_csv(f);
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_DOUBLE_EQ(t.numbers("suction_Pa")[1], 2000);
  EXPECT_TRUE(std::isnan(t.numbers("Sr_percent")[1]));
  EXPECT_EQ(t.text("branch")[1], "wetting");
}

TEST(CsvTable, HeaderOnlyIsEmpty) {
  EXPECT_NE(message_of(write_text("header", "Sr_percent,c_Pa\n")).find("empty"), std::string::npos);
  EXPECT_NE(message_of(write_text("nothing", "")).find("empty"), std::string::npos);
}

TEST(CsvTable, RaggedRowIsNamed) {
  EXPECT_NE(message_of(write_text("ragged", "a,b\n1,2\n3\n")).find("line 3 has 1 cells"),
            std::string::npos);
}

TEST(CsvTable, UnknownColumnAndNonNumberAreNamed) {
  const Table t = read_csv(write_text("bad", "Sr_percent,c_Pa\n10,abc\n"));
  try {
    t.numbers("phi_deg");
    FAIL() << "phi_deg does not exist";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'phi_deg' does not exist"), std::string::npos)
        << e.what();
  }
  try {
    t.numbers("c_Pa");
    FAIL() << "abc is not a number";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'abc'"), std::string::npos) << e.what();
  }
}

// Files hold SI; figures show kPa for stresses, % for strains and Sr, µN for forces.
TEST(QuantityLabels, UnitsAndScales) {
  EXPECT_EQ(quantity_for("q").label, "deviator stress q (kPa)");
  EXPECT_DOUBLE_EQ(quantity_for("q").scale, 1e-3);
  EXPECT_EQ(quantity_for("eps1").label, "axial strain ε1 (%)");
  EXPECT_DOUBLE_EQ(quantity_for("eps1").scale, 100);
  EXPECT_EQ(quantity_for("Sr_percent").label, "degree of saturation Sr (%)");
  EXPECT_DOUBLE_EQ(quantity_for("Sr_percent").scale, 1);
  EXPECT_EQ(quantity_for("c_Pa").label, "apparent cohesion c (kPa)");
  // pendular-post campaign's columns (docs/post-processing.md)
  EXPECT_EQ(quantity_for("c_fixed_phi_Pa").label,
            "apparent cohesion c, Φ fixed to the dry value (kPa)");
  EXPECT_EQ(quantity_for("mean_Fcap_peak_N").label, "mean capillary force at peak <Fcap> (µN)");
  EXPECT_EQ(quantity_for("Km_peak_ratio").label, "Km-at-peak ratio drying / wetting (–)");
  EXPECT_EQ(quantity_for("Fcap_N").label, "mean capillary force <Fcap> (µN)");
  EXPECT_DOUBLE_EQ(quantity_for("Fcap_N").scale, 1e6);
  EXPECT_EQ(quantity_for("menisci_per_particle").label, "menisci per particle Km (–)");
  EXPECT_EQ(quantity_for("whatever").label, "whatever (–)");
}
