#include "runfile/run_reader.hpp"
#include "runfile/schema.hpp"
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <set>
#include <utility>

namespace pendular::runfile {
namespace {

h5::File open_file(const std::string& path) {
  try {
    return h5::File::open_read(path);
  } catch (const h5::Error&) {
    throw SchemaError("'" + path + "' cannot be opened as HDF5 (not an HDF5 file, or truncated)");
  }
}

std::string class_name(H5T_class_t c) {
  switch (c) {
  case H5T_INTEGER:
    return "integers";
  case H5T_FLOAT:
    return "floats";
  case H5T_STRING:
    return "strings";
  case H5T_COMPOUND:
    return "compound values";
  case H5T_ENUM:
    return "enumerated values";
  case H5T_ARRAY:
    return "arrays";
  case H5T_VLEN:
    return "variable-length sequences";
  default:
    return "non-numeric values";
  }
}

std::string number(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%.17g", v);
  return s;
}

// The type class and the dimensions of object `name` of `loc`; false when it is not a
// dataset (a group, say).
bool inspect_dataset(hid_t loc, const std::string& name, H5T_class_t& type_class,
                     std::vector<hsize_t>& dims) {
  hid_t d;
  H5E_BEGIN_TRY {
    d = H5Dopen2(loc, name.c_str(), H5P_DEFAULT);
  }
  H5E_END_TRY;
  if (d < 0) return false;
  const h5::Handle dataset(d, H5Dclose);
  const h5::Handle type(H5Dget_type(d), H5Tclose);
  const h5::Handle space(H5Dget_space(d), H5Sclose);
  type_class = H5Tget_class(type.get());
  const int rank = H5Sget_simple_extent_ndims(space.get());
  dims.assign(std::size_t(std::max(rank, 0)), 0);
  if (rank > 0) H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  return true;
}

std::string dims_text(const std::vector<hsize_t>& dims) {
  std::string s;
  for (hsize_t d : dims) s += (s.empty() ? "" : " x ") + std::to_string(d);
  return s.empty() ? "scalar" : s;
}

bool is_stage_group_name(const std::string& s) {
  if (s.size() < 4 || s[2] != '_') return false;
  return std::isdigit(static_cast<unsigned char>(s[0])) &&
         std::isdigit(static_cast<unsigned char>(s[1]));
}

} // namespace

const std::vector<double>& Table::at(const std::string& name) const {
  const auto it = columns.find(name);
  if (it == columns.end()) throw SchemaError("'" + file + "' has no dataset " + group + "/" + name);
  return it->second;
}

RunReader::RunReader(const std::string& path) : RunReader(open_file(path)) {}

RunReader::RunReader(h5::File file) : file_(std::move(file)) {
  const std::string& path = file_.path();
  root_ = h5::group(file_.id(), "/", false);
  if (!h5::has_attr(root_.get(), "format_version"))
    throw SchemaError("'" + path + "' is not a pendular run file (no format_version attribute)");
  version_ = int_attr(root_.get(), "/", "format_version");
  if (version_ != kFormatVersion)
    throw FormatVersionError("'" + path + "' has format_version " + std::to_string(version_) +
                                 "; this build reads format_version " +
                                 std::to_string(kFormatVersion) + " only",
                             version_);
  status_ = string_attr(root_.get(), "/", "status");
  if (status_ != kStatusRunning && status_ != kStatusCompleted && status_ != kStatusStepLimit &&
      status_ != kStatusFailed)
    refuse("attribute /@status is '" + status_ + "'; expected running, completed, step_limit or " +
           "failed");
}

bool RunReader::finished() const {
  return status_ == kStatusCompleted || status_ == kStatusStepLimit;
}

std::string RunReader::scene() const {
  return string_attr(root_.get(), "/", "scene");
}

void RunReader::refuse(const std::string& what) const {
  throw SchemaError("'" + path() + "' " + what);
}

namespace {
// The attribute, checked to exist and to hold one value; its type class through `c`.
h5::Handle open_single(hid_t obj, const std::string& file, const std::string& where,
                       const std::string& name, H5T_class_t& c) {
  const std::string at = "attribute " + where + "@" + name;
  if (!h5::has_attr(obj, name)) throw SchemaError("'" + file + "' " + at + " is missing");
  h5::Handle a(H5Aopen(obj, name.c_str(), H5P_DEFAULT), H5Aclose);
  if (!a.valid()) throw SchemaError("'" + file + "' " + at + " cannot be opened");
  const h5::Handle space(H5Aget_space(a.get()), H5Sclose);
  const h5::Handle type(H5Aget_type(a.get()), H5Tclose);
  c = H5Tget_class(type.get());
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  if (n != 1)
    throw SchemaError("'" + file + "' " + at + " holds " + std::to_string(n) +
                      " values; expected one");
  return a;
}
} // namespace

std::int64_t RunReader::int_attr(hid_t obj, const std::string& where,
                                 const std::string& name) const {
  H5T_class_t c;
  open_single(obj, path(), where, name, c);
  if (c != H5T_INTEGER)
    refuse("attribute " + where + "@" + name + " holds " + class_name(c) + "; expected an integer");
  return read_or_refuse(where, name, [&] { return h5::read_attr_int(obj, name); });
}

double RunReader::number_attr(hid_t obj, const std::string& where, const std::string& name) const {
  H5T_class_t c;
  open_single(obj, path(), where, name, c);
  if (c != H5T_INTEGER && c != H5T_FLOAT)
    refuse("attribute " + where + "@" + name + " holds " + class_name(c) + "; expected a number");
  return read_or_refuse(where, name, [&] { return h5::read_attr_double(obj, name); });
}

std::string RunReader::string_attr(hid_t obj, const std::string& where,
                                   const std::string& name) const {
  H5T_class_t c;
  open_single(obj, path(), where, name, c);
  if (c != H5T_STRING)
    refuse("attribute " + where + "@" + name + " holds " + class_name(c) + "; expected a string");
  return read_or_refuse(where, name, [&] { return h5::read_attr_string(obj, name); });
}

std::vector<StageRecord> RunReader::stage_records() const {
  const std::string where = kStagesGroup;
  std::vector<StageRecord> out;
  if (!h5::exists(file_.id(), where)) {
    if (finished()) refuse("group " + where + " is missing (a " + status_ + " run has one)");
    return out; // a run that failed or is running before its first stage ended
  }
  std::set<int> seen;
  for (const std::string& child : h5::children(file_.id(), where)) {
    StageRecord r;
    r.group = where + "/" + child;
    if (!is_stage_group_name(child))
      refuse(r.group + ": expected a stage group named NN_name (two digits, '_', the name)");
    r.index = std::stoi(child.substr(0, 2));
    if (!seen.insert(r.index).second)
      refuse(r.group + ": a second group for stage " + std::to_string(r.index));
    hid_t gid;
    H5E_BEGIN_TRY {
      gid = H5Gopen2(file_.id(), r.group.c_str(), H5P_DEFAULT);
    }
    H5E_END_TRY;
    if (gid < 0) refuse(r.group + " is not a group");
    const h5::Handle g(gid, H5Gclose);
    r.name = string_attr(gid, r.group, "name");
    if (r.name != child.substr(3))
      refuse("attribute " + r.group + "@name is '" + r.name + "'; the group's name says '" +
             child.substr(3) + "'");
    r.start_step = int_attr(gid, r.group, "start_step");
    r.steps = int_attr(gid, r.group, "steps");
    r.threads = int_attr(gid, r.group, "threads");
    r.simulated_time = number_attr(gid, r.group, "simulated_time");
    r.wall_seconds = number_attr(gid, r.group, "wall_seconds");
    for (const auto& [attr, v] :
         {std::pair{"simulated_time", r.simulated_time}, std::pair{"wall_seconds", r.wall_seconds}})
      if (!std::isfinite(v))
        refuse("attribute " + r.group + "@" + attr + " is " + number(v) +
               "; expected a finite number");
    r.end = string_attr(gid, r.group, "end");
    if (r.end != kStatusCompleted && r.end != kStatusStepLimit)
      refuse("attribute " + r.group + "@end is '" + r.end + "'; expected completed or step_limit");
    out.push_back(std::move(r));
  }
  std::sort(out.begin(), out.end(),
            [](const StageRecord& a, const StageRecord& b) { return a.index < b.index; });
  return out;
}

Table RunReader::series_table() const {
  return table(kSeriesGroup, {"step", "time", "stage"});
}

Table RunReader::suction_path() const {
  return table("/suction_path", {"step", "stage"});
}

Table RunReader::table(const std::string& where, const std::vector<std::string>& identity) const {
  std::string identity_text = "every " + where + " row has";
  for (const std::string& c : identity) identity_text += " " + c;
  if (!h5::exists(file_.id(), where)) refuse("group " + where + " is missing");
  hid_t gid;
  H5E_BEGIN_TRY {
    gid = H5Gopen2(file_.id(), where.c_str(), H5P_DEFAULT);
  }
  H5E_END_TRY;
  if (gid < 0) refuse(where + " is not a group");
  const h5::Handle g(gid, H5Gclose);

  Table t;
  t.file = path();
  t.group = where;
  for (const std::string& name : h5::children(file_.id(), where)) {
    const std::string full = where + "/" + name;
    H5T_class_t c;
    std::vector<hsize_t> dims;
    if (!inspect_dataset(gid, name, c, dims)) refuse(full + " is not a dataset");
    if (c != H5T_INTEGER && c != H5T_FLOAT)
      refuse("dataset " + full + " holds " + class_name(c) + "; expected numbers");
    if (dims.size() != 1)
      refuse("dataset " + full + " has " + std::to_string(dims.size()) + " dimensions (" +
             dims_text(dims) + "); expected a 1-D column");
    t.columns.emplace(name, h5::read_doubles(gid, name));
  }
  if (t.columns.empty()) refuse("group " + where + " holds no dataset");
  for (const std::string& c : identity)
    if (!t.has(c)) refuse("has no dataset " + where + "/" + c + " (" + identity_text + ")");
  const auto& [first, reference] = *t.columns.find("step"); // the lengths' reference
  t.rows = reference.size();
  for (const auto& [name, v] : t.columns)
    if (v.size() != t.rows)
      refuse("dataset " + where + "/" + name + " has " + std::to_string(v.size()) + " rows, " +
             where + "/" + first + " has " + std::to_string(t.rows) + " (every " + where +
             " column holds one value per row)");
  if (t.rows == 0) refuse("group " + where + " holds 0 rows");

  // Non-finite values: see the header for which may be.
  for (const auto& [name, v] : t.columns) {
    const bool id = std::find(identity.begin(), identity.end(), name) != identity.end();
    if (!id && !finished()) continue;
    for (std::size_t i = 0; i < v.size(); ++i)
      if (!std::isfinite(v[i]))
        refuse("dataset " + where + "/" + name + " row " + std::to_string(i) + ": " + number(v[i]) +
               " is not finite (" +
               (id ? identity_text + " finite values"
                   : "a " + status_ + " run holds only finite values") +
               ")");
  }
  std::set<int> stages;
  if (finished())
    for (const StageRecord& r : stage_records()) stages.insert(r.index);
  const std::vector<double>& stage = t.at("stage");
  for (std::size_t i = 0; i < stage.size(); ++i) {
    const double s = stage[i];
    const std::string row = "dataset " + where + "/stage row " + std::to_string(i) + ": ";
    if (!(s >= 0 && s < 100 && s == std::floor(s)))
      refuse(row + "stage " + number(s) + " is not a stage index (an integer in 0..99)");
    if (finished() && !stages.count(int(s))) {
      char group[32];
      std::snprintf(group, sizeof group, "%02d_", int(s));
      refuse(row + "stage " + std::to_string(int(s)) + " names no stage (no group " + kStagesGroup +
             "/" + group + "*)");
    }
  }
  return t;
}

std::vector<std::string> RunReader::series_columns() const {
  return h5::children(file_.id(), kSeriesGroup);
}

bool RunReader::has_series(const std::string& column) const {
  return h5::exists(file_.id(), std::string(kSeriesGroup) + "/" + column);
}

std::vector<double> RunReader::series(const std::string& column) const {
  if (!has_series(column))
    throw h5::Error("'" + path() + "' has no series column '" + column + "'");
  return h5::read_doubles(file_.id(), std::string(kSeriesGroup) + "/" + column);
}

std::vector<std::string> RunReader::stages() const {
  return h5::children(file_.id(), kStagesGroup);
}
std::vector<std::string> RunReader::snapshots() const {
  return h5::children(file_.id(), kSnapshotsGroup);
}

h5::Handle RunReader::snapshot(const std::string& name) const {
  return h5::group(file_.id(), std::string(kSnapshotsGroup) + "/" + name, false);
}

} // namespace pendular::runfile
