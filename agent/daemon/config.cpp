#include "agent/daemon/config.hpp"

#include <arpa/inet.h>
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>

namespace sgraphs::agent {

namespace {

// One entry per config key: how to read a YAML node into its field. A setter returns "" on
// success or what was wrong with the value.
using Setter = std::function<std::string(const YAML::Node&)>;

template <class T>
std::string typeName();
template <> std::string typeName<bool>() { return "a boolean"; }
template <> std::string typeName<int>() { return "an integer"; }
template <> std::string typeName<std::uint32_t>() { return "a non-negative integer"; }
template <> std::string typeName<std::uint64_t>() { return "a non-negative integer"; }
template <> std::string typeName<double>() { return "a number"; }
template <> std::string typeName<std::string>() { return "a string"; }
template <> std::string typeName<std::vector<std::string>>() { return "a list of strings"; }

template <class T>
Setter bind(T* field) {
  return [field](const YAML::Node& node) -> std::string {
    try {
      if constexpr (std::is_same_v<T, std::vector<std::string>>) {
        if (node.IsNull()) {
          field->clear();
          return "";
        }
        if (!node.IsSequence()) return "expected " + typeName<T>();
        std::vector<std::string> values;
        for (const auto& item : node) {
          if (!item.IsScalar()) return "expected " + typeName<T>();
          values.push_back(item.as<std::string>());
        }
        *field = values;
      } else if constexpr (std::is_same_v<T, std::string>) {
        if (node.IsNull()) {
          field->clear();
          return "";
        }
        if (!node.IsScalar()) return "expected " + typeName<T>();
        *field = node.as<std::string>();
      } else {
        if (!node.IsScalar()) return "expected " + typeName<T>();
        // yaml-cpp converts "-1" to uint64 by wrapping; reject negatives explicitly.
        if constexpr (std::is_unsigned_v<T>) {
          if (!node.Scalar().empty() && node.Scalar()[0] == '-') {
            return "expected " + typeName<T>() + ", got '" + node.Scalar() + "'";
          }
        }
        *field = node.as<T>();
      }
    } catch (const YAML::Exception&) {
      return "expected " + typeName<T>() + ", got '" + (node.IsScalar() ? node.Scalar() : "?") + "'";
    }
    return "";
  };
}

std::map<std::string, Setter> keyTable(AgentConfig& c) {
  return {
      {"agent.name", bind(&c.agent.name)},
      {"agent.linger_s", bind(&c.agent.linger_s)},
      {"agent.status_period_s", bind(&c.agent.status_period_s)},
      {"agent.stats_period_s", bind(&c.agent.stats_period_s)},
      {"input.type", bind(&c.input.type)},
      {"input.scenario", bind(&c.input.scenario)},
      {"input.seed", bind(&c.input.seed)},
      {"input.robot", bind(&c.input.robot)},
      {"input.path", bind(&c.input.path)},
      {"input.rate", bind(&c.input.rate)},
      {"input.start_unix_s", bind(&c.input.start_unix_s)},
      {"publish.angle_deg", bind(&c.publish.angle_deg)},
      {"publish.distance_m", bind(&c.publish.distance_m)},
      {"publish.extent_m", bind(&c.publish.extent_m)},
      {"publish.descriptor_keyframes", bind(&c.publish.descriptor_keyframes)},
      {"publish.descriptor_growth", bind(&c.publish.descriptor_growth)},
      {"publish.descriptor_shift_m", bind(&c.publish.descriptor_shift_m)},
      {"publish.broker_period_s", bind(&c.publish.broker_period_s)},
      {"publish.room_keyframe_voxel_m", bind(&c.publish.room_keyframe_voxel_m)},
      {"fusion.prior_sigma_m", bind(&c.fusion.refine.prior_sigma_m)},
      {"fusion.prior_sigma_deg", bind(&c.fusion.refine.prior_sigma_deg)},
      {"fusion.room_distance_m", bind(&c.fusion.refine.room_distance_m)},
      {"fusion.room_sigma_m", bind(&c.fusion.refine.room_sigma_m)},
      {"fusion.plane_sigma_m", bind(&c.fusion.refine.plane_sigma_m)},
      {"fusion.plane_sigma_deg", bind(&c.fusion.refine.plane_sigma_deg)},
      {"fusion.republish_m", bind(&c.fusion.republish_m)},
      {"fusion.republish_deg", bind(&c.fusion.republish_deg)},
      {"slam.keyframe_distance_m", bind(&c.slam.keyframer.min_distance_m)},
      {"slam.keyframe_angle_deg", bind(&c.slam.keyframer.min_angle_deg)},
      {"slam.voxel_m", bind(&c.slam.planes.voxel_m)},
      {"slam.ransac_distance_m", bind(&c.slam.planes.ransac_distance_m)},
      {"slam.min_room_width_m", bind(&c.slam.rooms.min_room_width_m)},
      {"slam.min_corridor_width_m", bind(&c.slam.rooms.min_corridor_width_m)},
      {"slam.window_keyframes", bind(&c.slam.backend.window_keyframes)},
      {"slam.full_every_keyframes", bind(&c.slam.backend.full_every_keyframes)},
      {"slam.asynchronous", bind(&c.slam.backend.asynchronous)},
      {"broker.descriptor_threshold", bind(&c.broker.descriptor_threshold)},
      {"broker.candidates_per_room", bind(&c.broker.candidates_per_room)},
      {"broker.max_fitness", bind(&c.broker.max_fitness)},
      {"broker.min_inlier_ratio", bind(&c.broker.min_inlier_ratio)},
      {"broker.geometry_voxel_m", bind(&c.broker.geometry_voxel_m)},
      {"broker.geometry_refresh_s", bind(&c.broker.geometry_refresh_s)},
      {"broker.max_geometry_bytes", bind(&c.broker.max_geometry_bytes)},
      {"broker.consistency_translation_m", bind(&c.broker.consistency_translation_m)},
      {"broker.consistency_rotation_deg", bind(&c.broker.consistency_rotation_deg)},
      {"dds.domain_id", bind(&c.dds.domain_id)},
      {"dds.shared_memory", bind(&c.dds.shared_memory)},
      {"dds.multicast", bind(&c.dds.multicast)},
      {"dds.initial_peers", bind(&c.dds.initial_peers)},
      {"dds.discovery_server", bind(&c.dds.discovery_server)},
      {"dds.profiles_file", bind(&c.dds.profiles_file)},
      {"dds.interfaces", bind(&c.dds.interfaces)},
      {"dds.liveliness_lease_s", bind(&c.dds.liveliness_lease_s)},
      {"dds.bulk_bytes_per_s", bind(&c.dds.bulk_bytes_per_s)},
      {"dds.max_instances", bind(&c.dds.max_instances)},
      {"dds.user_multicast", bind(&c.dds.user_multicast)},
      {"security.enabled", bind(&c.security.enabled)},
      {"security.dir", bind(&c.security.dir)},
      {"security.identity_ca", bind(&c.security.identity_ca)},
      {"security.permissions_ca", bind(&c.security.permissions_ca)},
      {"security.governance", bind(&c.security.governance)},
      {"security.certificate", bind(&c.security.certificate)},
      {"security.private_key", bind(&c.security.private_key)},
      {"security.permissions", bind(&c.security.permissions)},
      {"security.partition_key", bind(&c.security.partition_key)},
      {"limits.max_descriptor_cells", bind(&c.limits.max_descriptor_cells)},
      {"limits.max_geometry_points", bind(&c.limits.max_geometry_points)},
      {"limits.max_alignment_rooms", bind(&c.limits.max_alignment_rooms)},
      {"limits.unit_tolerance", bind(&c.limits.unit_tolerance)},
      {"output.dir", bind(&c.output.dir)},
      {"log.level", bind(&c.log.level)},
      {"log.file", bind(&c.log.file)},
      {"synthetic.rooms", bind(&c.synthetic.rooms)},
      {"synthetic.planes", bind(&c.synthetic.planes)},
      {"synthetic.geometry_points", bind(&c.synthetic.geometry_points)},
      {"synthetic.request_geometry", bind(&c.synthetic.request_geometry)},
  };
}

// Applies a YAML tree: maps nest into dotted keys, anything else is a value.
std::string apply(const YAML::Node& node, const std::string& prefix,
                  std::map<std::string, Setter>& table, const std::string& origin) {
  if (node.IsMap()) {
    for (const auto& item : node) {
      if (!item.first.IsScalar()) return origin + ": a key must be a plain name";
      const std::string key = prefix.empty() ? item.first.as<std::string>()
                                             : prefix + "." + item.first.as<std::string>();
      if (auto error = apply(item.second, key, table, origin); !error.empty()) return error;
    }
    return "";
  }
  if (prefix.empty()) return origin + ": expected a mapping of config keys";
  const auto it = table.find(prefix);
  if (it == table.end()) return origin + ": unknown key '" + prefix + "'";
  if (auto error = it->second(node); !error.empty()) {
    return origin + ": " + prefix + ": " + error;
  }
  return "";
}

// Value checks that the types alone do not express.
std::string check(const AgentConfig& c) {
  static const std::set<std::string> kInputs{"none", "sim", "dataset"};
  static const std::set<std::string> kLevels{"trace", "debug", "info", "warn", "error", "off"};
  if (!kInputs.count(c.input.type)) return "input.type: must be none, sim or dataset";
  if (c.input.type == "dataset" && c.input.path.empty()) {
    return "input.path: required when input.type is dataset";
  }
  if (c.input.type == "sim" && c.input.robot.empty()) {
    return "input.robot: required when input.type is sim";
  }
  if (c.input.rate < 0.0) return "input.rate: must be >= 0 (0 = as fast as possible)";
  if (c.dds.domain_id < 0 || c.dds.domain_id > 232) return "dds.domain_id: must be in 0..232";
  if (c.dds.interfaces.empty()) return "dds.interfaces: must name at least one address";
  if (c.dds.liveliness_lease_s <= 0.0) return "dds.liveliness_lease_s: must be > 0";
  if (c.dds.bulk_bytes_per_s <= 0.0) return "dds.bulk_bytes_per_s: must be > 0";
  if (c.dds.max_instances == 0) return "dds.max_instances: must be > 0";
  if (!c.dds.user_multicast.empty()) {
    in_addr group{};
    if (inet_pton(AF_INET, c.dds.user_multicast.c_str(), &group) != 1 ||
        (ntohl(group.s_addr) >> 28) != 0xE) {
      return "dds.user_multicast: must be empty or an IPv4 multicast address (224.0.0.0/4)";
    }
  }
  if (!c.dds.multicast && c.dds.initial_peers.empty() && c.dds.discovery_server.empty()) {
    return "dds.initial_peers: required when dds.multicast is false (no way to find peers)";
  }
  if (c.security.enabled && c.security.dir.empty() &&
      (c.security.identity_ca.empty() || c.security.permissions_ca.empty() || c.security.governance.empty() ||
       c.security.certificate.empty() || c.security.private_key.empty() || c.security.permissions.empty() ||
       c.security.partition_key.empty())) {
    return "security.dir: required when security.enabled is true (or name every security file)";
  }
  if (c.agent.status_period_s <= 0.0) return "agent.status_period_s: must be > 0";
  if (c.dds.liveliness_lease_s < 1.5 * c.agent.status_period_s) {
    // Each status sample renews the lease: a shorter lease would drop live peers.
    return "dds.liveliness_lease_s: must be at least 1.5 x agent.status_period_s";
  }
  if (c.agent.stats_period_s <= 0.0) return "agent.stats_period_s: must be > 0";
  if (!kLevels.count(c.log.level)) return "log.level: must be trace, debug, info, warn, error or off";
  if (c.output.dir.empty()) return "output.dir: must not be empty";
  if (c.publish.broker_period_s <= 0.0) return "publish.broker_period_s: must be > 0";
  if (c.publish.descriptor_keyframes < 1) return "publish.descriptor_keyframes: must be >= 1";
  if (c.publish.descriptor_growth < 0.0) return "publish.descriptor_growth: must be >= 0";
  if (c.slam.keyframer.min_distance_m <= 0.0) return "slam.keyframe_distance_m: must be > 0";
  if (c.publish.room_keyframe_voxel_m <= 0.0) return "publish.room_keyframe_voxel_m: must be > 0";
  if (c.slam.planes.voxel_m <= 0.0) return "slam.voxel_m: must be > 0";
  for (const auto& [key, value] : {std::pair{"fusion.prior_sigma_m", c.fusion.refine.prior_sigma_m},
                                   std::pair{"fusion.prior_sigma_deg", c.fusion.refine.prior_sigma_deg},
                                   std::pair{"fusion.room_distance_m", c.fusion.refine.room_distance_m},
                                   std::pair{"fusion.room_sigma_m", c.fusion.refine.room_sigma_m},
                                   std::pair{"fusion.plane_sigma_m", c.fusion.refine.plane_sigma_m},
                                   std::pair{"fusion.plane_sigma_deg", c.fusion.refine.plane_sigma_deg}}) {
    if (!(value > 0.0)) return std::string(key) + ": must be > 0";
  }
  if (c.broker.descriptor_threshold <= 0.0 || c.broker.descriptor_threshold >= 1.0) {
    return "broker.descriptor_threshold: must be in (0, 1)";
  }
  if (c.broker.min_inlier_ratio < 0.0 || c.broker.min_inlier_ratio > 1.0) {
    return "broker.min_inlier_ratio: must be in [0, 1]";
  }
  if (c.synthetic.rooms < 0 || c.synthetic.planes < 0 || c.synthetic.geometry_points < 0) {
    return "synthetic: counts must be >= 0";
  }
  if (c.synthetic.geometry_points > static_cast<int>(c.limits.max_geometry_points)) {
    return "synthetic.geometry_points: larger than limits.max_geometry_points";
  }
  return "";
}

ConfigResult load(const std::vector<std::pair<std::string, std::string>>& documents,
                  const std::vector<std::string>& overrides) {
  AgentConfig config;
  auto table = keyTable(config);
  auto fail = [](std::string message) { return ConfigResult{std::nullopt, std::move(message)}; };
  for (const auto& [origin, text] : documents) {
    YAML::Node root;
    try {
      root = YAML::Load(text);
    } catch (const YAML::Exception& e) {
      return fail(origin + ": YAML error at line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
    }
    if (root.IsNull()) continue;  // an empty file changes nothing
    if (auto error = apply(root, "", table, origin); !error.empty()) return fail(error);
  }
  for (const auto& item : overrides) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0) {
      return fail("--set " + item + ": expected key=value");
    }
    const std::string key = item.substr(0, eq);
    YAML::Node value;
    try {
      value = YAML::Load(item.substr(eq + 1));
    } catch (const YAML::Exception& e) {
      return fail("--set " + key + ": " + e.msg);
    }
    const auto it = table.find(key);
    if (it == table.end()) return fail("--set: unknown key '" + key + "'");
    if (auto error = it->second(value); !error.empty()) return fail("--set " + key + ": " + error);
  }
  if (auto error = check(config); !error.empty()) return fail(error);
  return ConfigResult{config, ""};
}

}  // namespace

ConfigResult loadConfigFromText(const std::vector<std::string>& documents,
                                const std::vector<std::string>& overrides) {
  std::vector<std::pair<std::string, std::string>> docs{{"defaults", defaultConfigText()}};
  for (std::size_t i = 0; i < documents.size(); ++i) {
    docs.emplace_back("document " + std::to_string(i + 1), documents[i]);
  }
  return load(docs, overrides);
}

ConfigResult loadConfig(const std::string& file, const std::vector<std::string>& overrides) {
  std::vector<std::pair<std::string, std::string>> docs{{"defaults", defaultConfigText()}};
  if (!file.empty()) {
    std::ifstream in(file);
    if (!in) return ConfigResult{std::nullopt, file + ": cannot open config file"};
    std::stringstream text;
    text << in.rdbuf();
    docs.emplace_back(file, text.str());
  }
  return load(docs, overrides);
}

}  // namespace sgraphs::agent
