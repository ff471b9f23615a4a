// Reading a scenario file (sim/scenario.cpp, sim/scenario_effects.cpp): a YAML reader whose
// every error names the file and the YAML path of the problem (ScenarioError).
#pragma once

#include <yaml-cpp/yaml.h>

#include <set>
#include <string>
#include <vector>

#include "sim/scenario.hpp"

namespace sgraphs::sim::scenario_parsing {

// Every message starts with the file and the YAML path of the problem.
class Parser {
 public:
  explicit Parser(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw ScenarioError(source_ + ": " + where + ": " + what);
  }

  void checkKeys(const YAML::Node& node, const std::string& where,
                 const std::set<std::string>& allowed) const {
    if (!node.IsMap()) fail(where, "expected a mapping");
    for (const auto& kv : node) {
      if (!kv.first.IsScalar()) fail(where, "a key must be a plain name");
      const auto key = kv.first.as<std::string>();
      if (!allowed.count(key)) fail(where, "unknown key '" + key + "'");
    }
  }

  YAML::Node require(const YAML::Node& node, const std::string& key, const std::string& where) const {
    if (!node[key]) fail(where, "missing key '" + key + "'");
    return node[key];
  }

  template <typename T>
  T get(const YAML::Node& node, const std::string& key, const std::string& where) const {
    const YAML::Node value = require(node, key, where);
    return as<T>(value, where + "." + key);
  }

  template <typename T>
  T getOr(const YAML::Node& node, const std::string& key, const std::string& where, T fallback) const {
    if (!node[key]) return fallback;
    return as<T>(node[key], where + "." + key);
  }

  template <typename T>
  T as(const YAML::Node& value, const std::string& where) const {
    try {
      return value.as<T>();
    } catch (const YAML::Exception&) {
      fail(where, "has the wrong type");
    }
  }

  Eigen::Vector2d vec2(const YAML::Node& node, const std::string& key, const std::string& where) const {
    const auto v = get<std::vector<double>>(node, key, where);
    if (v.size() != 2) fail(where + "." + key, "expected [x, y]");
    return {v[0], v[1]};
  }

  double positive(const YAML::Node& node, const std::string& key, const std::string& where,
                  double fallback) const {
    const double v = getOr<double>(node, key, where, fallback);
    if (!(v > 0.0)) fail(where + "." + key, "must be positive");
    return v;
  }

 private:
  std::string source_;
};

Side parseSide(const Parser& p, const std::string& text, const std::string& where);
// The `effects:` section; `s` is the scenario parsed so far (spaces, building, octree).
EffectsSpec parseEffects(const Parser& p, const YAML::Node& node, const Scenario& s);

}  // namespace sgraphs::sim::scenario_parsing
