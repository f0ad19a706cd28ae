#include "postproc/scene_text.hpp"
#include "postproc/errors.hpp"
#include <algorithm>
#include <cstdlib>
#include <sstream>

namespace pendular::post {
namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

// Drops a trailing comment: '#' outside a double-quoted string.
std::string strip_comment(const std::string& line) {
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (quoted && line[i] == '\\')
      ++i; // escaped character inside a string
    else if (line[i] == '"')
      quoted = !quoted;
    else if (!quoted && line[i] == '#')
      return line.substr(0, i);
  }
  return line;
}

// Parses one double-quoted string starting at s[i] (which is '"'); advances i past it.
bool parse_quoted(const std::string& s, std::size_t& i, std::string& out) {
  if (i >= s.size() || s[i] != '"') return false;
  out.clear();
  for (++i; i < s.size(); ++i) {
    if (s[i] == '\\' && i + 1 < s.size()) {
      const char e = s[++i];
      out += e == 'n' ? '\n' : e == 't' ? '\t' : e; // \" \\ and the common escapes
    } else if (s[i] == '"') {
      ++i;
      return true;
    } else {
      out += s[i];
    }
  }
  return false; // unterminated
}

} // namespace

SceneText::SceneText(const std::string& text, std::string origin) : origin_(std::move(origin)) {
  std::istringstream in(text);
  std::string line, section;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string s = trim(strip_comment(line));
    if (s.empty()) continue;
    const std::string where = origin_ + " line " + std::to_string(line_no);
    if (s.front() == '[') {
      if (s.back() != ']' || s.size() < 3)
        throw InputError(where + ": malformed section header '" + s + "'");
      section = trim(s.substr(1, s.size() - 2));
      sections_.push_back(section);
      continue;
    }
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError(where + ": expected 'key = value', found '" + s + "'");
    const std::string key = (section.empty() ? "" : section + ".") + trim(s.substr(0, eq));
    values_[key] = trim(s.substr(eq + 1));
  }
}

bool SceneText::has_section(const std::string& section) const {
  return std::find(sections_.begin(), sections_.end(), section) != sections_.end();
}

const std::string& SceneText::raw(const std::string& key) const {
  const auto it = values_.find(key);
  if (it == values_.end()) throw InputError(origin_ + ": key '" + key + "' is missing");
  return it->second;
}

double SceneText::number(const std::string& key) const {
  const std::string& v = raw(key);
  char* end = nullptr;
  const double x = std::strtod(v.c_str(), &end);
  if (v.empty() || end != v.c_str() + v.size())
    throw InputError(origin_ + ": key '" + key + "' = '" + v + "' is not a number");
  return x;
}

std::string SceneText::string(const std::string& key) const {
  const std::string& v = raw(key);
  std::size_t i = 0;
  std::string out;
  if (!parse_quoted(v, i, out) || i != v.size())
    throw InputError(origin_ + ": key '" + key + "' = '" + v + "' is not a quoted string");
  return out;
}

std::vector<std::string> SceneText::string_list(const std::string& key) const {
  const std::string& v = raw(key);
  const auto bad = [&] {
    return InputError(origin_ + ": key '" + key + "' = '" + v +
                      "' is not a one-line array of quoted strings");
  };
  if (v.size() < 2 || v.front() != '[' || v.back() != ']') throw bad();
  std::vector<std::string> out;
  std::size_t i = 1;
  const auto skip_space = [&] {
    while (i < v.size() && (v[i] == ' ' || v[i] == '\t')) ++i;
  };
  skip_space();
  if (v[i] == ']') return out;
  while (true) {
    skip_space();
    std::string item;
    if (!parse_quoted(v, i, item)) throw bad();
    out.push_back(item);
    skip_space();
    if (i < v.size() && v[i] == ',') {
      ++i;
      skip_space();
      if (v[i] == ']') break; // trailing comma
      continue;
    }
    if (i < v.size() && v[i] == ']') break;
    throw bad();
  }
  if (i + 1 != v.size()) throw bad();
  return out;
}

} // namespace pendular::post
