#pragma once
// Reads keys back from the effective scene a run stores in its `scene` attribute
// (docs/file-formats.md): the TOML the solver wrote itself, every key explicit, one
// `key = value` per line under `[section]` headers. This is not a general TOML parser; it
// reads that written form (scalars, quoted strings, one-line arrays, comments) and
// refuses anything else by name, so post-processing does not link the solver's scene code.
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace pendular::post {

class SceneText {
public:
  /// `origin` names the text in messages (e.g. "'runs/a/run.h5' attribute 'scene'").
  SceneText(const std::string& text, std::string origin);

  bool has_section(const std::string& section) const;
  bool has(const std::string& key) const { return values_.count(key) > 0; } // "section.key"
  /// Throws InputError naming the key when it is missing or not of the asked type.
  double number(const std::string& key) const;
  std::string string(const std::string& key) const;
  std::vector<std::string> string_list(const std::string& key) const;
  /// Every key ("section.key") with its value text as written.
  const std::map<std::string, std::string>& values() const { return values_; }

private:
  const std::string& raw(const std::string& key) const;
  std::string origin_;
  std::map<std::string, std::string> values_; // "section.key" → value text as written
  std::vector<std::string> sections_;
};

} // namespace pendular::post
