// Config parsing: defaults, file and override precedence, and a clear message per bad key.
#include "agent/daemon/config.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace sgraphs::agent {
namespace {

AgentConfig mustLoad(const std::vector<std::string>& docs, const std::vector<std::string>& sets = {}) {
  auto result = loadConfigFromText(docs, sets);
  EXPECT_TRUE(result.config.has_value()) << result.error;
  return result.config.value_or(AgentConfig{});
}

std::string mustFail(const std::vector<std::string>& docs, const std::vector<std::string>& sets = {}) {
  auto result = loadConfigFromText(docs, sets);
  EXPECT_FALSE(result.config.has_value());
  return result.error;
}

TEST(Config, DefaultsFileMatchesStructDefaults) {
  // configs/agent.yaml lists every key; it must agree with the defaults written in code.
  const AgentConfig from_file = mustLoad({});
  const AgentConfig in_code;
  EXPECT_EQ(from_file.agent.name, in_code.agent.name);
  EXPECT_EQ(from_file.agent.linger_s, in_code.agent.linger_s);
  EXPECT_EQ(from_file.agent.status_period_s, in_code.agent.status_period_s);
  EXPECT_EQ(from_file.input.type, in_code.input.type);
  EXPECT_EQ(from_file.input.scenario, in_code.input.scenario);
  EXPECT_EQ(from_file.input.rate, in_code.input.rate);
  EXPECT_EQ(from_file.dds.domain_id, in_code.dds.domain_id);
  EXPECT_EQ(from_file.dds.shared_memory, in_code.dds.shared_memory);
  EXPECT_EQ(from_file.dds.multicast, in_code.dds.multicast);
  EXPECT_EQ(from_file.dds.interfaces, in_code.dds.interfaces);
  EXPECT_EQ(from_file.dds.liveliness_lease_s, in_code.dds.liveliness_lease_s);
  EXPECT_EQ(from_file.dds.bulk_bytes_per_s, in_code.dds.bulk_bytes_per_s);
  EXPECT_EQ(from_file.dds.max_instances, in_code.dds.max_instances);
  EXPECT_EQ(from_file.limits.max_geometry_points, in_code.limits.max_geometry_points);
  EXPECT_EQ(from_file.output.dir, in_code.output.dir);
  EXPECT_EQ(from_file.log.level, in_code.log.level);
  EXPECT_EQ(from_file.synthetic.rooms, in_code.synthetic.rooms);
  EXPECT_EQ(from_file.input.start_unix_s, in_code.input.start_unix_s);
  EXPECT_EQ(from_file.publish.angle_deg, in_code.publish.angle_deg);
  EXPECT_EQ(from_file.publish.distance_m, in_code.publish.distance_m);
  EXPECT_EQ(from_file.publish.extent_m, in_code.publish.extent_m);
  EXPECT_EQ(from_file.publish.descriptor_keyframes, in_code.publish.descriptor_keyframes);
  EXPECT_EQ(from_file.publish.descriptor_shift_m, in_code.publish.descriptor_shift_m);
  EXPECT_EQ(from_file.publish.broker_period_s, in_code.publish.broker_period_s);
  EXPECT_EQ(from_file.publish.room_keyframe_voxel_m, in_code.publish.room_keyframe_voxel_m);
  EXPECT_EQ(from_file.slam.keyframer.min_distance_m, in_code.slam.keyframer.min_distance_m);
  EXPECT_EQ(from_file.slam.keyframer.min_angle_deg, in_code.slam.keyframer.min_angle_deg);
  EXPECT_EQ(from_file.slam.planes.voxel_m, in_code.slam.planes.voxel_m);
  EXPECT_EQ(from_file.slam.planes.ransac_distance_m, in_code.slam.planes.ransac_distance_m);
  EXPECT_EQ(from_file.slam.rooms.min_room_width_m, in_code.slam.rooms.min_room_width_m);
  EXPECT_EQ(from_file.slam.rooms.min_corridor_width_m, in_code.slam.rooms.min_corridor_width_m);
  EXPECT_EQ(from_file.slam.backend.window_keyframes, in_code.slam.backend.window_keyframes);
  EXPECT_EQ(from_file.slam.backend.full_every_keyframes, in_code.slam.backend.full_every_keyframes);
  EXPECT_EQ(from_file.slam.backend.asynchronous, in_code.slam.backend.asynchronous);
  EXPECT_EQ(from_file.broker.descriptor_threshold, in_code.broker.descriptor_threshold);
  EXPECT_EQ(from_file.broker.candidates_per_room, in_code.broker.candidates_per_room);
  EXPECT_EQ(from_file.broker.max_fitness, in_code.broker.max_fitness);
  EXPECT_EQ(from_file.broker.min_inlier_ratio, in_code.broker.min_inlier_ratio);
  EXPECT_EQ(from_file.broker.geometry_voxel_m, in_code.broker.geometry_voxel_m);
  EXPECT_EQ(from_file.broker.max_geometry_bytes, in_code.broker.max_geometry_bytes);
  EXPECT_EQ(from_file.broker.consistency_translation_m, in_code.broker.consistency_translation_m);
  EXPECT_EQ(from_file.broker.consistency_rotation_deg, in_code.broker.consistency_rotation_deg);
  // The default keeps DDS on loopback: nothing leaves the host unless configured.
  EXPECT_EQ(from_file.dds.interfaces, std::vector<std::string>{"127.0.0.1"});
}

TEST(Config, FileThenOverridesTakePrecedence) {
  const AgentConfig c = mustLoad({"agent: {name: alpha}\ndds: {domain_id: 5, shared_memory: false}\n"},
                                 {"dds.domain_id=9", "dds.initial_peers=[198.18.0.2, 198.18.0.3]"});
  EXPECT_EQ(c.agent.name, "alpha");
  EXPECT_EQ(c.dds.domain_id, 9);
  EXPECT_FALSE(c.dds.shared_memory);
  EXPECT_EQ(c.dds.initial_peers, (std::vector<std::string>{"198.18.0.2", "198.18.0.3"}));
  EXPECT_TRUE(c.dds.multicast);  // untouched keys keep their defaults
}

TEST(Config, LaterDocumentsOverrideEarlierOnes) {
  const AgentConfig c = mustLoad({"input: {rate: 4}", "input: {rate: 0}"});
  EXPECT_EQ(c.input.rate, 0.0);
}

TEST(Config, UnknownKeyInFileIsNamed) {
  EXPECT_EQ(mustFail({"dds:\n  domian_id: 3\n"}), "document 1: unknown key 'dds.domian_id'");
}

TEST(Config, UnknownKeyInOverrideIsNamed) {
  EXPECT_EQ(mustFail({}, {"agent.nmae=x"}), "--set: unknown key 'agent.nmae'");
}

TEST(Config, WrongTypeIsNamed) {
  EXPECT_EQ(mustFail({"dds: {domain_id: seven}"}),
            "document 1: dds.domain_id: expected an integer, got 'seven'");
  EXPECT_EQ(mustFail({}, {"dds.shared_memory=maybe"}),
            "--set dds.shared_memory: expected a boolean, got 'maybe'");
  EXPECT_EQ(mustFail({"dds: {interfaces: 127.0.0.1}"}),
            "document 1: dds.interfaces: expected a list of strings");
  EXPECT_EQ(mustFail({"input: {seed: -3}"}),
            "document 1: input.seed: expected a non-negative integer, got '-3'");
  EXPECT_EQ(mustFail({"agent: 3"}), "document 1: unknown key 'agent'");
}

TEST(Config, BadValuesAreNamed) {
  EXPECT_EQ(mustFail({}, {"dds.domain_id=300"}), "dds.domain_id: must be in 0..232");
  EXPECT_EQ(mustFail({}, {"input.type=rosbag"}), "input.type: must be none, sim or dataset");
  EXPECT_EQ(mustFail({}, {"input.type=dataset"}), "input.path: required when input.type is dataset");
  EXPECT_EQ(mustFail({}, {"input.rate=-1"}), "input.rate: must be >= 0 (0 = as fast as possible)");
  EXPECT_EQ(mustFail({}, {"dds.multicast=false"}),
            "dds.initial_peers: required when dds.multicast is false (no way to find peers)");
  EXPECT_EQ(mustFail({}, {"dds.liveliness_lease_s=1.2"}),
            "dds.liveliness_lease_s: must be at least 1.5 x agent.status_period_s");
  EXPECT_EQ(mustFail({}, {"log.level=loud"}),
            "log.level: must be trace, debug, info, warn, error or off");
}

TEST(Config, MalformedInputIsAnError) {
  EXPECT_NE(mustFail({"dds: [unclosed"}).find("YAML error at line 1"), std::string::npos);
  EXPECT_EQ(mustFail({}, {"dds.domain_id"}), "--set dds.domain_id: expected key=value");
  EXPECT_EQ(mustFail({"- a\n- b\n"}), "document 1: expected a mapping of config keys");
}

TEST(Config, MissingFileIsNamed) {
  const auto result = loadConfig("/nonexistent/agent.yaml", {});
  EXPECT_FALSE(result.config);
  EXPECT_EQ(result.error, "/nonexistent/agent.yaml: cannot open config file");
}

TEST(Config, ShippedConfigsLoad) {
  const std::filesystem::path configs = std::filesystem::path(SGRAPHS_SOURCE_DIR) / "configs";
  std::vector<std::filesystem::path> files{configs / "agent.yaml"};
  for (const auto& entry : std::filesystem::directory_iterator(configs / "examples")) {
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  }
  for (const auto& dir : {"docker"}) {
    const auto path = std::filesystem::path(SGRAPHS_SOURCE_DIR) / dir / "agent.yaml";
    if (std::filesystem::exists(path)) files.push_back(path);
  }
  EXPECT_GE(files.size(), 4u);
  for (const auto& file : files) {
    // Compose services name their robot on the command line.
    const bool compose = file.parent_path().filename() == "docker";
    const auto result = loadConfig(file.string(), compose ? std::vector<std::string>{"input.robot=a"}
                                                          : std::vector<std::string>{});
    EXPECT_TRUE(result.config) << file << ": " << result.error;
  }
}

}  // namespace
}  // namespace sgraphs::agent
