// run.h5 writer/reader contract: atomic final name, status, version refusal.
#include "runfile/run_reader.hpp"
#include "runfile/run_writer.hpp"
#include "runfile/schema.hpp"
#include <filesystem>
#include <gtest/gtest.h>

using namespace pendular;
namespace fs = std::filesystem;

namespace {
fs::path temp_dir(const char* name) {
  const fs::path d = fs::temp_directory_path() /
                     (std::string("pendular-test-") + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
} // namespace

TEST(RunFile, WrittenUnderPartThenRenamed) {
  const fs::path d = temp_dir("runfile");
  const std::string path = (d / "run.h5").string();
  {
    runfile::RunWriter w(path);
    w.declare_series({{"step", "-"}, {"q", "Pa"}});
    w.append_series({1, 10.5});
    w.append_series({2, 11.5});
    EXPECT_TRUE(fs::exists(path + ".part"));
    EXPECT_FALSE(fs::exists(path));
    w.finish(runfile::kStatusCompleted);
  }
  EXPECT_FALSE(fs::exists(path + ".part"));
  runfile::RunReader r(path);
  EXPECT_EQ(r.status(), "completed");
  EXPECT_EQ(r.series("q"), (std::vector<double>{10.5, 11.5}));
  EXPECT_THROW(r.series("nope"), h5::Error);
}

TEST(RunFile, FailureKeepsAValidFileUnderTheFailedName) {
  const fs::path d = temp_dir("runfile-failed");
  const std::string path = (d / "run.h5").string();
  {
    runfile::RunWriter w(path);
    w.declare_series({{"step", "-"}});
    w.append_series({1});
    EXPECT_EQ(w.finish(runfile::kStatusFailed, "boom"), (d / "run.failed.h5").string());
  }
  EXPECT_FALSE(fs::exists(path));
  runfile::RunReader r((d / "run.failed.h5").string());
  EXPECT_EQ(r.status(), "failed");
  EXPECT_EQ(h5::read_attr_string(r.root(), "message"), "boom");
  EXPECT_EQ(r.series("step").size(), 1u);
}

TEST(RunFile, UnknownFormatVersionIsRefused) {
  const fs::path d = temp_dir("runfile-version");
  const std::string path = (d / "run.h5").string();
  {
    runfile::RunWriter w(path);
    w.set_attr("format_version", std::int64_t(99));
    w.finish(runfile::kStatusCompleted);
  }
  try {
    runfile::RunReader r(path);
    FAIL() << "version 99 accepted";
  } catch (const h5::Error& e) {
    EXPECT_NE(std::string(e.what()).find("format_version 99"), std::string::npos) << e.what();
  }
}

// H5Aread writes every element of an attribute: reading an array attribute (a hand-made or
// damaged file) into one value would overrun it. The HDF5 layer refuses it for every reader
// (state files included), naming the attribute and its size.
TEST(RunFile, ArrayAttributeReadAsOneValueIsRefused) {
  const fs::path d = temp_dir("array-attr");
  const std::string path = (d / "a.h5").string();
  {
    h5::File f = h5::File::create(path);
    const hsize_t three = 3;
    h5::Handle space(H5Screate_simple(1, &three, nullptr), H5Sclose);
    const std::int64_t ints[3] = {1, 2, 3};
    h5::Handle a(H5Acreate2(f.id(), "step", H5T_STD_I64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                 H5Aclose);
    H5Awrite(a.get(), H5T_NATIVE_INT64, ints);
    h5::Handle str_type(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(str_type.get(), 4);
    h5::Handle s(H5Acreate2(f.id(), "name", str_type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
                 H5Aclose);
    H5Awrite(s.get(), str_type.get(), "abcdefghijkl");
    h5::write_attr(f.id(), "label", std::string("text"));
  }
  h5::File f = h5::File::open_read(path);
  try {
    h5::read_attr_int(f.id(), "step");
    FAIL() << "an array attribute was read as one integer";
  } catch (const h5::Error& e) {
    EXPECT_NE(std::string(e.what()).find("'step' holds 3 values"), std::string::npos) << e.what();
  }
  EXPECT_THROW(h5::read_attr_double(f.id(), "step"), h5::Error);
  EXPECT_THROW(h5::read_attr_string(f.id(), "name"), h5::Error);
  EXPECT_THROW(h5::read_attr_int(f.id(), "label"), h5::Error); // a string is not an integer
  EXPECT_EQ(h5::read_attr_string(f.id(), "label"), "text");
  fs::remove_all(d);
}
