#include "io/scene.hpp"
#include "bridge/case.hpp"
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <set>
#include <sstream>
#include <variant>

namespace pendular::io {

namespace {

enum class Type { Integer, Real, Boolean, String, StringList, Vector3, RealList };

/// One scene key: its type, units, range and default, and what it means.
struct KeySpec {
  const char* name;
  Type type;
  const char* units;
  const char* default_value; // TOML literal; "=other.key" means "same as other.key"
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false, max_open = false;
  std::vector<std::string> choices = {};
  const char* doc = "";
  bool file_name = false; // a name of a file the run writes in its --out folder
};

constexpr double kInf = std::numeric_limits<double>::infinity();

const std::vector<std::string> kStageNames = {"generate", "compact",      "friction",  "wet",
                                              "triaxial", "suction_path", "save_state"};

// The single declaration of every scene key (docs/scenes.md is generated from this).
const std::vector<KeySpec>& key_table() {
  static const std::vector<KeySpec> keys = {
      {"stages", Type::StringList, "-", R"(["generate", "compact", "friction", "triaxial"])", -kInf,
       kInf, false, false, kStageNames, "loading program, run in order"},
      {"particles.count",
       Type::Integer,
       "-",
       "1000",
       1,
       10'000'000,
       false,
       false,
       {},
       "number of spheres N"},
      {"particles.seed",
       Type::Integer,
       "-",
       "1",
       0,
       9.2e18,
       false,
       false,
       {},
       "random seed of the generation"},
      {"particles.radius_min",
       Type::Real,
       "m",
       "1.75e-5",
       1e-9,
       1,
       false,
       false,
       {},
       "smallest radius (uniform distribution)"},
      {"particles.radius_max",
       Type::Real,
       "m",
       "3.5e-5",
       1e-9,
       1,
       false,
       false,
       {},
       "largest radius, ≥ radius_min"},
      {"particles.density", Type::Real, "kg/m³", "2600", 1, 1e5, false, false, {}, "grain density"},
      {"material.young_modulus",
       Type::Real,
       "Pa",
       "50e6",
       1e3,
       1e12,
       false,
       false,
       {},
       "E in Kn = 2E·R1R2/(R1+R2)"},
      {"material.stiffness_ratio", Type::Real, "-", "0.5", 0, 10, false, false, {}, "α = Kt/Kn"},
      {"material.friction_deg",
       Type::Real,
       "deg",
       "30",
       0,
       90,
       false,
       true,
       {},
       "interparticle friction φc for the test"},
      {"material.compaction_friction_deg",
       Type::Real,
       "deg",
       "1",
       0,
       90,
       false,
       true,
       {},
       "φc during compaction"},
      {"engine.damping",
       Type::Real,
       "-",
       "0.2",
       0,
       1,
       false,
       true,
       {},
       "Cundall local damping coefficient"},
      {"engine.timestep_safety",
       Type::Real,
       "-",
       "0.3",
       0,
       1,
       true,
       false,
       {},
       "dt = safety·dt_crit (docs/physics.md)"},
      {"engine.skin_ratio",
       Type::Real,
       "-",
       "0.3",
       0,
       10,
       true,
       false,
       {},
       "Verlet skin / smallest radius"},
      {"engine.gravity",
       Type::Vector3,
       "m/s²",
       "[0, 0, 0]",
       -1e6,
       1e6,
       false,
       false,
       {},
       "body acceleration"},
      {"engine.max_steps",
       Type::Integer,
       "-",
       "0",
       0,
       1e15,
       false,
       false,
       {},
       "stop the run after this many steps of its own, counted from its start, also from a --from state (0: no limit)"},
      {"generation.solid_fraction",
       Type::Real,
       "-",
       "0.3",
       0.05,
       0.35,
       false,
       false,
       {},
       "solid fraction of the loose cloud (its placement grid grows as N/φ)"},
      {"compaction.stress",
       Type::Real,
       "Pa",
       "=loading.confinement",
       0,
       1e9,
       true,
       false,
       {},
       "isotropic compaction target"},
      {"compaction.strain_rate",
       Type::Real,
       "1/s",
       "200",
       0,
       1e6,
       true,
       false,
       {},
       "largest wall strain rate while compacting"},
      {"equilibrium.stress_tolerance",
       Type::Real,
       "-",
       "0.01",
       0,
       1,
       true,
       true,
       {},
       "|σ−σ_target|/σ_target to call a state stable"},
      {"equilibrium.unbalanced_threshold",
       Type::Real,
       "-",
       "0.01",
       0,
       1,
       true,
       true,
       {},
       "unbalanced-force ratio to call a state stable"},
      {"equilibrium.check_interval",
       Type::Integer,
       "steps",
       "100",
       1,
       1e9,
       false,
       false,
       {},
       "steps between stability checks"},
      {"equilibrium.max_steps",
       Type::Integer,
       "steps",
       "5000000",
       1,
       1e15,
       false,
       false,
       {},
       "a stage that is not stable after this fails"},
      {"loading.confinement",
       Type::Real,
       "Pa",
       "10e3",
       0,
       1e9,
       true,
       false,
       {},
       "confining stress σ3"},
      {"loading.strain_rate",
       Type::Real,
       "1/s",
       "50",
       0,
       1e6,
       true,
       false,
       {},
       "axial strain rate of the triaxial test"},
      {"loading.max_axial_strain",
       Type::Real,
       "-",
       "0.2",
       0,
       0.9,
       true,
       false,
       {},
       "triaxial test ends at this ε1"},
      {"loading.servo_gain",
       Type::Real,
       "-",
       "0.5",
       0,
       1,
       true,
       false,
       {},
       "stiffness-based servo gain of stress-controlled walls"},
      {"loading.servo_integral_gain",
       Type::Real,
       "-",
       "0.01",
       0,
       1,
       false,
       false,
       {},
       "integral gain of the servo (removes the lag while walls move)"},
      {"loading.servo_speed_factor",
       Type::Real,
       "-",
       "5",
       0,
       1000,
       true,
       false,
       {},
       "lateral wall speed limit / axial wall speed"},
      {"capillary.suction",
       Type::Real,
       "Pa",
       "0",
       0,
       1e9,
       false,
       false,
       {},
       "imposed capillary pressure Δu (required when wet)"},
      {"capillary.surface_tension",
       Type::Real,
       "N/m",
       "0.073",
       1e-3,
       1,
       false,
       false,
       {},
       "γ of the liquid"},
      {"capillary.contact_angle_deg",
       Type::Real,
       "deg",
       "0",
       0,
       bridge::max_table_contact_angle_deg,
       false,
       false,
       {},
       "solid-liquid contact angle θ"},
      {"capillary.branch",
       Type::String,
       "-",
       R"("wetting")",
       -kInf,
       kInf,
       false,
       false,
       {"wetting", "drying"},
       "hydraulic branch at the start of the wet state"},
      {"capillary.model",
       Type::String,
       "-",
       R"("table")",
       -kInf,
       kInf,
       false,
       false,
       {"table", "exact", "toroidal"},
       "bridge model in the DEM law: table (interpolated Young-Laplace solutions), exact "
       "(solved at every step: verification, ~0.5 ms per meniscus-step), toroidal "
       "(circular-profile approximation)"},
      {"capillary.table_refinement",
       Type::Real,
       "-",
       "1",
       0.25,
       8,
       false,
       false,
       {},
       "table node density / default"},
      {"capillary.fusion",
       Type::String,
       "-",
       R"("off")",
       -kInf,
       kInf,
       false,
       false,
       {"off", "detect"},
       "count fused menisci in the series"},
      {"capillary.path",
       Type::RealList,
       "Pa",
       "[]",
       0,
       1e9,
       true,
       false,
       {},
       "suctions of the suction_path stage, in order"},
      {"capillary.path_log",
       Type::RealList,
       "Pa, Pa, -",
       "[]",
       0,
       1e9,
       true,
       false,
       {},
       "[start, end, levels]: log-spaced path (instead of capillary.path)"},
      {"output.series_interval",
       Type::Integer,
       "steps",
       "200",
       1,
       1e9,
       false,
       false,
       {},
       "steps between series rows"},
      {"output.snapshot_strain_interval",
       Type::Real,
       "-",
       "0.05",
       0,
       1,
       false,
       false,
       {},
       "Δε1 between triaxial snapshots (0: stage ends only)"},
      {"output.progress_interval",
       Type::Real,
       "s",
       "30",
       0,
       86400,
       false,
       false,
       {},
       "wall-clock seconds between progress lines in run.log (0: none)"},
      {"output.vtk",
       Type::Boolean,
       "-",
       "true",
       -kInf,
       kInf,
       false,
       false,
       {},
       "write vtk/*.vtp and run.pvd"},
      {"output.state_file",
       Type::String,
       "name",
       R"("state.h5")",
       -kInf,
       kInf,
       false,
       false,
       {},
       "save_state target: a file in the --out folder",
       true},
  };
  return keys;
}

using Value = std::variant<std::int64_t, double, bool, std::string, std::vector<std::string>, Vec3,
                           std::vector<double>>;

std::string type_name(Type t) {
  switch (t) {
  case Type::Integer:
    return "an integer";
  case Type::Real:
    return "a finite number";
  case Type::Boolean:
    return "true or false";
  case Type::String:
    return "a string";
  case Type::StringList:
    return "a list of names";
  case Type::Vector3:
    return "a list of 3 numbers";
  case Type::RealList:
    return "a list of numbers";
  }
  return "?";
}

// The shortest text that reads back to the same double (0.2, not 0.20000000000000001).
std::string format_number(double v) {
  char buf[32];
  const auto end = std::to_chars(buf, buf + sizeof buf, v).ptr;
  return std::string(buf, end);
}

// What a file-name key allows. The run writes run.h5, run.failed.h5, run.pvd, run.log,
// .run.lock and vtk/ in its --out folder, each through a temporary NAME.part; an output
// name is joined to that folder, so it may neither leave it nor take one of those names.
constexpr const char* kFileNameRule =
    "a file name inside --out: at most 255 bytes, no '/' or control characters, not '.' or "
    "'..', not ending in '.part', not 'vtk' and not starting with 'run.' or '.run.' (the run's "
    "own run.h5, run.failed.h5, run.pvd, run.log, .run.lock)";

/// Why `name` is not allowed by kFileNameRule, or "" if it is.
std::string file_name_problem(const std::string& name) {
  const auto starts = [&](const char* p) { return name.rfind(p, 0) == 0; };
  const auto ends = [&](const std::string& x) {
    return name.size() >= x.size() && name.compare(name.size() - x.size(), x.size(), x) == 0;
  };
  if (name.size() > 255) return "longer than 255 bytes";
  if (name == "." || name == "..") return "a folder, not a file name";
  if (name.find('/') != std::string::npos) return "a path, not a file name";
  if (std::any_of(name.begin(), name.end(), [](unsigned char c) { return c < 0x20 || c == 0x7f; }))
    return "contains a control character";
  if (name == "vtk" || starts("run.") || starts(".run.")) return "a name of the run's own files";
  if (ends(".part")) return "a temporary name";
  return "";
}

std::string range_text(const KeySpec& k) {
  if (k.file_name) return kFileNameRule;
  std::ostringstream s;
  if (!k.choices.empty()) {
    s << "one of {";
    for (std::size_t i = 0; i < k.choices.size(); ++i) s << (i ? ", " : "") << k.choices[i];
    s << "}";
    return s.str();
  }
  if (k.type != Type::Integer && k.type != Type::Real && k.type != Type::Vector3 &&
      k.type != Type::RealList)
    return type_name(k.type);
  if (std::isinf(k.min) && std::isinf(k.max)) return type_name(k.type);
  // Integer bounds in full ([1, 10000000], not 1e+07): they are what the user types.
  const auto bound = [&](double b) {
    if (std::isinf(b)) return std::string(b < 0 ? "-inf" : "inf");
    return k.type == Type::Integer ? std::to_string(static_cast<long long>(b)) : format_number(b);
  };
  s << type_name(k.type) << " in " << (k.min_open ? "(" : "[") << bound(k.min) << ", "
    << bound(k.max) << (k.max_open ? ")" : "]");
  return s.str();
}

[[noreturn]] void refuse(const std::string& origin, const KeySpec& k, const std::string& value,
                         const std::string& why = "") {
  throw SceneError(origin + ": key '" + k.name + "' = '" + value + "' is invalid" +
                   (why.empty() ? "" : " (" + why + ")") + ": allowed: " + range_text(k));
}

std::string trim(std::string s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  const auto e = s.find_last_not_of(" \t\r\n");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

std::string unquote(std::string s) {
  s = trim(s);
  if (s.size() >= 2 && (s.front() == '"' || s.front() == '\'') && s.back() == s.front())
    return s.substr(1, s.size() - 2);
  return s;
}

bool parse_real(const std::string& text, double& out) {
  std::string t = trim(text);
  t.erase(std::remove(t.begin(), t.end(), '_'), t.end());
  if (t.empty()) return false;
  const char* b = t.data();
  const bool plus = t[0] == '+';
  if (plus && (t.size() == 1 || t[1] == '-' || t[1] == '+')) return false; // "+-5" is not a number
  auto [p, ec] = std::from_chars(b + plus, b + t.size(), out);
  return ec == std::errc() && p == b + t.size() && std::isfinite(out);
}

bool parse_integer(const std::string& text, std::int64_t& out) {
  std::string t = trim(text);
  t.erase(std::remove(t.begin(), t.end(), '_'), t.end());
  if (t.empty()) return false;
  const char* b = t.data();
  const bool plus = t[0] == '+';
  if (plus && (t.size() == 1 || t[1] == '-' || t[1] == '+')) return false; // "+-5" is not a number
  auto [p, ec] = std::from_chars(b + plus, b + t.size(), out);
  return ec == std::errc() && p == b + t.size();
}

/// Splits a command-line list "[a, b, c]" (or "a, b, c") into unquoted elements.
std::vector<std::string> split_list(const std::string& raw) {
  std::vector<std::string> out;
  std::string s = trim(raw);
  if (!s.empty() && s.front() == '[') s.erase(0, 1);
  if (!s.empty() && s.back() == ']') s.pop_back();
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    item = unquote(item);
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

bool in_range(const KeySpec& k, double v) {
  if (k.min_open ? !(v > k.min) : !(v >= k.min)) return false;
  if (k.max_open ? !(v < k.max) : !(v <= k.max)) return false;
  return true;
}

bool is_list(Type t) {
  return t == Type::StringList || t == Type::Vector3 || t == Type::RealList;
}

/// Converts the elements of a value (one for a scalar key, the entries for a list key) to
/// the key's type, or refuses naming the key, the value as written (`shown`) and the range.
Value convert(const std::string& where, const KeySpec& k, const std::string& shown,
              const std::vector<std::string>& items) {
  if (k.type == Type::RealList) {
    std::vector<double> out;
    for (const auto& it : items) {
      double v;
      if (!parse_real(it, v) || !in_range(k, v)) refuse(where, k, shown, "entry '" + it + "'");
      out.push_back(v);
    }
    return out;
  }
  if (k.type == Type::Vector3) {
    if (items.size() != 3) refuse(where, k, shown, "expected 3 numbers");
    Vec3 v;
    for (int a = 0; a < 3; ++a)
      if (!parse_real(items[a], v[a]) || !in_range(k, v[a]))
        refuse(where, k, shown, "entry '" + items[a] + "'");
    return v;
  }
  if (k.type == Type::StringList) {
    if (items.empty()) refuse(where, k, shown, "empty list");
    for (const auto& it : items)
      if (!k.choices.empty() &&
          std::find(k.choices.begin(), k.choices.end(), it) == k.choices.end())
        refuse(where, k, shown, "unknown entry '" + it + "'");
    return items;
  }
  if (items.size() != 1) refuse(where, k, shown, "expected a single value");
  const std::string& text = items[0];
  switch (k.type) {
  case Type::Integer: {
    std::int64_t v;
    if (!parse_integer(text, v) || !in_range(k, double(v))) refuse(where, k, shown);
    return v;
  }
  case Type::Real: {
    double v;
    if (!parse_real(text, v) || !in_range(k, v)) refuse(where, k, shown);
    return v;
  }
  case Type::Boolean:
    if (text == "true") return true;
    if (text == "false") return false;
    refuse(where, k, shown);
  case Type::String:
    if (text.empty()) refuse(where, k, shown, "empty");
    if (k.file_name)
      if (const std::string why = file_name_problem(text); !why.empty())
        refuse(where, k, shown, why);
    if (!k.choices.empty() &&
        std::find(k.choices.begin(), k.choices.end(), text) == k.choices.end())
      refuse(where, k, shown);
    return text;
  default:
    break;
  }
  refuse(where, k, shown);
}

// ---- The scene file reader: the subset of TOML a scene uses, strictly. ----
// Comments, [section] headers, bare (and dotted) keys, and values that are a basic
// ("...") or literal ('...') string, a bare literal (number, true/false: judged by the
// key's type), or an array of those, which may span lines. Anything else (a line that is
// not `key = value`, an unterminated string or array, nested arrays, inline tables,
// arrays of tables, a table given twice) is refused naming the file and the line.

/// A value as written: a bare literal, a string, or an array of those.
struct RawValue {
  enum Kind { Bare, Quoted, Array } kind = Bare;
  std::string text;            // Bare: the literal; Quoted: the string's contents
  std::vector<RawValue> items; // Array: the elements
  std::string source;          // as written, for messages
};

struct RawItem {
  std::string name; // section.key
  RawValue value;
  int line;
};

class TomlReader {
public:
  TomlReader(const std::string& text, const std::string& origin) : t_(text), origin_(origin) {
    if (t_.compare(0, 3, "\xEF\xBB\xBF") == 0) i_ = 3; // UTF-8 byte order mark
  }

  std::vector<RawItem> read(std::set<std::string>& sections) {
    std::vector<RawItem> items;
    std::map<std::string, int> section_line;
    std::string section;
    while (true) {
      skip_blank();
      if (at_end()) break;
      const char c = t_[i_];
      if (c == '\n' || c == '\r') {
        end_of_line("");
        continue;
      }
      if (c == '#') {
        skip_comment();
        continue;
      }
      if (c == '[') {
        const int line = line_;
        ++i_;
        if (!at_end() && t_[i_] == '[')
          fail("arrays of tables ([[...]]) are not scene syntax: expected [section]");
        const std::size_t close = t_.find_first_of("]\n", i_);
        if (close == std::string::npos || t_[close] != ']')
          fail("section header without a closing ']'");
        section = strip(t_.substr(i_, close - i_));
        if (section.empty() || !bare_key(section))
          fail("section name '" + section + "' is not a bare name (letters, digits, _ - .)");
        i_ = close + 1;
        end_of_line("after the section header [" + section + "]");
        const auto [it, fresh] = section_line.emplace(section, line);
        if (!fresh)
          fail_at(line, "section [" + section + "] appears twice (first on line " +
                            std::to_string(it->second) + "); each section may appear once");
        sections.insert(section);
        continue;
      }
      // key = value
      const int line = line_;
      const std::size_t key_end = t_.find_first_of(" \t=#\r\n", i_);
      const std::string key =
          t_.substr(i_, key_end == std::string::npos ? std::string::npos : key_end - i_);
      if (key.empty() || !bare_key(key))
        fail("expected 'key = value' or '[section]', found '" + rest_of_line() + "'");
      i_ += key.size();
      skip_blank();
      if (at_end() || t_[i_] != '=')
        fail("expected '=' after key '" + key + "', found '" + rest_of_line() + "'");
      ++i_;
      skip_blank();
      const std::string name = section.empty() ? key : section + "." + key;
      if (at_end() || t_[i_] == '\n' || t_[i_] == '\r' || t_[i_] == '#')
        fail("key '" + name + "' has no value");
      const std::size_t start = i_;
      RawValue v = value(name, true);
      v.source = strip(t_.substr(start, i_ - start));
      end_of_line("after the value of key '" + name + "'");
      items.push_back({name, std::move(v), line});
    }
    return items;
  }

private:
  const std::string& t_;
  std::string origin_;
  std::size_t i_ = 0;
  int line_ = 1;

  bool at_end() const { return i_ >= t_.size(); }
  [[noreturn]] void fail(const std::string& what) const { fail_at(line_, what); }
  [[noreturn]] void fail_at(int line, const std::string& what) const {
    throw SceneError(origin_ + ":" + std::to_string(line) + ": " + what);
  }
  static std::string strip(const std::string& s) { return trim(s); }
  static bool bare_key(const std::string& k) {
    if (k.front() == '.' || k.back() == '.' || k.find("..") != std::string::npos) return false;
    return std::all_of(k.begin(), k.end(), [](char c) {
      return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
    });
  }
  std::string rest_of_line() const {
    const std::size_t e = t_.find('\n', i_);
    std::string r = strip(t_.substr(i_, e == std::string::npos ? std::string::npos : e - i_));
    return r.size() > 80 ? r.substr(0, 80) + "..." : r;
  }
  void skip_blank() {
    while (!at_end() && (t_[i_] == ' ' || t_[i_] == '\t')) ++i_;
  }
  void skip_comment() {
    while (!at_end() && t_[i_] != '\n') ++i_;
  }
  /// Only blanks and a comment may follow; consumes the line end.
  void end_of_line(const std::string& where) {
    skip_blank();
    if (!at_end() && t_[i_] == '#') skip_comment();
    if (!at_end() && t_[i_] == '\r') ++i_;
    if (at_end()) return;
    if (t_[i_] != '\n') fail("unexpected '" + rest_of_line() + "' " + where);
    ++i_;
    ++line_;
  }
  /// Blanks, line ends and comments (inside an array).
  void skip_space_in_array() {
    while (!at_end()) {
      const char c = t_[i_];
      if (c == ' ' || c == '\t' || c == '\r') {
        ++i_;
      } else if (c == '\n') {
        ++i_;
        ++line_;
      } else if (c == '#') {
        skip_comment();
      } else {
        break;
      }
    }
  }
  RawValue value(const std::string& name, bool top) {
    RawValue v;
    const char c = t_[i_];
    if (c == '"' || c == '\'') {
      v.kind = RawValue::Quoted;
      ++i_;
      while (true) {
        if (at_end() || t_[i_] == '\n' || t_[i_] == '\r')
          fail("key '" + name + "': unterminated string");
        const char ch = t_[i_++];
        if (ch == c) break;
        if (ch == '\\' && c == '"') {
          if (at_end()) fail("key '" + name + "': unterminated string");
          const char e = t_[i_++];
          switch (e) {
          case '"':
          case '\\':
            v.text += e;
            break;
          case 'n':
            v.text += '\n';
            break;
          case 't':
            v.text += '\t';
            break;
          default:
            fail("key '" + name + "': unknown escape '\\" + std::string(1, e) + "' in a string");
          }
          continue;
        }
        v.text += ch;
      }
      return v;
    }
    if (c == '[') {
      if (!top) fail("key '" + name + "': nested arrays are not scene values");
      const int opened = line_;
      v.kind = RawValue::Array;
      ++i_;
      while (true) {
        skip_space_in_array();
        if (at_end())
          fail_at(opened,
                  "key '" + name + "': array not closed (no ']' before the end of the file)");
        if (t_[i_] == ']') {
          ++i_;
          break;
        }
        const std::size_t start = i_;
        RawValue e = value(name, false);
        e.source = strip(t_.substr(start, i_ - start));
        v.items.push_back(std::move(e));
        skip_space_in_array();
        if (at_end())
          fail_at(opened,
                  "key '" + name + "': array not closed (no ']' before the end of the file)");
        if (t_[i_] == ',') {
          ++i_;
          continue;
        }
        if (t_[i_] != ']')
          fail("key '" + name + "': expected ',' or ']' in the array, found '" + rest_of_line() +
               "'");
      }
      return v;
    }
    if (c == '{') fail("key '" + name + "': inline tables are not scene values");
    // A bare literal: up to a comment or the line end (inside an array: also , and ]).
    const char* stops = top ? "#\r\n" : "#,]\r\n \t";
    const std::size_t end = t_.find_first_of(stops, i_);
    v.kind = RawValue::Bare;
    v.text = strip(t_.substr(i_, end == std::string::npos ? std::string::npos : end - i_));
    if (v.text.empty()) fail("key '" + name + "': empty array entry");
    i_ = end == std::string::npos ? t_.size() : end;
    if (top) // trailing blanks belong to the line end
      while (i_ > 0 && (t_[i_ - 1] == ' ' || t_[i_ - 1] == '\t')) --i_;
    return v;
  }
};

/// A value from the scene file: its kind must fit the key's type (a quoted "5" is a
/// string, not a number; a list is not a scalar), then it is converted like any other.
Value convert_raw(const std::string& where, const KeySpec& k, const RawValue& v) {
  const std::string& shown = v.source;
  if (is_list(k.type)) {
    if (v.kind != RawValue::Array) refuse(where, k, shown, "expected a list [...]");
    std::vector<std::string> items;
    const bool strings = k.type == Type::StringList;
    for (const RawValue& e : v.items) {
      if (strings && e.kind != RawValue::Quoted)
        refuse(where, k, shown, "entry '" + e.source + "' is not a quoted name");
      if (!strings && e.kind != RawValue::Bare)
        refuse(where, k, shown, "entry '" + e.source + "' is not a number");
      items.push_back(e.text);
    }
    return convert(where, k, shown, items);
  }
  if (v.kind == RawValue::Array) refuse(where, k, shown, "a list, expected a single value");
  if (k.type == Type::String && v.kind != RawValue::Quoted)
    refuse(where, k, shown, "expected a quoted string");
  if (k.type != Type::String && v.kind == RawValue::Quoted)
    refuse(where, k, shown, "a quoted string, expected " + type_name(k.type));
  return convert(where, k, shown, {v.text});
}

/// A value from the command line (--set): the shell has already taken the quotes off, so
/// strings and list entries may be bare.
Value convert_override(const KeySpec& k, const std::string& value) {
  const std::string shown = trim(value);
  if (is_list(k.type)) return convert("--set", k, shown, split_list(shown));
  return convert("--set", k, shown, {k.type == Type::String ? unquote(shown) : shown});
}

const KeySpec* find_key(const std::string& name) {
  for (const KeySpec& k : key_table())
    if (name == k.name) return &k;
  return nullptr;
}

[[noreturn]] void unknown_key(const std::string& where, const std::string& name,
                              const std::string& value) {
  std::string known;
  for (const KeySpec& k : key_table()) known += std::string(known.empty() ? "" : ", ") + k.name;
  throw SceneError(where + ": unknown key '" + name + "' (value '" + value +
                   "'): allowed keys: " + known);
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    if (c == '\t') {
      out += "\\t";
      continue;
    }
    out += c;
  }
  return out + "\"";
}

std::string to_toml(const KeySpec& k, const Value& v) {
  switch (k.type) {
  case Type::Integer:
    return std::to_string(std::get<std::int64_t>(v));
  case Type::Real:
    return format_number(std::get<double>(v));
  case Type::Boolean:
    return std::get<bool>(v) ? "true" : "false";
  case Type::String:
    return quoted(std::get<std::string>(v));
  case Type::StringList: {
    std::string s = "[";
    const auto& l = std::get<std::vector<std::string>>(v);
    for (std::size_t i = 0; i < l.size(); ++i) s += (i ? ", " : "") + quoted(l[i]);
    return s + "]";
  }
  case Type::Vector3: {
    const Vec3& g = std::get<Vec3>(v);
    return "[" + format_number(g[0]) + ", " + format_number(g[1]) + ", " + format_number(g[2]) +
           "]";
  }
  case Type::RealList: {
    std::string out = "[";
    const auto& l = std::get<std::vector<double>>(v);
    for (std::size_t i = 0; i < l.size(); ++i) out += (i ? ", " : "") + format_number(l[i]);
    return out + "]";
  }
  }
  return "";
}

// ---- What the generation can place (loading/generation.cpp). ----
// It places the spheres one at a time, largest first, at random points of a cube of side
// (N·E[4/3·π·R³]/solid_fraction)^(1/3), each after at most 2000 attempts. Two ways of asking
// for the impossible are refused here: a cube no wider than the largest sphere (the
// generator's own first test, in the same arithmetic), and a solid fraction at which this
// placement jams before it is reached, whatever the seed.

/// Near-equal radii: from `solid_fraction` on, the placement of `kJammedFrom` or more spheres
/// fails for every seed (random sequential addition with 2000 attempts jams below the 0.38
/// of unlimited attempts; fewer spheres jam earlier, the walls taking more of the box).
/// Measured (docs/scenes.md, tests/fuzz/generation_jamming.cpp): no seed of 1–20 places any
/// count from 8 to 200, and neither seed 1 nor 2 places 1000, 30 000 or 300 000 spheres, even
/// 0.01 below these fractions. A ratio up to a row's takes that row. A wider range of radii
/// is left to the generation (it fails with exit 1 if it cannot place).
struct Jamming {
  double ratio, solid_fraction; // radius_max / radius_min up to `ratio`
};
constexpr Jamming kJamming[] = {{1.0, 0.30}, {1.05, 0.31}, {1.1, 0.32}};
// Fewer spheres are placed by a seed in ten or twenty (4, 6 and 7 were), so they are not
// refused.
constexpr std::int64_t kJammedFrom = 10;

std::string cloud_keys(const Scene& s) {
  return "keys 'particles.count' = '" + std::to_string(s.particles.count) +
         "', 'generation.solid_fraction' = '" + format_number(s.generation.solid_fraction) +
         "', 'particles.radius_min' = '" + format_number(s.particles.radius_min) +
         "', 'particles.radius_max' = '" + format_number(s.particles.radius_max) + "'";
}

void check_cloud(const Scene& s, const std::string& where) {
  const double a = s.particles.radius_min, b = s.particles.radius_max;
  const double phi = s.generation.solid_fraction;
  // generate_cloud's box, expression for expression, so that the boundary is its own.
  const double mean_r3 = b > a ? (b * b * b * b - a * a * a * a) / (4.0 * (b - a)) : a * a * a;
  const auto solid_of = [&](std::int64_t n) {
    return double(n) * 4.0 / 3.0 * std::numbers::pi * mean_r3;
  };
  const auto fits = [&](std::int64_t n) { return std::cbrt(solid_of(n) / phi) > 2.0 * b; };
  if (!fits(s.particles.count)) {
    std::int64_t fewest =
        std::max<std::int64_t>(1, std::int64_t(phi * 8.0 * b * b * b / solid_of(1)));
    while (!fits(fewest)) ++fewest;
    // The largest fraction that fits, rounded down to what the message shows.
    const double widest = std::floor(solid_of(s.particles.count) / (8.0 * b * b * b) * 1e3) / 1e3;
    char side[64];
    std::snprintf(side, sizeof side, "%.3g m, is not wider than the largest sphere (%.3g m)",
                  std::cbrt(solid_of(s.particles.count) / phi), 2.0 * b);
    throw SceneError(
        where + ": " + cloud_keys(s) +
        " are invalid together: the generation's cubic box, of side (N·mean sphere "
        "volume / solid_fraction)^(1/3) = " +
        side + ": allowed: particles.count ≥ " + std::to_string(fewest) +
        " at this solid fraction and these radii" +
        (widest >= 0.05 ? ", or generation.solid_fraction < " + format_number(widest) : ""));
  }
  const double ratio = b / a;
  for (const Jamming& j : kJamming)
    if (ratio <= j.ratio && s.particles.count >= kJammedFrom) {
      if (phi >= j.solid_fraction)
        throw SceneError(
            where + ": " + cloud_keys(s) +
            " are invalid together: random sequential addition (2000 attempts a sphere) jams "
            "below solid fraction " +
            format_number(j.solid_fraction) + " for radius_max/radius_min ≤ " +
            format_number(j.ratio) + " (here " + format_number(ratio) + ") with " +
            std::to_string(kJammedFrom) +
            " or more spheres, whatever the seed: allowed: generation.solid_fraction < " +
            format_number(j.solid_fraction) + ", or a wider range of radii");
      break;
    }
}

} // namespace

std::string printable(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const unsigned char c : text) {
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c < 0x20 || c == 0x7f) {
      char hex[5];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
    } else {
      out += char(c);
    }
  }
  return out;
}

Scene parse_scene(const std::string& toml_text, const std::string& origin,
                  const std::vector<std::string>& overrides) {
  std::set<std::string> seen; // sections present
  const std::vector<RawItem> items = TomlReader(toml_text, origin).read(seen);
  std::map<std::string, Value> values;
  std::map<std::string, std::string> where; // key -> "FILE:LINE" or "--set", for messages
  std::set<std::string> given;
  for (const RawItem& item : items) {
    const std::string at = origin + ":" + std::to_string(item.line);
    const KeySpec* k = find_key(item.name);
    if (!k) unknown_key(at, item.name, item.value.source);
    if (values.count(item.name))
      throw SceneError(at + ": key '" + item.name + "' is given twice (first at " +
                       where.at(item.name) + "); give each key once");
    values[item.name] = convert_raw(at, *k, item.value);
    where[item.name] = at;
    given.insert(item.name);
  }
  // A key given again through --set replaces the earlier value (campaigns compose groups of
  // overrides: a base group, then a knob that changes one of its keys); the effective
  // scene says so.
  std::map<std::string, int> set_count;
  for (const std::string& o : overrides) {
    const auto eq = o.find('=');
    if (eq == std::string::npos || eq == 0 || trim(o.substr(0, eq)).empty())
      throw SceneError("--set '" + o + "': expected section.key=value");
    const std::string name = trim(o.substr(0, eq));
    const std::string value = o.substr(eq + 1);
    const KeySpec* k = find_key(name);
    if (!k) unknown_key("--set", name, value);
    values[name] = convert_override(*k, value);
    ++set_count[name];
    where[name] = "--set";
    given.insert(name);
  }
  // Defaults, then those that follow another key.
  for (const KeySpec& k : key_table())
    if (!values.count(k.name) && k.default_value[0] != '=') {
      std::set<std::string> none;
      const auto d =
          TomlReader(std::string("x = ") + k.default_value, "built-in default").read(none);
      values[k.name] = convert_raw("built-in default", k, d.at(0).value);
    }
  for (const KeySpec& k : key_table())
    if (!values.count(k.name)) values[k.name] = values.at(k.default_value + 1);
  // Where a key came from, for a message about it: FILE:LINE, --set, or the file.
  const auto at = [&](const std::string& name) {
    const auto it = where.find(name);
    return it == where.end() ? origin : it->second;
  };

  Scene s;
  auto real = [&](const char* n) { return std::get<double>(values.at(n)); };
  auto integer = [&](const char* n) { return std::get<std::int64_t>(values.at(n)); };
  s.stages = std::get<std::vector<std::string>>(values.at("stages"));
  s.particles = {integer("particles.count"), integer("particles.seed"),
                 real("particles.radius_min"), real("particles.radius_max"),
                 real("particles.density")};
  s.material = {real("material.young_modulus"), real("material.stiffness_ratio"),
                real("material.friction_deg"), real("material.compaction_friction_deg")};
  s.engine = {real("engine.damping"), real("engine.timestep_safety"), real("engine.skin_ratio"),
              std::get<Vec3>(values.at("engine.gravity")), integer("engine.max_steps")};
  s.generation = {real("generation.solid_fraction")};
  s.compaction = {real("compaction.stress"), real("compaction.strain_rate")};
  s.equilibrium = {real("equilibrium.stress_tolerance"), real("equilibrium.unbalanced_threshold"),
                   integer("equilibrium.max_steps"), integer("equilibrium.check_interval")};
  s.loading = {real("loading.confinement"),         real("loading.strain_rate"),
               real("loading.max_axial_strain"),    real("loading.servo_gain"),
               real("loading.servo_integral_gain"), real("loading.servo_speed_factor")};
  s.output = {integer("output.series_interval"), real("output.snapshot_strain_interval"),
              std::get<bool>(values.at("output.vtk")),
              std::get<std::string>(values.at("output.state_file")),
              real("output.progress_interval")};

  s.capillary.enabled = seen.count("capillary") > 0;
  for (const std::string& g : given) s.capillary.enabled |= g.rfind("capillary.", 0) == 0;
  s.capillary.suction = real("capillary.suction");
  s.capillary.surface_tension = real("capillary.surface_tension");
  s.capillary.contact_angle_deg = real("capillary.contact_angle_deg");
  s.capillary.branch = std::get<std::string>(values.at("capillary.branch"));
  s.capillary.model = std::get<std::string>(values.at("capillary.model"));
  s.capillary.table_refinement = real("capillary.table_refinement");
  s.capillary.detect_fusion = std::get<std::string>(values.at("capillary.fusion")) == "detect";
  s.capillary.path = std::get<std::vector<double>>(values.at("capillary.path"));
  const auto& log_range = std::get<std::vector<double>>(values.at("capillary.path_log"));
  if (!log_range.empty()) {
    const std::string shown =
        to_toml(*find_key("capillary.path_log"), values.at("capillary.path_log"));
    if (log_range.size() != 3 || log_range[2] < 2 || log_range[2] != std::floor(log_range[2]) ||
        log_range[2] > 1000)
      throw SceneError(at("capillary.path_log") + ": key 'capillary.path_log' = '" + shown +
                       "' is invalid: allowed: [start, end, levels] with start, end > 0 Pa and "
                       "levels an integer in [2, 1000]");
    if (!s.capillary.path.empty())
      throw SceneError(
          at("capillary.path_log") +
          ": keys 'capillary.path' and 'capillary.path_log' are both given: allowed: one of them");
    const int levels = int(log_range[2]);
    for (int i = 0; i < levels; ++i)
      s.capillary.path.push_back(log_range[0] *
                                 std::pow(log_range[1] / log_range[0], double(i) / (levels - 1)));
  }
  const bool wants_wet = std::find(s.stages.begin(), s.stages.end(), "wet") != s.stages.end();
  const bool wants_path =
      std::find(s.stages.begin(), s.stages.end(), "suction_path") != s.stages.end();
  if ((wants_wet || wants_path) && !s.capillary.enabled)
    throw SceneError(
        at("stages") +
        ": key 'stages' asks for a wet stage but the scene has no [capillary] section: allowed: "
        "add [capillary] with at least 'suction'");
  if (wants_wet && !given.count("capillary.suction"))
    throw SceneError(at("stages") + ": key 'capillary.suction' is missing: allowed: the 'wet' "
                                    "stage needs a suction in [0, 1e9] Pa");
  if (wants_path && s.capillary.path.empty())
    throw SceneError(
        at("stages") +
        ": key 'capillary.path' is empty: allowed: the 'suction_path' stage needs capillary.path "
        "(a list of suctions, Pa) or capillary.path_log");

  if (s.particles.radius_max < s.particles.radius_min)
    throw SceneError(at("particles.radius_max") + ": key 'particles.radius_max' = '" +
                     format_number(s.particles.radius_max) +
                     "' is invalid: allowed: a number ≥ particles.radius_min (" +
                     format_number(s.particles.radius_min) + ")");
  if (s.particles.radius_max > 10.0 * s.particles.radius_min * 1.0000001)
    throw SceneError(at("particles.radius_max") + ": key 'particles.radius_max' = '" +
                     format_number(s.particles.radius_max) +
                     "' is invalid: allowed: at most 10 × particles.radius_min (" +
                     format_number(s.particles.radius_min) + "; size ratio ≤ 10)");
  if (std::find(s.stages.begin(), s.stages.end(), "generate") != s.stages.end())
    check_cloud(s, origin);

  // The effective scene, every key explicit, in table order.
  std::ostringstream text;
  text << "# effective scene (" << origin << (overrides.empty() ? "" : " + overrides") << ")\n";
  for (const auto& [name, times] : set_count)
    if (times > 1)
      text << "# --set " << name << " given " << times << " times: the last ("
           << to_toml(*find_key(name), values.at(name)) << ") is used\n";
  std::string section;
  for (const KeySpec& k : key_table()) {
    const std::string full = k.name;
    const auto dot = full.find('.');
    const std::string sec = dot == std::string::npos ? "" : full.substr(0, dot);
    if (sec != section) {
      text << "\n[" << sec << "]\n";
      section = sec;
    }
    text << (dot == std::string::npos ? full : full.substr(dot + 1)) << " = "
         << to_toml(k, values.at(k.name)) << "\n";
  }
  s.text = text.str();
  return s;
}

Scene load_scene(const std::string& path, const std::vector<std::string>& overrides) {
  // A directory opens as a stream that reads nothing (an empty scene that would run), and a
  // device may read without end: only regular files and pipes (a scene made by a command)
  // are read, and at most kMaxSceneBytes of them.
  const std::string allowed = "allowed: a scene file (TOML) of at most " +
                              std::to_string(kMaxSceneBytes) + " bytes (1 MiB)";
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (std::filesystem::is_directory(status))
    throw SceneError("scene file '" + path + "' is a directory: " + allowed);
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status) &&
      !std::filesystem::is_fifo(status))
    throw SceneError("scene file '" + path +
                     "' is not a regular file (a device or a socket): " + allowed);
  std::ifstream f(path, std::ios::binary);
  if (!f) throw SceneError("scene file '" + path + "' cannot be read");
  std::string text(kMaxSceneBytes + 1, '\0');
  f.read(text.data(), std::streamsize(text.size()));
  if (f.bad()) throw SceneError("scene file '" + path + "' cannot be read");
  text.resize(std::size_t(f.gcount()));
  if (text.size() > kMaxSceneBytes)
    throw SceneError("scene file '" + path + "' is larger than " + std::to_string(kMaxSceneBytes) +
                     " bytes: " + allowed);
  return parse_scene(text, path, overrides);
}

namespace {
// One row of the key reference as text, shared by the Markdown and the plain renderings.
struct KeyRow {
  std::string name, type, units, default_value, allowed, meaning;
  bool default_is_key = false; // default_value names another key ("same as" it)
};

std::vector<KeyRow> key_rows() {
  std::vector<KeyRow> rows;
  for (const KeySpec& k : key_table()) {
    const std::string def = k.default_value;
    const bool is_key = def[0] == '=';
    rows.push_back({k.name, type_name(k.type), k.units, is_key ? def.substr(1) : def, range_text(k),
                    k.doc, is_key});
  }
  return rows;
}
} // namespace

std::string scene_keys_markdown() {
  std::ostringstream s;
  s << "| key | type | units | default | allowed | meaning |\n|---|---|---|---|---|---|\n";
  for (const KeyRow& r : key_rows()) {
    const std::string def =
        r.default_is_key ? "same as `" + r.default_value + "`" : "`" + r.default_value + "`";
    s << "| `" << r.name << "` | " << r.type << " | " << r.units << " | " << def << " | "
      << r.allowed << " | " << r.meaning << " |\n";
  }
  return s.str();
}

// One block per key, its fields labelled and aligned: the meaning and the allowed range run
// long, so columns side by side would not fit a terminal's width.
std::string scene_keys_text() {
  std::ostringstream s;
  bool first = true;
  for (const KeyRow& r : key_rows()) {
    if (!first) s << "\n";
    first = false;
    s << r.name << "\n"
      << "  type     " << r.type << "\n"
      << "  units    " << r.units << "\n"
      << "  default  " << (r.default_is_key ? "same as " : "") << r.default_value << "\n"
      << "  allowed  " << r.allowed << "\n"
      << "  meaning  " << r.meaning << "\n";
  }
  return s.str();
}

} // namespace pendular::io
