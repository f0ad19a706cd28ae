#pragma once
// Tables written by pendular-post: CSV (header row of unit-carrying names, one row per
// record) and JSON, both written atomically (to NAME.part, then renamed). A record is an
// ordered list of named cells; NaN numbers are missing values (an empty CSV cell, JSON
// null), as for the peak of a run that has none.
#include <filesystem>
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

/// Writes `text` to `path` through `path.part` and a rename; throws std::runtime_error
/// naming the file when it cannot.
void write_atomically(const std::filesystem::path& path, const std::string& text);

} // namespace pendular::post
