#include "postproc/tables.hpp"
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace pendular::post {
namespace {

std::string number_text(double v) {
  if (!std::isfinite(v)) return "";
  char s[32];
  std::snprintf(s, sizeof s, "%.10g", v);
  return s;
}

std::string csv_cell(const Cell& c) {
  if (const double* d = std::get_if<double>(&c.value)) return number_text(*d);
  if (const long long* i = std::get_if<long long>(&c.value)) return std::to_string(*i);
  if (const bool* b = std::get_if<bool>(&c.value)) return *b ? "1" : "0";
  const std::string& s = std::get<std::string>(c.value);
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char ch : s) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return q + "\"";
}

std::string json_cell(const Cell& c, int indent) {
  (void)indent;
  if (const double* d = std::get_if<double>(&c.value)) return json_number(*d);
  if (const long long* i = std::get_if<long long>(&c.value)) return std::to_string(*i);
  if (const bool* b = std::get_if<bool>(&c.value)) return *b ? "true" : "false";
  return json_string(std::get<std::string>(c.value));
}

} // namespace

std::vector<std::string> names(const Record& r) {
  std::vector<std::string> out;
  for (const auto& [name, cell] : r) out.push_back(name);
  return out;
}

std::string csv_text(const std::vector<std::string>& header, const std::vector<Record>& rows) {
  std::string out;
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (i) out += ',';
    out += header[i];
  }
  out += "\n";
  for (const Record& r : rows) {
    if (names(r) != header) throw std::logic_error("CSV record does not match its table header");
    for (std::size_t i = 0; i < r.size(); ++i) {
      if (i) out += ',';
      out += csv_cell(r[i].second);
    }
    out += "\n";
  }
  return out;
}

std::string aligned_text(const std::vector<std::string>& header,
                         const std::vector<std::vector<std::string>>& rows,
                         const std::vector<bool>& flush_right) {
  const std::size_t n = header.size();
  if (flush_right.size() != n) throw std::logic_error("text table: one alignment per column");
  // Characters, not bytes: a UTF-8 continuation byte (10xxxxxx) starts no character.
  const auto width = [](const std::string& s) {
    std::size_t w = 0;
    for (unsigned char c : s) w += (c & 0xC0) != 0x80;
    return w;
  };
  std::vector<std::size_t> widths(n);
  for (std::size_t i = 0; i < n; ++i) widths[i] = width(header[i]);
  for (const std::vector<std::string>& r : rows) {
    if (r.size() != n) throw std::logic_error("text table: a row does not match its header");
    for (std::size_t i = 0; i < n; ++i) widths[i] = std::max(widths[i], width(r[i]));
  }
  std::string out;
  const auto line = [&](const std::vector<std::string>& cells) {
    std::string l;
    for (std::size_t i = 0; i < n; ++i) {
      const std::string pad(widths[i] - width(cells[i]), ' ');
      if (i) l += "  ";
      l += flush_right[i] ? pad + cells[i] : cells[i] + pad;
    }
    out += l.substr(0, l.find_last_not_of(' ') + 1) + "\n";
  };
  line(header);
  for (const std::vector<std::string>& r : rows) line(r);
  return out;
}

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    switch (c) {
    case '"':
      out += "\\\"";
      break;
    case '\\':
      out += "\\\\";
      break;
    case '\n':
      out += "\\n";
      break;
    case '\r':
      out += "\\r";
      break;
    case '\t':
      out += "\\t";
      break;
    case '\b':
      out += "\\b";
      break;
    case '\f':
      out += "\\f";
      break;
    default:
      if (c < 0x20) {
        char u[8];
        std::snprintf(u, sizeof u, "\\u%04x", c);
        out += u;
      } else {
        out += char(c); // UTF-8 passes through unchanged
      }
    }
  }
  return out + "\"";
}

std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";
  char s[32];
  std::snprintf(s, sizeof s, "%.17g", v); // round-trips a double
  return s;
}

std::string json_object(const Record& r, int indent) {
  const std::string pad(std::size_t(indent + 2), ' ');
  std::string out = "{";
  for (std::size_t i = 0; i < r.size(); ++i)
    out +=
        (i ? ",\n" : "\n") + pad + json_string(r[i].first) + ": " + json_cell(r[i].second, indent);
  return out + "\n" + std::string(std::size_t(indent), ' ') + "}";
}

void write_atomically(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path part = path.string() + ".part";
  {
    std::ofstream f(part, std::ios::binary | std::ios::trunc);
    if (!f) throw std::runtime_error("cannot write '" + part.string() + "'");
    f << text;
    f.flush();
    if (!f) throw std::runtime_error("cannot write '" + part.string() + "' (disk full?)");
  }
  std::error_code ec;
  std::filesystem::rename(part, path, ec);
  if (ec)
    throw std::runtime_error("cannot rename '" + part.string() + "' to '" + path.string() +
                             "': " + ec.message());
}

void create_output_dir(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create '" + dir.string() + "': " + ec.message());
}

void TableSet::add(const std::string& table, Record r) {
  if (!headers_.count(table)) headers_[table] = names(r);
  rows_[table].push_back(std::move(r));
}

void TableSet::declare(const std::string& table, std::vector<std::string> header) {
  if (headers_.count(table) && headers_.at(table) != header)
    throw std::logic_error("table " + table + ": header out of step with its declared form");
  headers_.emplace(table, std::move(header));
}

const std::vector<Record>& TableSet::rows(const std::string& table) const {
  static const std::vector<Record> none;
  const auto it = rows_.find(table);
  return it == rows_.end() ? none : it->second;
}

std::string TableSet::csv(const std::string& table) const {
  const auto it = headers_.find(table);
  if (it == headers_.end()) throw std::logic_error("table " + table + " has no header");
  return csv_text(it->second, rows(table));
}

std::vector<std::string> TableSet::table_names() const {
  std::vector<std::string> out;
  for (const auto& [name, header] : headers_) out.push_back(name);
  return out;
}

} // namespace pendular::post
