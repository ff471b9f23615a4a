// Foxglove messages of a Scene: topics and schemas, positions and colours as the Scene has
// them, and every message valid for @foxglove/schemas (the Foxglove project's own JSON Schemas).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "common/viz/foxglove_json.hpp"

namespace sgraphs::viz {
namespace {

using nlohmann::json;

const std::string kClients = std::string(SGRAPHS_SOURCE_DIR) + "/test/viz/clients";

Scene twoAgents() {
  Scene scene;
  scene.frame = mapFrame("a");
  scene.stamp_s = 12.25;
  scene.rooms.push_back({"a", 3, 4, Eigen::Vector3d(1.0, 2.0, 0.0), 4.0, 5.0, 0.0});
  scene.rooms.push_back({"b", 7, 2, Eigen::Vector3d(-3.0, 0.5, 0.0), 10.0, 2.0, M_PI / 2});
  scene.walls.push_back({"a", 11, Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(3, 4, 0), 0.0, 2.4});
  SceneTrajectory path{"a", {}};
  for (int i = 0; i < 3; ++i) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = Eigen::Vector3d(i, 0.5 * i, 0.0);
    path.poses.emplace_back(i * 1.0, T);
  }
  scene.trajectories.push_back(path);
  Eigen::Isometry3d T_a_b = Eigen::Isometry3d::Identity();
  T_a_b.translate(Eigen::Vector3d(5, -1, 0)).rotate(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  scene.transforms.push_back({mapFrame("a"), mapFrame("b"), T_a_b});
  return scene;
}

const json* entityById(const json& update, const std::string& id) {
  for (const auto& e : update["entities"])
    if (e["id"] == id) return &e;
  return nullptr;
}

TEST(FoxgloveJson, ChannelsAndMessagesCoverTheScene) {
  const Scene scene = twoAgents();
  const auto channels = foxgloveChannels(scene);
  ASSERT_EQ(channels.size(), 3u);
  EXPECT_EQ(channels[0].topic, "/a/map/scene");
  EXPECT_EQ(channels[0].schema_name, "foxglove.SceneUpdate");
  EXPECT_EQ(channels[1].topic, "/a/map/trajectory/a");
  EXPECT_EQ(channels[1].schema_name, "foxglove.PosesInFrame");
  EXPECT_EQ(channels[2].topic, "/tf");
  EXPECT_EQ(channels[2].schema_name, "foxglove.FrameTransforms");
  for (const auto& c : channels) {
    EXPECT_EQ(c.schema, foxgloveSchema(c.schema_name));
    EXPECT_EQ(json::parse(c.schema)["title"], c.schema_name);
  }
  EXPECT_TRUE(foxgloveSchema("foxglove.Nothing").empty());

  const auto messages = foxgloveMessages(scene);
  ASSERT_EQ(messages.size(), channels.size());
  for (std::size_t i = 0; i < messages.size(); ++i) {
    EXPECT_EQ(messages[i].topic, channels[i].topic);
    EXPECT_EQ(messages[i].log_time_ns, 12250000000ull);
  }

  const json update = json::parse(messages[0].json);
  const json* rooms_a = entityById(update, "a/rooms");
  const json* rooms_b = entityById(update, "b/rooms");
  const json* walls_a = entityById(update, "a/walls");
  ASSERT_TRUE(rooms_a && rooms_b && walls_a);
  EXPECT_EQ((*rooms_a)["frame_id"], "a/map");
  EXPECT_EQ((*rooms_a)["timestamp"]["sec"], 12);
  EXPECT_EQ((*rooms_a)["timestamp"]["nsec"], 250000000);
  const json& cube = (*rooms_a)["cubes"][0];
  EXPECT_DOUBLE_EQ(cube["pose"]["position"]["x"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(cube["pose"]["position"]["y"].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(cube["size"]["x"].get<double>(), 4.0);
  EXPECT_DOUBLE_EQ(cube["size"]["y"].get<double>(), 5.0);
  EXPECT_NEAR(cube["color"]["r"].get<double>(), agentColour("a").r, 1e-6);
  EXPECT_EQ((*rooms_a)["texts"][0]["text"], "a:3");
  // The corridor turned by 90 degrees: its quaternion is a rotation about z.
  const json& q = (*rooms_b)["cubes"][0]["pose"]["orientation"];
  EXPECT_NEAR(q["z"].get<double>(), std::sin(M_PI / 4), 1e-12);
  EXPECT_NEAR(q["w"].get<double>(), std::cos(M_PI / 4), 1e-12);
  // The wall from (0,0) to (3,4): 5 m long, centred at (1.5, 2, 1.2).
  const json& wall = (*walls_a)["cubes"][0];
  EXPECT_DOUBLE_EQ(wall["size"]["x"].get<double>(), 5.0);
  EXPECT_DOUBLE_EQ(wall["size"]["z"].get<double>(), 2.4);
  EXPECT_DOUBLE_EQ(wall["pose"]["position"]["x"].get<double>(), 1.5);
  EXPECT_DOUBLE_EQ(wall["pose"]["position"]["z"].get<double>(), 1.2);
  ASSERT_EQ(update["deletions"].size(), 1u);
  EXPECT_EQ(update["deletions"][0]["type"], 1);

  const json path = json::parse(messages[1].json);
  ASSERT_EQ(path["poses"].size(), 3u);
  EXPECT_DOUBLE_EQ(path["poses"][2]["position"]["y"].get<double>(), 1.0);

  const json tf = json::parse(messages[2].json)["transforms"][0];
  EXPECT_EQ(tf["parent_frame_id"], "a/map");
  EXPECT_EQ(tf["child_frame_id"], "b/map");
  EXPECT_DOUBLE_EQ(tf["translation"]["x"].get<double>(), 5.0);
  EXPECT_NEAR(tf["rotation"]["z"].get<double>(), std::sin(0.15), 1e-12);
}

TEST(FoxgloveJson, AnEmptySceneStillHasItsSceneChannel) {
  Scene scene;
  scene.frame = mapFrame("c");
  const auto messages = foxgloveMessages(scene);
  ASSERT_EQ(messages.size(), 1u);
  EXPECT_EQ(messages[0].topic, "/c/map/scene");
  EXPECT_TRUE(json::parse(messages[0].json)["entities"].empty());
}

TEST(FoxgloveJson, EveryMessageIsValidForTheFoxgloveSchemas) {
  ASSERT_TRUE(std::filesystem::exists(kClients + "/node_modules/@foxglove/schemas"))
      << "no " << kClients << "/node_modules (scripts/setup runs npm ci there)";
  const auto dir = std::filesystem::temp_directory_path() / ("sgraphs-fxjson-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto input = dir / "messages.tsv", output = dir / "result.json";
  {
    std::ofstream out(input);
    Scene empty;
    empty.frame = mapFrame("c");
    for (const Scene& scene : {twoAgents(), empty}) {
      const auto channels = foxgloveChannels(scene);
      const auto messages = foxgloveMessages(scene);
      for (std::size_t i = 0; i < messages.size(); ++i) out << channels[i].schema_name << '\t' << messages[i].json << '\n';
    }
  }
  const std::string command = "node " + kClients + "/validate_messages.mjs < " + input.string() + " > " + output.string();
  const int status = std::system(command.c_str());
  std::ifstream in(output);
  const json result = json::parse(in, nullptr, false);
  std::filesystem::remove_all(dir);
  ASSERT_FALSE(result.is_discarded()) << command;
  EXPECT_EQ(result["checked"], 4);
  EXPECT_TRUE(result["failures"].empty()) << result.dump(2);
  EXPECT_EQ(status, 0);
}

}  // namespace
}  // namespace sgraphs::viz
