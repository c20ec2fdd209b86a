// The engine behind validate_config(), also used by check_schema() to test a schema's defaults.
// Internal to sfc_manifest. It assumes the schema passed check_schema().
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "sfc/manifest/diagnostic.hpp"

namespace sfc::manifest::detail {

class ConfigValidator {
 public:
  // `subject` turns a path ("" for the root, "filter.window", "points[2]") into the start of a message
  // ("module 'stats' config 'filter.window'"); `root_name` names the root inside constraints.
  // `json_strict`: the node came from to_yaml(), so only quoted scalars are strings (JSON keeps 1 and
  // "1" apart; a manifest's plain scalars are text that the schema interprets).
  ConfigValidator(std::string file, std::function<std::string(const std::string&)> subject, std::string root_name,
                  bool json_strict = false)
      : file_(std::move(file)), subject_(std::move(subject)), root_name_(std::move(root_name)),
        json_strict_(json_strict) {}

  // Validates and converts; problems accumulate in diagnostics(). `at` is used for nodes without a mark.
  nlohmann::json validate(const YAML::Node& node, const nlohmann::json& schema, const std::string& path,
                          const Location& at);
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  nlohmann::json convert(const YAML::Node& node, const nlohmann::json& schema, const std::string& path,
                         const Location& at, bool& ok);
  nlohmann::json validate_object(const YAML::Node& node, const nlohmann::json& schema, const std::string& path,
                                 const Location& at);
  nlohmann::json validate_array(const YAML::Node& node, const nlohmann::json& schema, const std::string& path,
                                const Location& at);
  void check_number(const YAML::Node& node, const nlohmann::json& value, const nlohmann::json& schema,
                    const std::string& path, const Location& at);
  void check_string(const nlohmann::json& value, const nlohmann::json& schema, const std::string& path,
                    const Location& at);
  void check_enum(const nlohmann::json& value, const nlohmann::json& schema, const std::string& path,
                  const Location& at);
  std::string name_of(const std::string& path) const { return path.empty() ? root_name_ : path; }
  void error(const Location& at, std::string message) { diagnostics_.push_back({at, std::move(message)}); }

  std::string file_;
  std::function<std::string(const std::string&)> subject_;
  std::string root_name_;
  bool json_strict_;
  std::vector<Diagnostic> diagnostics_;
};

// The schema's defaults for an absent value: its "default" with nested defaults filled in, or, for an
// object without "default" and without "required" keys, an object of its properties' defaults when
// there are any. Null when there is nothing to fill in.
nlohmann::json default_for(const nlohmann::json& schema);

// A JSON value as a YAML node that converts back to the same value (strings are tagged as quoted).
YAML::Node to_yaml(const nlohmann::json& value);

}  // namespace sfc::manifest::detail
