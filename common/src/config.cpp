#include "centibots/common/config.hpp"

#include <fstream>

namespace centibots {

std::string ConfigErrors::to_string() const {
  std::string out;
  for (const auto& e : errors_) {
    if (!out.empty()) out += '\n';
    out += e.path + ": " + e.message;
  }
  return out;
}

ConfigReader::ConfigReader(YAML::Node node, std::string path, ConfigErrors& errors)
    : node_(std::move(node)), path_(std::move(path)), errors_(&errors) {
  if (node_ && !node_.IsNull() && !node_.IsMap()) {
    errors_->add(path_.empty() ? "(top level)" : path_, "expected a mapping of keys");
    node_ = YAML::Node();
  }
}

ConfigReader::ConfigReader(ConfigReader&& other) noexcept
    : node_(other.node_), path_(std::move(other.path_)), errors_(other.errors_),
      known_(std::move(other.known_)) {
  other.moved_from_ = true;
}

ConfigReader::~ConfigReader() {
  if (!moved_from_) report_unknown_keys();
}

YAML::Node ConfigReader::take(const std::string& key) {
  known_.insert(key);
  if (!node_ || !node_.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  const YAML::Node& const_node = node_;
  return const_node[key];
}

ConfigReader ConfigReader::child(const std::string& key) {
  YAML::Node n = take(key);
  return ConfigReader(n ? n : YAML::Node(), path_of(key), *errors_);
}

std::string ConfigReader::scalar_text(const YAML::Node& n) {
  if (n.IsScalar()) return n.Scalar();
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

void ConfigReader::report_unknown_keys() {
  if (!node_ || !node_.IsMap()) return;
  for (const auto& kv : node_) {
    const auto key = kv.first.as<std::string>("");
    if (!known_.contains(key)) errors_->add(path_of(key), "unknown key");
  }
}

std::optional<std::string> apply_override(YAML::Node& root, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    return "--set expects key.path=value, got '" + assignment + "'";
  }
  const std::string key = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  YAML::Node value;
  try {
    value = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    return "--set " + key + ": value is not valid YAML: " + e.msg;
  }
  if (!root || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  // Walk with explicit node copies: yaml-cpp nodes are handles, so assigning through a copy
  // writes into the tree.
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const auto dot = key.find('.', start);
    parts.push_back(key.substr(start, dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  for (const auto& p : parts) {
    if (p.empty()) return "--set " + key + ": empty path component";
  }
  std::vector<YAML::Node> chain{root};
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    YAML::Node next = chain.back()[parts[i]];
    if (!next.IsDefined() || next.IsNull()) {
      chain.back()[parts[i]] = YAML::Node(YAML::NodeType::Map);
      next = chain.back()[parts[i]];
    } else if (!next.IsMap()) {
      return "--set " + key + ": '" + parts[i] + "' is not a mapping";
    }
    chain.push_back(next);
  }
  chain.back()[parts.back()] = value;
  return std::nullopt;
}

std::optional<YAML::Node> load_yaml_file(const std::string& path, std::string& error) {
  std::ifstream in(path);
  if (!in) {
    error = path + ": cannot open file";
    return std::nullopt;
  }
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::ParserException& e) {
    error = path + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
            ": malformed YAML: " + e.msg;
  } catch (const YAML::Exception& e) {
    error = path + ": " + e.what();
  }
  return std::nullopt;
}

}  // namespace centibots
