#pragma once
// Typed configuration from YAML (STYLE.md, "one typed struct per component").
// Each component reads only its own subtree into a struct whose defaults are its member
// initializers; every problem is collected with its key path, e.g.
//   dispatcher.auction.timeout_s: must be > 0, got -1
// and all of them are reported at once. Unknown keys are errors too (they are usually typos).
#include <yaml-cpp/yaml.h>

#include <functional>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace centibots {

struct ConfigError {
  std::string path;     ///< dotted key path, e.g. "radio.max_frame_bytes"
  std::string message;  ///< what is wrong, e.g. "must be > 0, got -1"
};

class ConfigErrors {
 public:
  void add(std::string path, std::string message) {
    errors_.push_back({std::move(path), std::move(message)});
  }
  [[nodiscard]] bool empty() const { return errors_.empty(); }
  [[nodiscard]] const std::vector<ConfigError>& all() const { return errors_; }
  /// One line per error: "path: message".
  [[nodiscard]] std::string to_string() const;

 private:
  std::vector<ConfigError> errors_;
};

/// Reads one YAML mapping into struct fields, recording type errors and unknown keys.
class ConfigReader {
 public:
  ConfigReader(YAML::Node node, std::string path, ConfigErrors& errors);
  ~ConfigReader();
  ConfigReader(const ConfigReader&) = delete;
  ConfigReader& operator=(const ConfigReader&) = delete;
  ConfigReader(ConfigReader&&) noexcept;
  ConfigReader& operator=(ConfigReader&&) = delete;

  /// Reads `key` into `field` when present; leaves the default otherwise.
  template <class T>
  void get(const std::string& key, T& field) {
    const YAML::Node n = take(key);
    if (!n) return;
    try {
      field = n.as<T>();
    } catch (const YAML::Exception&) {
      errors_->add(path_of(key), "expected " + type_name<T>() + ", got '" + scalar_text(n) + "'");
    }
  }
  template <class T>
  void get(const std::string& key, std::optional<T>& field) {
    const YAML::Node n = take(key);
    if (!n || n.IsNull()) return;
    T value{};
    try {
      value = n.as<T>();
      field = value;
    } catch (const YAML::Exception&) {
      errors_->add(path_of(key), "expected " + type_name<T>() + ", got '" + scalar_text(n) + "'");
    }
  }
  /// Reads one of the listed names into an enum-like field via `parse`.
  template <class E>
  void get_enum(const std::string& key, E& field,
                const std::vector<std::pair<std::string, E>>& names) {
    const YAML::Node n = take(key);
    if (!n) return;
    const std::string text = scalar_text(n);
    for (const auto& [name, value] : names) {
      if (name == text) {
        field = value;
        return;
      }
    }
    std::string allowed;
    for (const auto& [name, value] : names) allowed += (allowed.empty() ? "" : "|") + name;
    errors_->add(path_of(key), "must be one of " + allowed + ", got '" + text + "'");
  }

  /// A nested mapping (an empty one when absent).
  ConfigReader child(const std::string& key);
  /// The raw node of a key (marks it as known); for lists of structs.
  YAML::Node raw(const std::string& key) { return take(key); }

  /// Records an error at `key` when `ok` is false.
  void require(bool ok, const std::string& key, const std::string& message) {
    if (!ok) errors_->add(path_of(key), message);
  }
  [[nodiscard]] std::string path_of(const std::string& key) const {
    return path_.empty() ? key : path_ + "." + key;
  }
  [[nodiscard]] const std::string& path() const { return path_; }
  ConfigErrors& errors() { return *errors_; }

 private:
  YAML::Node take(const std::string& key);
  static std::string scalar_text(const YAML::Node& n);
  template <class T>
  static std::string type_name();
  void report_unknown_keys();

  YAML::Node node_;
  std::string path_;
  ConfigErrors* errors_;
  std::set<std::string> known_;
  bool moved_from_ = false;
};

template <class T>
std::string ConfigReader::type_name() {
  if constexpr (std::is_same_v<T, bool>) return "a boolean";
  else if constexpr (std::is_integral_v<T>) return "an integer";
  else if constexpr (std::is_floating_point_v<T>) return "a number";
  else if constexpr (std::is_same_v<T, std::string>) return "a string";
  else return "a value of the right type";
}

/// Applies `key.path=value` overrides (the --set flag) to a YAML document. The value is
/// parsed as YAML, so numbers, booleans and lists work. Returns an error message or nullopt.
std::optional<std::string> apply_override(YAML::Node& root, const std::string& assignment);

/// Loads a YAML file; nullopt and a message in `error` when missing or malformed.
std::optional<YAML::Node> load_yaml_file(const std::string& path, std::string& error);

}  // namespace centibots
