#include "stage_choice.hpp"

#include "errors.hpp"

#include <algorithm>
#include <cstdio>
#include <set>

namespace pendular::render {

namespace {

std::string group_name(int index, const std::string& name) {
  char nn[8];
  std::snprintf(nn, sizeof nn, "%02d", index);
  return std::string(nn) + "_" + name;
}

// "00_friction, 01_wet, 02_triaxial", and the indices of rows whose stage has no group
// (a failed run's last stage), so that the message shows every choice the run offers.
std::string stages_text(const Series& series, const std::set<int>& with_rows) {
  std::string out;
  auto add = [&out](const std::string& item) { out += (out.empty() ? "" : ", ") + item; };
  for (const auto& [index, name] : series.stage_names) add(group_name(index, name));
  for (int index : with_rows)
    if (!series.stage_names.count(index))
      add(std::to_string(index) + " (no /stages group: the stage did not end)");
  return out.empty() ? "none" : out;
}

// A stage index as the schema allows it (0..99): one or two digits. Anything else is a name.
bool is_index(const std::string& s) {
  return !s.empty() && s.size() <= 2 &&
         std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

} // namespace

std::optional<int> choose_stage(const Series& series, const std::string& request) {
  if (request == "all") return std::nullopt;
  std::set<int> with_rows; // stage indices that have series rows
  for (double s : series.column("stage")) with_rows.insert(static_cast<int>(s));
  const std::string run = series.source;

  if (request.empty()) {
    std::optional<int> last_loading;
    for (const auto& [index, name] : series.stage_names)
      if (name == kLoadingStageName && with_rows.count(index)) last_loading = index;
    if (last_loading) return last_loading;
    if (with_rows.empty()) throw InputError(run + ": /series has no row"); // the reader refuses
    return *with_rows.rbegin();
  }

  std::optional<int> chosen;
  if (is_index(request)) {
    chosen = std::stoi(request);
  } else {
    for (const auto& [index, name] : series.stage_names)
      if (request == name || request == group_name(index, name)) chosen = index; // the last
  }
  if (!chosen)
    throw InputError(run + ": --stage '" + request + "': the run has no such stage; its stages: " +
                     stages_text(series, with_rows) + " (or 'all' for the whole series)");
  if (!with_rows.count(*chosen)) {
    const auto name = series.stage_names.find(*chosen);
    throw InputError(run + ": --stage '" + request + "': no row of /series has stage " +
                     std::to_string(*chosen) +
                     (name != series.stage_names.end() ? " (" + name->second + ")" : "") +
                     "; its stages: " + stages_text(series, with_rows));
  }
  return chosen;
}

} // namespace pendular::render
