// The table of `pendular-post summary` (PENDULAR_POST) on real run files: every column as
// wide as its widest cell, so a run path of any length (here 86 characters, where the old
// fixed width was 48) leaves the columns aligned under their header.
#include "real_runs.hpp"
#include <sstream>

namespace pendular::test {
namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

struct Word {
  std::size_t begin, end; // [begin, end) in the header line
  std::string text;
};

std::vector<Word> words_of(const std::string& line) {
  std::vector<Word> out;
  for (std::size_t i = 0; i < line.size();) {
    if (line[i] == ' ') {
      ++i;
      continue;
    }
    const std::size_t j = std::min(line.find(' ', i), line.size());
    out.push_back({i, j, line.substr(i, j - i)});
    i = j;
  }
  return out;
}

TEST_F(RealRuns, SummaryColumnsStayAlignedForLongRunPaths) {
  const std::string long_path =
      damaged_copy(dir, run("dry"), "a-run-folder-whose-name-is-longer-than-forty-eight-characters")
          .string();
  ASSERT_GT(long_path.size(), 48u);
  const Result r = shell(std::string(PENDULAR_POST) + " summary " + sh_quote(run("dry")) + " " +
                         sh_quote(long_path) + " " + sh_quote(run("wet")));
  ASSERT_EQ(r.status, 0) << r.output;
  const std::vector<std::string> lines = lines_of(r.output);
  ASSERT_EQ(lines.size(), 4u) << r.output; // header + 3 runs
  const std::string& header = lines[0];
  const std::vector<Word> columns = words_of(header);
  ASSERT_EQ(columns.size(), 7u) << header;
  EXPECT_EQ(columns[0].text, "run");
  EXPECT_EQ(columns[1].text, "group");
  // Text (run, group) is flush left: a cell starts where its header word starts, after a
  // blank. Numbers and the peak flag are flush right: a cell ends where its header word
  // ends, before a blank or the end of the line. So every row's column separators are at
  // the header's, and every row is as long as the header.
  const std::vector<std::string> paths = {run("dry"), long_path, run("wet")};
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const std::string& row = lines[i];
    SCOPED_TRACE("row " + std::to_string(i) + ": '" + row + "' under '" + header + "'");
    EXPECT_EQ(row.size(), header.size());
    EXPECT_EQ(row.compare(0, paths[i - 1].size() + 1, paths[i - 1] + " "), 0)
        << "the run's path is not its first cell, whole";
    for (std::size_t c = 0; c < columns.size() && row.size() >= header.size(); ++c) {
      const Word& w = columns[c];
      if (c < 2) {
        EXPECT_NE(row[w.begin], ' ') << w.text << " cell does not start under its header";
        if (w.begin > 0) {
          EXPECT_EQ(row[w.begin - 1], ' ') << w.text << " cell starts early";
        }
      } else {
        EXPECT_NE(row[w.end - 1], ' ') << w.text << " cell does not end under its header";
        if (w.end < row.size()) {
          EXPECT_EQ(row[w.end], ' ') << w.text << " cell ends late";
        }
      }
    }
    // Both scenes confine at 10 kPa: the sigma3 cell, read at its header's place, says so.
    if (row.size() >= header.size()) {
      const Word& s3 = columns[2];
      const std::size_t from = row.rfind(' ', s3.end - 1) + 1;
      EXPECT_EQ(row.substr(from, s3.end - from), "10.000");
    }
  }
  // The wet run's group label holds blanks: its cell is one column all the same.
  EXPECT_NE(lines[3].find(" drying 20 kPa "), std::string::npos) << lines[3];
}

} // namespace
} // namespace pendular::test
