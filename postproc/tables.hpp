#pragma once
// Tables written by pendular-post: CSV (header row of unit-carrying names, one row per
// record) and JSON, both written atomically (to NAME.part, then renamed). A record is an
// ordered list of named cells; NaN numbers are missing values (an empty CSV cell, JSON
// null), as for the peak of a run that has none.
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace pendular::post {

struct Cell {
  std::variant<double, long long, bool, std::string> value;
  Cell(double v) : value(v) {}
  Cell(std::size_t v) : value((long long)v) {}
  Cell(int v) : value((long long)v) {}
  Cell(bool v) : value(v) {}
  Cell(std::string v) : value(std::move(v)) {}
  Cell(const char* v) : value(std::string(v)) {}
};

using Record = std::vector<std::pair<std::string, Cell>>;

/// CSV text: the header is the names of `header` (so a table without rows still has one),
/// every record must have exactly those names in that order (checked: a logic error
/// otherwise). Numbers in %.10g, booleans as 1/0, text quoted when it holds , " or a
/// line break.
std::string csv_text(const std::vector<std::string>& header, const std::vector<Record>& rows);
std::vector<std::string> names(const Record& r);

/// JSON value text. A JSON document is assembled from these by the caller.
std::string json_string(const std::string& s); // quoted and escaped (RFC 8259)
std::string json_number(double v);             // null when not finite
std::string json_object(const Record& r, int indent = 0);

/// A table for a terminal: every column as wide as its widest cell, header included
/// (counted in UTF-8 characters), columns two blanks apart; a column marked in
/// `flush_right` (numbers) is aligned right, the others left; no line ends in blanks.
/// Every row must have one cell per header name (checked: a logic error otherwise).
std::string aligned_text(const std::vector<std::string>& header,
                         const std::vector<std::vector<std::string>>& rows,
                         const std::vector<bool>& flush_right);

/// Writes `text` to `path` through `path.part` and a rename; throws std::runtime_error
/// naming the file when it cannot.
void write_atomically(const std::filesystem::path& path, const std::string& text);

/// Creates `dir` and its parents if missing; throws std::runtime_error naming it.
void create_output_dir(const std::filesystem::path& dir);

/// Named tables assembled row by row, all before the first file is written: a table's
/// header is the names of its first record, or one declared for a table that may get no
/// rows (a dry campaign has no wet tables).
class TableSet {
public:
  void add(const std::string& table, Record r);
  /// Throws std::logic_error if rows already added have another header.
  void declare(const std::string& table, std::vector<std::string> header);
  /// The rows of `table` (none for a declared or unknown one).
  const std::vector<Record>& rows(const std::string& table) const;
  /// The CSV text of `table` (csv_text); throws std::logic_error for a table never added
  /// to nor declared.
  std::string csv(const std::string& table) const;
  std::vector<std::string> table_names() const; // sorted

private:
  std::map<std::string, std::vector<std::string>> headers_;
  std::map<std::string, std::vector<Record>> rows_;
};

} // namespace pendular::post
