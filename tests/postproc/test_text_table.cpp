// post::aligned_text, the terminal tables of pendular-post: widths counted in characters
// (a UTF-8 path is as wide as it looks), alignment per column, no trailing blanks, and a
// row of the wrong length refused.
#include "postproc/tables.hpp"
#include <gtest/gtest.h>

namespace pendular::post {
namespace {

TEST(TextTable, ColumnsSizedToTheirWidestCellInCharacters) {
  // "é" is two bytes, one character: the row is padded as for 6 characters, not 7.
  const std::string t =
      aligned_text({"run", "q"}, {{"ré/run", "1.5"}, {"x", "10.25"}}, {false, true});
  EXPECT_EQ(t, "run         q\n"
               "ré/run    1.5\n"
               "x       10.25\n");
}

TEST(TextTable, LeftAlignedLastColumnHasNoTrailingBlanks) {
  EXPECT_EQ(aligned_text({"a", "name"}, {{"1", "x"}}, {true, false}), "a  name\n1  x\n");
}

TEST(TextTable, RowOfTheWrongLengthIsALogicError) {
  EXPECT_THROW(aligned_text({"a", "b"}, {{"1"}}, {false, false}), std::logic_error);
  EXPECT_THROW(aligned_text({"a", "b"}, {}, {false}), std::logic_error);
}

} // namespace
} // namespace pendular::post
