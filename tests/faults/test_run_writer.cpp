// The run-file writer never gives a final name to a file HDF5 has not written out: what it
// refuses, and that it then leaves neither the final name nor the .part file behind.
#include "runfile/run_writer.hpp"
#include "runfile/schema.hpp"
#include <filesystem>
#include <gtest/gtest.h>
#include <unistd.h>

using namespace pendular;
namespace fs = std::filesystem;

namespace {
fs::path temp_dir(const char* name) {
  const fs::path d = fs::temp_directory_path() /
                     (std::string("pendular-fault-") + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
} // namespace

// A group still open at finish() would keep the file open inside HDF5 after H5Fclose
// (its "weak" close), its last metadata unwritten: renaming it then would give run.h5 to
// an incomplete file. finish() refuses, names the cause and removes the .part file.
TEST(RunWriterFaults, FinishWithAnObjectStillOpenIsRefused) {
  const fs::path d = temp_dir("open-object");
  const std::string path = (d / "run.h5").string();
  runfile::RunWriter w(path);
  h5::Handle snapshot = w.new_snapshot("held");
  try {
    w.finish(runfile::kStatusCompleted);
    FAIL() << "finish() renamed a file with an object still open";
  } catch (const h5::Error& e) {
    EXPECT_NE(std::string(e.what()).find("still open"), std::string::npos) << e.what();
  }
  snapshot.reset();
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path + ".part"));
  EXPECT_FALSE(fs::exists(d / "run.failed.h5"));
  fs::remove_all(d);
}

TEST(RunWriterFaults, DiscardRemovesThePartFile) {
  const fs::path d = temp_dir("discard");
  const std::string path = (d / "run.h5").string();
  runfile::RunWriter w(path);
  w.declare_series({{"step", "-"}});
  w.append_series({1});
  w.discard();
  EXPECT_FALSE(fs::exists(path + ".part"));
  EXPECT_FALSE(fs::exists(path));
  fs::remove_all(d);
}

// A write error names the file it was writing to (and the run can tell whether its run
// file was the one that failed): here an attribute too large for HDF5's object header
// (64 kB), a failure HDF5 reports without any disk being full.
TEST(RunWriterFaults, WriteErrorNamesItsFile) {
  const fs::path d = temp_dir("names");
  const std::string path = (d / "run.h5").string();
  runfile::RunWriter w(path);
  h5::QuietErrors quiet;
  try {
    w.set_attr("too_large", std::string(100000, 'x'));
    FAIL() << "a 100 kB attribute was accepted";
  } catch (const h5::Error& e) {
    EXPECT_EQ(e.file, w.part_path());
    EXPECT_NE(std::string(e.what()).find("in '" + w.part_path() + "'"), std::string::npos)
        << e.what();
  }
  w.discard();
  fs::remove_all(d);
}
