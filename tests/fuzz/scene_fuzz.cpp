// Scene fuzz test: a few thousand seeded mutations of
// valid scenes fed to `pendular-solve run`. Each case must either run (exit 0, run.h5, no
// .part) or be refused with exit status 2 and a message naming the mutated key (for syntax
// errors and truncation: the file and the line), before creating the output directory.
// A run that fails (exit 1) must leave no run.h5 (run.failed.h5 is allowed); it is counted
// as "failed" and listed, since a valid scene that fails is worth a look. Crashes (signals,
// other exit codes) and hangs (per-case timeout) are violations.
//
// Deterministic: the mutator draws from its own splitmix64 generator (std distributions
// are implementation-defined), so a seed names the same cases on every machine. The key
// table (names, types, ranges) is read from `pendular-solve keys --markdown`, so new keys
// are fuzzed without touching this file.
//
// Each case runs the pendular-solve command line (app::solve_main, what its main() calls) in
// a forked copy of this driver, so that a case costs milliseconds rather than the
// executable's ~60 ms of shared-library loading; --exec runs the executable itself
// (tests/fuzz/CMakeLists.txt registers both). A per-case timeout (SIGKILL to the child)
// catches hangs.
//
// Accepted scenes end quickly: every case runs with --set particles.count=<small> and
// --set engine.max_steps=<small>. A value in the file is still parsed and validated
// (overrides replace it only afterwards), so the mutation is tested; it is only the valid
// values of those two keys that do not get to run. Three cases in four also run with
// --set output.vtk=false (the VTK files cost more than the tiny run).
//
//   scene_fuzz --scene A.toml [--scene B.toml ...] [--exec --solve PATH] [--cases 3000] [--seed 1]
//              [--timeout 20] [--work DIR] [--keep DIR] [--verbose]
#include "app/cli.hpp"
#include "io/scene.hpp"
#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <poll.h>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace fs = std::filesystem;

namespace {

// ---- Deterministic random numbers. ----
struct Rng {
  std::uint64_t s;
  std::uint64_t next() {
    std::uint64_t z = (s += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  std::size_t below(std::size_t n) { return n ? std::size_t(next() % n) : 0; }
  double unit() { return double(next() >> 11) * 0x1.0p-53; }
  template <class T> const T& pick(const std::vector<T>& v) { return v[below(v.size())]; }
};

// ---- The key table, from `pendular-solve keys --markdown`. ----
struct Key {
  std::string name, section, leaf, type, allowed;
  double min = -INFINITY, max = INFINITY;
  bool min_open = false, max_open = false, bounded = false;
  std::vector<std::string> choices;
};

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  const auto e = s.find_last_not_of(" \t\r\n");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, sep)) out.push_back(item);
  return out;
}

std::string read_command(const std::string& cmd) {
  std::string out;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return out;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  ::pclose(p);
  return out;
}

std::vector<Key> read_keys(const std::string& solve) {
  std::vector<Key> keys;
  std::istringstream in(solve.empty() ? pendular::io::scene_keys_markdown()
                                      : read_command("'" + solve + "' keys --markdown"));
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("| `", 0) != 0) continue;
    const auto cols = split(line, '|'); // "", key, type, units, default, allowed, meaning
    if (cols.size() < 7) continue;
    Key k;
    k.name = trim(cols[1]);
    k.name = k.name.substr(1, k.name.size() - 2);
    const auto dot = k.name.find('.');
    k.section = dot == std::string::npos ? "" : k.name.substr(0, dot);
    k.leaf = dot == std::string::npos ? k.name : k.name.substr(dot + 1);
    k.type = trim(cols[2]);
    k.allowed = trim(cols[5]);
    const auto brace = k.allowed.find("one of {");
    if (brace != std::string::npos) {
      const auto end = k.allowed.find('}', brace);
      for (auto& c : split(k.allowed.substr(brace + 8, end - brace - 8), ','))
        k.choices.push_back(trim(c));
    }
    const auto in_pos = k.allowed.rfind(" in ");
    if (in_pos != std::string::npos && brace == std::string::npos) {
      const std::string r = k.allowed.substr(in_pos + 4);
      const auto comma = r.find(", ");
      if (comma != std::string::npos && r.size() > 4) {
        k.min_open = r[0] == '(';
        k.max_open = r.back() == ')';
        k.min = std::strtod(r.substr(1, comma - 1).c_str(), nullptr);
        k.max = std::strtod(r.substr(comma + 2, r.size() - comma - 3).c_str(), nullptr);
        k.bounded = true;
      }
    }
    keys.push_back(k);
  }
  return keys;
}

bool is_integer(const Key& k) {
  return k.type == "an integer";
}
bool is_real(const Key& k) {
  return k.type == "a finite number";
}
bool is_bool(const Key& k) {
  return k.type == "true or false";
}
bool is_string(const Key& k) {
  return k.type == "a string";
}
bool is_name_list(const Key& k) {
  return k.type == "a list of names";
}
bool is_vec3(const Key& k) {
  return k.type == "a list of 3 numbers";
}
bool is_real_list(const Key& k) {
  return k.type == "a list of numbers";
}
bool is_numeric(const Key& k) {
  return is_integer(k) || is_real(k) || is_vec3(k) || is_real_list(k);
}

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}
std::string integer_text(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.0f", v);
  return buf;
}

// ---- A scene as lines, with the position of every key and section. ----
struct SceneText {
  std::vector<std::string> lines;

  static SceneText of(const std::string& text) {
    SceneText s;
    std::istringstream in(text);
    std::string l;
    while (std::getline(in, l)) s.lines.push_back(l);
    return s;
  }
  std::string str() const {
    std::string out;
    for (const auto& l : lines) out += l + "\n";
    return out;
  }
  static std::string header_of(const std::string& line) {
    const std::string t = trim(line);
    if (t.size() > 2 && t[0] == '[' && t.find(']') != std::string::npos && t[1] != '[')
      return trim(t.substr(1, t.find(']') - 1));
    return "";
  }
  // Line index of the section header (-1: none); the top level is section "".
  int section_line(const std::string& section) const {
    for (std::size_t i = 0; i < lines.size(); ++i)
      if (header_of(lines[i]) == section) return int(i);
    return -1;
  }
  // [begin, end) of the lines of `section` (the top level: before the first header).
  std::pair<int, int> section_range(const std::string& section) const {
    int begin = 0;
    if (!section.empty()) {
      begin = section_line(section);
      if (begin < 0) return {-1, -1};
    }
    int end = int(lines.size());
    for (int i = begin + (section.empty() ? 0 : 1); i < int(lines.size()); ++i)
      if (!header_of(lines[i]).empty()) {
        end = i;
        break;
      }
    return {begin, end};
  }
  int key_line(const Key& k) const {
    const auto [b, e] = section_range(k.section);
    if (b < 0) return -1;
    for (int i = b; i < e; ++i) {
      const std::string t = trim(lines[i]);
      if (t.rfind(k.leaf, 0) == 0 && trim(t.substr(k.leaf.size())).rfind('=', 0) == 0) return i;
    }
    return -1;
  }
  std::vector<std::string> sections() const {
    std::vector<std::string> out;
    for (const auto& l : lines)
      if (!header_of(l).empty()) out.push_back(header_of(l));
    return out;
  }
  /// Sets key = value (raw TOML text), adding the line (and the section) if needed.
  void set(const Key& k, const std::string& value) {
    const int i = key_line(k);
    if (i >= 0) {
      lines[i] = k.leaf + " = " + value;
      return;
    }
    if (k.section.empty()) {
      lines.insert(lines.begin(), k.leaf + " = " + value);
      return;
    }
    int h = section_line(k.section);
    if (h < 0) {
      lines.push_back("[" + k.section + "]");
      h = int(lines.size()) - 1;
    }
    lines.insert(lines.begin() + h + 1, k.leaf + " = " + value);
  }
};

// ---- Mutations. ----
enum Kind {
  wrong_type,
  out_of_range,
  extreme,
  nan_inf,
  missing,
  duplicated,
  unknown_key,
  truncated,
  syntax,
  set_override,
  kKinds
};
const char* kind_name(int k) {
  static const char* names[] = {"wrong_type", "out_of_range", "extreme",     "nan_inf",
                                "missing",    "duplicated",   "unknown_key", "truncated",
                                "syntax",     "set_override"};
  return names[k];
}

/// What a case must do when refused; `must_refuse` when acceptance is itself a bug.
struct Case {
  int kind;
  std::string text;                 // scene file contents
  std::vector<std::string> sets;    // extra --set arguments (before the fixed ones)
  std::vector<std::string> needles; // refusal message must contain one of these
  bool needs_line = false;          // ... and "FILE:LINE"
  bool must_refuse = false;
  std::string what; // description for the report
};

std::string list_of(const std::string& elem, std::size_t n) {
  std::string s = "[";
  for (std::size_t i = 0; i < n; ++i) s += (i ? ", " : "") + elem;
  return s + "]";
}

std::vector<std::string> wrong_type_values(const Key& k) {
  if (is_integer(k))
    return {"1.5",  "\"12\"", "true", "[1, 2]", "abc",  "1e3",
            "0x10", "12abc",  "'7'",  "--3",    "\"\"", "1 2"};
  if (is_real(k))
    return {"\"0.5\"", "true", "[0.5]", "abc",   "1.0.0", "--1",
            "1e",      "1,5",  "'0.3'", "0.5 m", "e5",    "."};
  if (is_bool(k)) return {"1", "\"true\"", "yes", "[true]", "TRUE", "on", "0", "'false'"};
  if (is_string(k)) return {"12", "true", "[\"a\"]", "[]", "1.5", "\"\""};
  if (is_name_list(k))
    return {"\"generate\"", "1", "[1, 2]", "[]", "true", "[\"generate\", 3]", "generate"};
  if (is_vec3(k))
    return {"[0, 0]",        "[0, 0, 0, 0]", "0",    "[\"a\", 0, 0]",
            "\"[0, 0, 0]\"", "[]",           "true", "[0, 0, x]"};
  if (is_real_list(k)) return {"[\"a\"]", "[[1]]", "true", "[1e3, abc]", "\"1e3\""};
  return {"abc"};
}

std::vector<std::string> out_of_range_values(const Key& k, Rng& rng) {
  std::vector<std::string> v;
  if (!k.choices.empty()) {
    if (is_name_list(k))
      return {"[\"generate\", \"dance\"]", "[\"Generate\"]", "[\"generate\", \"\"]"};
    return {"\"" + k.choices[0] + "x\"",
            "\"" + std::string(1, char(std::toupper(k.choices[0][0]))) + k.choices[0].substr(1) +
                "\"",
            "\"none\""};
  }
  if (!k.bounded) return v;
  auto scalar = [&](double x) { return is_integer(k) ? integer_text(x) : num(x); };
  const double span = std::isfinite(k.max - k.min) ? k.max - k.min : 1.0;
  if (std::isfinite(k.min)) {
    if (k.min_open) v.push_back(scalar(k.min));
    v.push_back(scalar(is_integer(k) ? k.min - 1 : k.min - (0.01 + rng.unit()) * span));
    v.push_back(scalar(-1e6 - std::abs(k.min) * 10));
  }
  if (std::isfinite(k.max)) {
    if (k.max_open) v.push_back(scalar(k.max));
    // (an integer bound near 2^63 needs more than +1 to leave it in double arithmetic)
    v.push_back(scalar(is_integer(k) ? k.max + std::max(1.0, 1e-3 * k.max)
                                     : k.max + (0.01 + rng.unit()) * span));
    v.push_back(scalar(k.max * 10 + 1e6));
  }
  if (is_vec3(k)) {
    std::vector<std::string> out;
    for (const auto& s : v) out.push_back("[0, " + s + ", 0]");
    return out;
  }
  if (is_real_list(k)) {
    std::vector<std::string> out;
    for (const auto& s : v) out.push_back("[1e3, " + s + "]");
    return out;
  }
  return v;
}

std::vector<std::string> extreme_values(const Key& k) {
  if (is_integer(k))
    return {"9223372036854775807",
            "-9223372036854775808",
            "9223372036854775808",
            "99999999999999999999999",
            "0",
            "-0",
            "+1",
            "1_000",
            "00001",
            std::string(400, '9')};
  if (is_real(k))
    return {"5e-324",
            "1e-300",
            "2.2250738585072014e-308",
            "1e308",
            "1.7976931348623157e308",
            "-0.0",
            "0",
            "1e-310",
            "0." + std::string(1000, '0') + "1",
            std::string(500, '9'),
            "1e+3",
            "+0.5",
            "0.1e1",
            "3",
            "1e-10",
            "1e-6",
            "0.05"};
  if (is_bool(k)) return {"true", "false"};
  if (is_string(k))
    return {"\"" + std::string(20000, 'a') + "\"", "\"x\"", "\"a b\"", "\"\\\"\"", "\"é\""};
  if (is_name_list(k))
    return {list_of("\"generate\"", 3), "[\"generate\"]", "[\"generate\", \"save_state\"]",
            "[\"generate\", \"compact\", \"compact\", \"compact\"]",
            "[\"generate\"," + std::string(2000, ' ') + "\"compact\"]"};
  if (is_vec3(k))
    return {"[1e6, -1e6, 1e6]", "[5e-324, 0, -0]", "[0,0,0]", "[ 0 , 0 , -9.81 ]",
            "[1e-300, 1e-300, 1e-300]"};
  if (is_real_list(k)) return {list_of("1e3", 10000), "[5e-324]", "[1e9]", "[1e9, 1e-300]", "[]"};
  return {};
}

std::vector<std::string> non_finite_values(const Key& k) {
  const std::vector<std::string> base = {"nan",  "+nan", "-nan",     "NaN",   "inf",    "+inf",
                                         "-inf", "Inf",  "infinity", "1e999", "-1e999", "nan(0x1)"};
  if (is_vec3(k)) {
    std::vector<std::string> out;
    for (const auto& b : base) out.push_back("[0, 0, " + b + "]");
    return out;
  }
  if (is_real_list(k)) {
    std::vector<std::string> out;
    for (const auto& b : base) out.push_back("[1e3, " + b + "]");
    return out;
  }
  return base;
}

std::string misspell(const std::string& leaf, Rng& rng) {
  std::string s = leaf;
  switch (rng.below(5)) {
  case 0:
    if (s.size() > 2) {
      const std::size_t i = rng.below(s.size() - 1);
      if (s[i] != s[i + 1]) {
        std::swap(s[i], s[i + 1]);
        break;
      }
    }
    s += "s";
    break;
  case 1:
    s.erase(rng.below(s.size()), 1);
    break;
  case 2:
    s += "_x";
    break;
  case 3:
    s[0] = char(std::toupper(s[0]));
    break;
  default:
    s.insert(rng.below(s.size() + 1), 1, char('a' + rng.below(26)));
  }
  return s == leaf ? leaf + "2" : s;
}

Case make_case(int kind, const std::string& base_text, const std::vector<Key>& keys, Rng& rng) {
  SceneText sc = SceneText::of(base_text);
  Case c;
  c.kind = kind;
  const Key* key = &keys[rng.below(keys.size())];
  auto set_value = [&](const std::string& v) {
    sc.set(*key, v);
    c.needles = {key->name};
    c.what = key->name + " = " + (v.size() > 60 ? v.substr(0, 60) + "..." : v);
  };
  switch (kind) {
  case wrong_type:
    set_value(rng.pick(wrong_type_values(*key)));
    c.must_refuse = true;
    break;
  case out_of_range: {
    std::vector<const Key*> ranged;
    for (const auto& k : keys)
      if (k.bounded || !k.choices.empty()) ranged.push_back(&k);
    key = ranged[rng.below(ranged.size())];
    if (key->name == "particles.radius_max" && rng.below(3) == 0) {
      // The cross-key rules: radius_max ≥ radius_min and a size ratio ≤ 10.
      sc.set(*key, rng.below(2) ? "1e-5" : "1e-3");
      sc.set(keys[0], "[\"generate\"]");
      for (const auto& k : keys)
        if (k.name == "particles.radius_min") sc.set(k, "2e-5");
      c.needles = {key->name};
      c.what = "particles.radius_max vs radius_min = 2e-5";
    } else {
      set_value(rng.pick(out_of_range_values(*key, rng)));
    }
    c.must_refuse = true;
    break;
  }
  case extreme: {
    const auto v = extreme_values(*key);
    if (v.empty()) return make_case(wrong_type, base_text, keys, rng);
    set_value(rng.pick(v));
    // Refusal is fine here (e.g. an integer that overflows), but must name the key or, for
    // a cross-key rule, the other key.
    if (key->section == "particles") c.needles = {"particles."};
    break;
  }
  case nan_inf: {
    std::vector<const Key*> numeric;
    for (const auto& k : keys)
      if (is_numeric(k)) numeric.push_back(&k);
    key = numeric[rng.below(numeric.size())];
    set_value(rng.pick(non_finite_values(*key)));
    c.must_refuse = true;
    break;
  }
  case missing: {
    const auto secs = sc.sections();
    const int what = int(rng.below(3));
    if (secs.empty() || what == 0) { // one key line removed: its default applies
      std::vector<int> key_lines;
      for (const auto& k : keys)
        if (sc.key_line(k) >= 0) key_lines.push_back(sc.key_line(k));
      if (key_lines.empty()) break;
      const int i = key_lines[rng.below(key_lines.size())];
      c.what = "removed line '" + sc.lines[i] + "'";
      sc.lines.erase(sc.lines.begin() + i);
    } else if (what == 1) { // a whole section removed: defaults apply
      const std::string s = secs[rng.below(secs.size())];
      const auto [b, e] = sc.section_range(s);
      sc.lines.erase(sc.lines.begin() + b, sc.lines.begin() + e);
      c.what = "removed section [" + s + "]";
    } else { // only the header removed: its keys fall into the section above
      const std::string s = secs[rng.below(secs.size())];
      const auto [b, e] = sc.section_range(s);
      std::string first_leaf;
      for (int i = b + 1; i < e && first_leaf.empty(); ++i) {
        const std::string t = trim(sc.lines[i]);
        if (!t.empty() && t[0] != '#' && t.find('=') != std::string::npos)
          first_leaf = trim(t.substr(0, t.find('=')));
      }
      sc.lines.erase(sc.lines.begin() + b);
      c.what = "removed header [" + s + "]";
      if (!first_leaf.empty()) {
        c.needles = {first_leaf};
        c.must_refuse = true; // a key of one section is unknown in another
      }
    }
    break;
  }
  case duplicated: {
    const auto secs = sc.sections();
    const int what = int(rng.below(3));
    if (!secs.empty() && what == 0) { // a section twice
      const std::string s = secs[rng.below(secs.size())];
      const auto [b, e] = sc.section_range(s);
      std::vector<std::string> block(sc.lines.begin() + b, sc.lines.begin() + e);
      sc.lines.insert(sc.lines.end(), block.begin(), block.end());
      c.needles = {"[" + s + "]"};
      c.what = "section [" + s + "] twice";
    } else if (what == 1) { // a key line twice (the same or another value)
      std::vector<const Key*> present;
      for (const auto& k : keys)
        if (sc.key_line(k) >= 0) present.push_back(&k);
      if (present.empty()) break;
      key = present[rng.below(present.size())];
      const int i = sc.key_line(*key);
      sc.lines.insert(sc.lines.begin() + i + 1, sc.lines[i]);
      c.needles = {key->name};
      c.what = key->name + " twice";
    } else { // the same key as a dotted top-level key and in its section
      std::vector<const Key*> present;
      for (const auto& k : keys)
        if (sc.key_line(k) >= 0 && !k.section.empty()) present.push_back(&k);
      if (present.empty()) break;
      key = present[rng.below(present.size())];
      std::string line = trim(sc.lines[sc.key_line(*key)]);
      sc.lines.insert(sc.lines.begin(), key->section + "." + line);
      c.needles = {key->name};
      c.what = key->name + " twice (dotted and in its section)";
    }
    c.must_refuse = true;
    break;
  }
  case unknown_key: {
    const int what = int(rng.below(4));
    std::string full;
    if (what == 0 || what == 1) { // a misspelt key in its section
      std::string leaf = misspell(key->leaf, rng);
      full = key->section.empty() ? leaf : key->section + "." + leaf;
      if (key->section.empty())
        sc.lines.insert(sc.lines.begin(), leaf + " = 1");
      else {
        Key fake = *key;
        fake.leaf = leaf;
        fake.name = full;
        sc.set(fake, "1");
      }
    } else if (what == 2) { // a misspelt section
      const std::string sec = misspell(key->section.empty() ? "particles" : key->section, rng);
      sc.lines.push_back("[" + sec + "]");
      sc.lines.push_back("count = 10");
      full = sec + ".count";
    } else { // an unknown top-level key or a nested section
      if (rng.below(2)) {
        full = "comment";
        sc.lines.insert(sc.lines.begin(), "comment = \"a scene\"");
      } else {
        sc.lines.push_back("[particles.extra]");
        sc.lines.push_back("count = 3");
        full = "particles.extra.count";
      }
    }
    c.needles = {full};
    c.what = "unknown key " + full;
    c.must_refuse = true;
    break;
  }
  case truncated: {
    const std::string t = sc.str();
    const std::size_t at = t.empty() ? 0 : rng.below(t.size());
    c.text = t.substr(0, at);
    c.needs_line = true;
    c.what = "truncated at byte " + std::to_string(at) + " of " + std::to_string(t.size());
    return c;
  }
  case syntax: {
    struct Bad {
      std::string line;
      bool refuse;
    };
    const std::vector<Bad> bad = {
        {"garbage", true},
        {"= 5", true},
        {"[particles", true},
        {"particles]", true},
        {"seed = \"unterminated", true},
        {"gravity = [1, 2", true},
        {"[[particles]]", true},
        {"seed = {a = 1}", true},
        {std::string("\x01\xff\xfe", 3), true},
        {"ab", true},
        {"seed = 5 6", true},
        {"seed == 5", true},
        {"[]", true},
        {"seed = 1 # a comment", false},
        {"   # only a comment", false},
        {"", false},
        {"\t", false},
        {"[ particles ]", false},
    };
    const Bad& b = bad[rng.below(bad.size())];
    std::string text;
    if (rng.below(8) == 0) { // whole-file encodings
      text = sc.str();
      if (rng.below(2)) {
        std::string crlf;
        for (char ch : text) crlf += ch == '\n' ? std::string("\r\n") : std::string(1, ch);
        c.text = crlf;
        c.what = "CRLF line ends";
      } else {
        c.text = "\xEF\xBB\xBF" + text;
        c.what = "UTF-8 byte order mark";
      }
      c.needs_line = true;
      return c;
    }
    // Put the line in [particles] (added if missing) or at the top.
    int h = sc.section_line("particles");
    if (h < 0) {
      sc.lines.push_back("[particles]");
      h = int(sc.lines.size()) - 1;
    }
    const int at = rng.below(2) ? h + 1 : 0;
    sc.lines.insert(sc.lines.begin() + at, b.line);
    c.needs_line = true;
    c.must_refuse = b.refuse;
    c.what = "line '" + b.line + "' inserted at line " + std::to_string(at + 1);
    if (b.refuse && b.line.find("seed") != std::string::npos) c.needles = {"seed"};
    if (b.refuse && b.line.find("gravity") != std::string::npos) c.needles = {"gravity"};
    break;
  }
  case set_override: {
    const std::vector<std::string> bad = {"",
                                          "=5",
                                          key->name,
                                          key->name + "=",
                                          "nosuch.key=1",
                                          key->name + "x=1",
                                          " =1",
                                          "." + key->leaf + "=1"};
    const std::size_t pick = rng.below(bad.size() + 3);
    if (pick < bad.size()) {
      c.sets = {bad[pick]};
      c.needles = {"--set"};
      c.what = "--set '" + bad[pick] + "'";
      if (pick == 3 && is_real_list(*key)) { // "key=": an empty list is a valid list
        c.text = sc.str();
        return c;
      }
    } else { // a bad value through --set
      std::vector<std::string> v = wrong_type_values(*key);
      for (auto& s : non_finite_values(*key)) v.push_back(s);
      for (auto& s : out_of_range_values(*key, rng)) v.push_back(s);
      std::string value = rng.pick(v);
      // The command line takes unquoted strings; a quoted valid string is not an error.
      if ((is_string(*key) || is_name_list(*key)) && value.find('"') != std::string::npos)
        value = "12";
      if (is_string(*key) && !key->choices.empty()) value = "nope";
      if (is_string(*key) && key->choices.empty()) value = "\"\"";
      c.sets = {key->name + "=" + value};
      c.needles = {key->name};
      c.what = "--set " + c.sets[0];
    }
    c.must_refuse = true;
    break;
  }
  default:
    break;
  }
  c.text = sc.str();
  return c;
}

// ---- Running one case. ----
struct Outcome {
  int rc = -1;    // exit status, or -1
  int signal = 0; // terminating signal
  bool timed_out = false;
  double seconds = 0;
  std::string err; // stderr
};

bool g_exec = false; // --exec: run the pendular-solve executable instead of forking

Outcome run(const std::vector<std::string>& argv, double timeout) {
  std::fflush(nullptr);
  std::cout.flush();
  Outcome o;
  int fds[2];
  if (::pipe(fds) != 0) {
    o.err = "pipe failed";
    return o;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    ::dup2(fds[1], 2);
    const int null = ::open("/dev/null", O_RDWR);
    ::dup2(null, 0);
    ::dup2(null, 1);
    ::setenv("OMP_NUM_THREADS", "1", 1);
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    if (g_exec) {
      ::execv(args[0], args.data());
      std::_Exit(127);
    }
    // In-process: exactly what the executable's main() does, without its start-up (~60 ms
    // of shared-library loading per case). Streams are flushed, then _exit: the library
    // shutdown of a real exit is exercised by fuzz.scene_exec.
    const int rc = pendular::app::solve_main(int(args.size()) - 1, args.data());
    std::cout.flush();
    std::cerr.flush();
    std::fflush(nullptr);
    ::_exit(rc);
  }
  ::close(fds[1]);
  char buf[4096];
  bool open = true;
  while (open) {
    const double left =
        timeout - std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (left <= 0) {
      o.timed_out = true;
      ::kill(pid, SIGKILL); // the child this process started, by its id
      break;
    }
    pollfd p{fds[0], POLLIN, 0};
    const int r = ::poll(&p, 1, int(std::ceil(left * 1000)));
    if (r < 0 && errno == EINTR) continue;
    if (r > 0) {
      const ssize_t n = ::read(fds[0], buf, sizeof buf);
      if (n > 0) {
        if (o.err.size() < 100000) o.err.append(buf, std::size_t(n));
      } else {
        open = false;
      }
    }
  }
  ::close(fds[0]);
  int status = 0;
  // stderr closed: the child is exiting; a wait within the time limit.
  while (true) {
    const pid_t w = ::waitpid(pid, &status, o.timed_out ? 0 : WNOHANG);
    if (w == pid) break;
    if (w < 0 && errno != EINTR) break;
    const double used =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!o.timed_out && used > timeout) {
      o.timed_out = true;
      ::kill(pid, SIGKILL);
      continue;
    }
    ::usleep(500);
  }
  o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (WIFEXITED(status)) o.rc = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) o.signal = WTERMSIG(status);
  return o;
}

struct Tally {
  int cases = 0, accepted = 0, refused = 0, failed = 0, violations = 0;
  double seconds = 0;
};

} // namespace

int main(int argc, char** argv) {
  std::string solve, work, keep;
  std::vector<std::string> scenes;
  long cases = 3000;
  std::uint64_t seed = 1;
  double timeout = 20.0;
  bool verbose = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << "scene_fuzz: " << a << " needs a value\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--solve")
      solve = next();
    else if (a == "--scene")
      scenes.push_back(next());
    else if (a == "--cases")
      cases = std::stol(next());
    else if (a == "--seed")
      seed = std::stoull(next());
    else if (a == "--timeout")
      timeout = std::stod(next());
    else if (a == "--work")
      work = next();
    else if (a == "--keep")
      keep = next();
    else if (a == "--verbose")
      verbose = true;
    else if (a == "--exec")
      g_exec = true;
    else {
      std::cerr << "scene_fuzz: unknown argument '" << a << "'\n";
      return 2;
    }
  }
  // PENDULAR_FUZZ_CASES caps the count (the sanitizer build, scripts/test-sanitizers.sh).
  if (const char* env = std::getenv("PENDULAR_FUZZ_CASES"); env && *env)
    cases = std::min(cases, std::atol(env));
  if (scenes.empty() || (g_exec && solve.empty())) {
    std::cerr << "usage: scene_fuzz --scene FILE... [--exec --solve PATH] [--cases N] [--seed S] "
                 "[--timeout SEC] [--work DIR] [--keep DIR] [--verbose]\n";
    return 2;
  }
  // Without --exec the command line runs in a forked copy of this process; argv[0] is
  // then only a name.
  solve = g_exec ? fs::absolute(solve).string() : std::string("pendular-solve");
  const std::vector<Key> keys = read_keys(g_exec ? solve : std::string());
  if (keys.size() < 10) {
    std::cerr << "scene_fuzz: could not read the key table from '" << solve << " keys'\n";
    return 2;
  }
  std::vector<std::string> bases;
  for (const auto& s : scenes) {
    std::ifstream f(s);
    if (!f) {
      std::cerr << "scene_fuzz: cannot read scene '" << s << "'\n";
      return 2;
    }
    std::ostringstream b;
    b << f.rdbuf();
    bases.push_back(b.str());
  }
  // A wet variant of the first scene, so that the capillary keys are fuzzed in place.
  bases.push_back(bases[0] + "\n[capillary]\nsuction = 30e3\nbranch = \"drying\"\npath = [40e3, "
                             "50e3]\ntable_refinement = 0.25\n");
  {
    SceneText w = SceneText::of(bases.back());
    w.set(keys[0], "[\"generate\", \"compact\", \"wet\", \"suction_path\"]");
    bases.back() = w.str();
  }

  const bool own_work = work.empty();
  if (own_work) {
    char tmpl[] = "/tmp/pendular-fuzz-XXXXXX";
    if (!::mkdtemp(tmpl)) {
      std::cerr << "scene_fuzz: cannot create a work folder\n";
      return 2;
    }
    work = tmpl;
  }
  fs::create_directories(work);
  if (!keep.empty()) fs::create_directories(keep);

  Rng rng{seed};
  std::array<Tally, kKinds> tally{};
  std::vector<std::string> failed_runs;
  int violations = 0;
  double slowest = 0;
  std::string slowest_what;
  const auto t_start = std::chrono::steady_clock::now();
  for (long n = 0; n < cases; ++n) {
    const int kind = int(n % kKinds); // every kind equally often
    const std::size_t base = rng.below(bases.size());
    Case c = make_case(kind, bases[base], keys, rng);
    char name[64];
    std::snprintf(name, sizeof name, "fuzz-%05ld-%s.toml", n, kind_name(kind));
    const fs::path scene = fs::path(work) / name;
    const fs::path out = fs::path(work) / ("out-" + std::to_string(n));
    {
      std::ofstream f(scene, std::ios::binary);
      f << c.text;
    }
    std::vector<std::string> args = {solve, "run", scene.string(), "--out", out.string(), "-q"};
    for (const auto& s : c.sets) args.insert(args.end(), {"--set", s});
    // At least 30: random sequential addition cannot place 5–15 spheres at the default solid
    // fraction in so small a box (a valid scene that fails, exit 1: docs/validation.md).
    const long small_count = 30 + long(rng.below(20));
    const long small_steps = 2 + long(rng.below(30));
    args.insert(args.end(), {"--set", "particles.count=" + std::to_string(small_count), "--set",
                             "engine.max_steps=" + std::to_string(small_steps)});
    // VTK output in one case out of four (it costs more than the tiny run itself).
    if (rng.below(4) != 0) args.insert(args.end(), {"--set", "output.vtk=false"});
    const Outcome o = run(args, timeout);
    if (o.seconds > slowest) {
      slowest = o.seconds;
      slowest_what = std::string(name) + " (" + c.what + ")";
    }

    std::string problem;
    const bool has_run = fs::exists(out / "run.h5");
    const bool has_part = fs::exists(out / "run.h5.part");
    Tally& t = tally[kind];
    ++t.cases;
    t.seconds += o.seconds;
    if (o.timed_out) {
      problem = "hang: no exit within " + num(timeout) + " s";
    } else if (o.signal) {
      problem = "crash: signal " + std::to_string(o.signal) + " (" + strsignal(o.signal) + ")";
    } else if (o.rc == 0) {
      ++t.accepted;
      if (c.must_refuse)
        problem = "accepted, but this mutation must be refused";
      else if (!has_run)
        problem = "exit 0 without run.h5";
      else if (has_part)
        problem = "exit 0 leaving run.h5.part";
    } else if (o.rc == 1) {
      ++t.failed;
      failed_runs.push_back(std::string(name) + ": " + c.what + ": " + trim(o.err.substr(0, 300)));
      if (c.must_refuse)
        problem = "ran (and failed), but this mutation must be refused (exit 2)";
      else if (has_run)
        problem = "failed run left run.h5";
      else if (!fs::exists(out / "run.failed.h5"))
        problem = "failed run left no run.failed.h5";
    } else if (o.rc == 2) {
      ++t.refused;
      if (fs::exists(out)) problem = "refused, but the output folder was created";
      bool named = c.needles.empty();
      for (const auto& nd : c.needles) named |= o.err.find(nd) != std::string::npos;
      if (c.needs_line && c.needles.empty()) {
        // A refusal of a syntax error or a truncated file names the file and the line,
        // or (a value cut short) the key with its line.
        const std::string at = scene.filename().string() + ":";
        const auto p = o.err.find(at);
        named = p != std::string::npos && p + at.size() < o.err.size() &&
                std::isdigit(static_cast<unsigned char>(o.err[p + at.size()]));
        // A rule between keys (e.g. radius_max ≥ radius_min) names the file and the key.
        named = named || (p != std::string::npos && o.err.find("key '") != std::string::npos);
      }
      if (!named) {
        std::string want;
        for (const auto& nd : c.needles) want += (want.empty() ? "'" : " or '") + nd + "'";
        if (want.empty()) want = "'" + scene.filename().string() + ":LINE'";
        problem = "refusal does not name " + want;
      }
      if (o.err.find("pendular-solve: ") == std::string::npos)
        problem = "refusal without a pendular-solve message";
    } else {
      problem = "unexpected exit status " + std::to_string(o.rc);
    }
    if (!problem.empty()) {
      ++t.violations;
      ++violations;
      std::cout << "VIOLATION " << name << ": " << c.what << ": " << problem
                << "\n  stderr: " << trim(o.err.substr(0, 600)) << "\n";
      if (!keep.empty()) {
        fs::copy_file(scene, fs::path(keep) / name, fs::copy_options::overwrite_existing);
        std::ofstream a(fs::path(keep) / (std::string(name) + ".args"));
        for (const auto& s : args) a << s << "\n";
      }
    } else if (verbose) {
      std::cout << name << ": rc " << o.rc << " " << c.what << " | " << trim(o.err.substr(0, 200))
                << "\n";
    }
    std::error_code ec;
    fs::remove_all(out, ec);
    fs::remove(scene, ec);
  }
  const double total =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();

  std::printf("\nscene fuzz: %ld cases, seed %llu, %zu base scenes (+1 wet variant), %.1f s "
              "(slowest case %.2f s: %s)\n",
              cases, static_cast<unsigned long long>(seed), scenes.size(), total, slowest,
              slowest_what.c_str());
  std::printf("| mutation | cases | accepted (0) | failed (1) | refused (2) | violations | s |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  Tally sum;
  for (int k = 0; k < kKinds; ++k) {
    const Tally& t = tally[k];
    std::printf("| %s | %d | %d | %d | %d | %d | %.1f |\n", kind_name(k), t.cases, t.accepted,
                t.failed, t.refused, t.violations, t.seconds);
    sum.cases += t.cases;
    sum.accepted += t.accepted;
    sum.failed += t.failed;
    sum.refused += t.refused;
    sum.violations += t.violations;
    sum.seconds += t.seconds;
  }
  std::printf("| all | %d | %d | %d | %d | %d | %.1f |\n", sum.cases, sum.accepted, sum.failed,
              sum.refused, sum.violations, sum.seconds);
  if (!failed_runs.empty()) {
    std::printf("\nruns that failed (exit 1):\n");
    for (std::size_t i = 0; i < failed_runs.size() && i < 30; ++i)
      std::printf("  %s\n", failed_runs[i].c_str());
  }
  if (own_work) {
    std::error_code ec;
    fs::remove_all(work, ec);
  }
  return violations == 0 ? 0 : 1;
}
