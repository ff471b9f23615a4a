// FoxgloveView through @foxglove/ws-protocol's own client (test/viz/clients/foxglove_client.mjs):
// the channels of a two-agent Scene with their schemas, every message valid for
// @foxglove/schemas, and the rooms and trajectories as the Scene has them.
#include "tools/foxglove/foxglove_view.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <thread>

namespace sgraphs::foxglove {
namespace {

using nlohmann::json;

const std::string kClients = std::string(SGRAPHS_SOURCE_DIR) + "/test/viz/clients";
constexpr double kTol = 1e-6;

struct ClientRun {
  int exit_code = -1;
  json summary;
  std::string output;
};

// Starts foxglove_client.mjs against the view; finish() waits for its summary.
class NodeClient {
 public:
  NodeClient(int port, const std::string& options) {
    if (!std::filesystem::exists(kClients + "/node_modules/@foxglove/ws-protocol")) {
      throw std::runtime_error(
          "no " + kClients +
          "/node_modules/@foxglove/ws-protocol (scripts/setup runs npm ci there)");
    }
    const std::string command =
        "cd '" + kClients +
        "' && '" SGRAPHS_NODE "' foxglove_client.mjs ws://127.0.0.1:" + std::to_string(port) + " " +
        options + " 2>&1";
    pipe_ = popen(command.c_str(), "r");
    if (pipe_ == nullptr) throw std::runtime_error("cannot run " + command);
  }
  ~NodeClient() {
    if (pipe_ != nullptr) finish();
  }

  ClientRun finish() {
    ClientRun run;
    char buffer[4096];
    std::size_t n = 0;
    while ((n = std::fread(buffer, 1, sizeof buffer, pipe_)) > 0) run.output.append(buffer, n);
    const int status = pclose(pipe_);
    pipe_ = nullptr;
    run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    // The summary is the last line.
    const auto end = run.output.find_last_not_of('\n');
    const auto start = end == std::string::npos ? 0 : run.output.rfind('\n', end);
    const std::string last = run.output.substr(start == std::string::npos ? 0 : start + 1);
    run.summary = json::parse(last, nullptr, false);
    return run;
  }

 private:
  FILE* pipe_ = nullptr;
};

Eigen::Isometry3d at(double x, double y, double yaw) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translate(Eigen::Vector3d(x, y, 0.0)).rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  return T;
}

// Agent `agent`'s own scene: its rooms, walls and trajectory in its map frame.
viz::Scene agentScene(const std::string& agent, double offset) {
  viz::Scene scene;
  scene.frame = viz::mapFrame(agent);
  scene.stamp_s = 20.5 + offset;
  scene.rooms.push_back({agent, 1, 4, Eigen::Vector3d(1.0 + offset, 2.0, 0.0), 4.0, 5.0, 0.0});
  scene.rooms.push_back({agent, 2, 2, Eigen::Vector3d(-3.25, 0.125 * offset, 0.0), 8.0, 2.0, 0.4});
  scene.rooms.push_back({agent, 5, 4, Eigen::Vector3d(7.0, -4.5, 0.0), 3.0, 3.0, -1.2});
  scene.walls.push_back({agent, 9, Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(3, 4, 0), 0.0, 2.4});
  viz::SceneTrajectory path{agent, {}};
  for (int i = 0; i < 4; ++i)
    path.poses.emplace_back(i * 0.5, at(0.5 * i, offset + 0.25 * i, 0.1 * i));
  scene.trajectories.push_back(path);
  return scene;
}

std::vector<viz::Scene> twoAgents() {
  std::vector<viz::Scene> scenes{agentScene("a", 0.0), agentScene("b", 1.5)};
  scenes[0].transforms.push_back({viz::mapFrame("a"), viz::mapFrame("b"), at(5.0, -1.0, 0.3)});
  return scenes;
}

// The cubes of entity `id` in a decoded SceneUpdate.
json cubesOf(const json& update, const std::string& id) {
  for (const auto& e : update["entities"]) {
    if (e["id"] == id) return e["cubes"];
  }
  return json::array();
}

void expectRoomsMatch(const json& update, const viz::Scene& scene, const std::string& agent) {
  const json cubes = cubesOf(update, agent + "/rooms");
  std::vector<const viz::SceneRoom*> rooms;
  for (const auto& r : scene.rooms) {
    if (r.agent == agent) rooms.push_back(&r);
  }
  ASSERT_EQ(cubes.size(), rooms.size()) << update.dump();
  for (std::size_t i = 0; i < rooms.size(); ++i) {
    const json& p = cubes[i]["pose"]["position"];
    EXPECT_NEAR(p["x"].get<double>(), rooms[i]->centre.x(), kTol);
    EXPECT_NEAR(p["y"].get<double>(), rooms[i]->centre.y(), kTol);
    EXPECT_NEAR(p["z"].get<double>(), rooms[i]->centre.z(), kTol);
    EXPECT_NEAR(cubes[i]["size"]["x"].get<double>(), rooms[i]->size_x_m, kTol);
    EXPECT_NEAR(cubes[i]["size"]["y"].get<double>(), rooms[i]->size_y_m, kTol);
  }
}

void expectTrajectoryMatches(const json& poses_in_frame, const viz::Scene& scene) {
  const auto& poses = scene.trajectories.at(0).poses;
  ASSERT_EQ(poses_in_frame["poses"].size(), poses.size());
  EXPECT_EQ(poses_in_frame["frame_id"], scene.frame);
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const json& p = poses_in_frame["poses"][i]["position"];
    EXPECT_NEAR(p["x"].get<double>(), poses[i].second.translation().x(), kTol);
    EXPECT_NEAR(p["y"].get<double>(), poses[i].second.translation().y(), kTol);
  }
}

std::map<std::string, std::string> schemaByTopic(const json& summary) {
  std::map<std::string, std::string> out;
  for (const auto& c : summary["channels"]) out[c["topic"]] = c["schemaName"];
  return out;
}

const std::map<std::string, std::string> kTwoAgentChannels = {
    {"/a/map/scene", "foxglove.SceneUpdate"}, {"/a/map/trajectory/a", "foxglove.PosesInFrame"},
    {"/b/map/scene", "foxglove.SceneUpdate"}, {"/b/map/trajectory/b", "foxglove.PosesInFrame"},
    {"/tf", "foxglove.FrameTransforms"},
};

ViewOptions ephemeral() { return {"127.0.0.1", 0, "test-monitor"}; }

TEST(FoxgloveView, LateClientSeesEveryAgentsMapWithValidMessages) {
  FoxgloveView view(ephemeral());
  const auto scenes = twoAgents();
  view.update(scenes);

  NodeClient client(view.port(),
                    "--seconds 8 --expect-topics /a/map/scene,/a/map/trajectory/a,/b/map/scene,"
                    "/b/map/trajectory/b,/tf");
  const ClientRun run = client.finish();
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const json& s = run.summary;
  EXPECT_EQ(s["serverInfo"]["name"], "test-monitor");
  EXPECT_EQ(schemaByTopic(s), kTwoAgentChannels);
  for (const auto& c : s["channels"]) {
    EXPECT_EQ(c["encoding"], "json");
    EXPECT_EQ(c["schemaEncoding"], "jsonschema");
  }
  EXPECT_EQ(s["failures"], json::array()) << s["failures"].dump();
  EXPECT_EQ(s["statuses"], json::array());

  expectRoomsMatch(s["last"]["/a/map/scene"]["message"], scenes[0], "a");
  expectRoomsMatch(s["last"]["/b/map/scene"]["message"], scenes[1], "b");
  expectTrajectoryMatches(s["last"]["/a/map/trajectory/a"]["message"], scenes[0]);
  expectTrajectoryMatches(s["last"]["/b/map/trajectory/b"]["message"], scenes[1]);
  EXPECT_EQ(s["last"]["/a/map/scene"]["logTimeNs"], std::to_string(20'500'000'000ull));
  const json& tf = s["last"]["/tf"]["message"]["transforms"];
  ASSERT_EQ(tf.size(), 1u);
  EXPECT_EQ(tf[0]["parent_frame_id"], "a/map");
  EXPECT_EQ(tf[0]["child_frame_id"], "b/map");
  EXPECT_NEAR(tf[0]["translation"]["x"].get<double>(), 5.0, kTol);
}

TEST(FoxgloveView, ConnectedClientFollowsUpdatesAndChannelsThatGo) {
  FoxgloveView view(ephemeral());
  view.update(twoAgents());
  NodeClient client(view.port(), "--seconds 6");
  // Wait (bounded) for the client to connect, then move a's rooms and drop agent b.
  for (int i = 0; i < 100 && view.clients() == 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_EQ(view.clients(), 1);
  // Subscribed or not yet, the client gets the newest message of each channel (latched).
  std::vector<viz::Scene> later{agentScene("a", 2.0)};
  view.update(later);

  const ClientRun run = client.finish();
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const json& s = run.summary;
  EXPECT_EQ(s["failures"], json::array()) << s["failures"].dump();
  // b's channels and /tf (no transforms any more) were unadvertised.
  std::set<int> gone(s["unadvertised"].begin(), s["unadvertised"].end());
  std::set<std::string> gone_topics;
  for (const auto& c : s["channels"]) {
    if (gone.count(c["id"].get<int>())) gone_topics.insert(c["topic"]);
  }
  EXPECT_EQ(gone_topics, (std::set<std::string>{"/b/map/scene", "/b/map/trajectory/b", "/tf"}));
  expectRoomsMatch(s["last"]["/a/map/scene"]["message"], later[0], "a");
  expectTrajectoryMatches(s["last"]["/a/map/trajectory/a"]["message"], later[0]);

  // A client after that sees a's channels only.
  NodeClient after(view.port(), "--seconds 8 --expect-topics /a/map/scene,/a/map/trajectory/a");
  const ClientRun second = after.finish();
  ASSERT_EQ(second.exit_code, 0) << second.output;
  EXPECT_EQ(schemaByTopic(second.summary),
            (std::map<std::string, std::string>{{"/a/map/scene", "foxglove.SceneUpdate"},
                                                {"/a/map/trajectory/a", "foxglove.PosesInFrame"}}));
}

// The client's checks themselves: a message that breaks its foxglove schema is reported, and
// an expected topic without messages makes it fail.
TEST(FoxgloveClientScript, ReportsInvalidMessagesAndMissingTopics) {
  FoxgloveServer server(ServerOptions{});
  const ChannelId bad = server.advertise({"/bad/scene", "foxglove.SceneUpdate", "{}"});
  server.publish(bad, 1, R"({"entities": [{"id": 5}]})");
  const ChannelId own = server.advertise({"/own", "test.Own", "{}"});
  server.publish(own, 2, R"({"anything": true})");  // not a foxglove.* schema: not validated

  NodeClient client(server.port(), "--seconds 2 --expect-topics /bad/scene,/own,/never");
  const ClientRun run = client.finish();
  EXPECT_EQ(run.exit_code, 2) << run.output;
  const json& s = run.summary;
  EXPECT_EQ(s["missingTopics"], json::array({"/never"}));
  EXPECT_EQ(s["messages"]["/bad/scene"], 1);
  EXPECT_EQ(s["messages"]["/own"], 1);
  ASSERT_EQ(s["failures"].size(), 1u) << s.dump();
  EXPECT_EQ(s["failures"][0]["topic"], "/bad/scene");
  EXPECT_EQ(s["failures"][0]["schemaName"], "foxglove.SceneUpdate");
}

TEST(FoxgloveClientScript, FailsWithoutAServer) {
  int port = 0;
  { port = FoxgloveServer(ServerOptions{}).port(); }  // a port nobody listens on any more
  NodeClient client(port, "--seconds 2");
  const ClientRun run = client.finish();
  EXPECT_EQ(run.exit_code, 1) << run.output;
  EXPECT_EQ(run.summary["connected"], false);
}

TEST(FoxgloveView, NamesTheAddressWhenThePortIsTaken) {
  FoxgloveView first(ephemeral());
  ViewOptions taken = ephemeral();
  taken.port = first.port();
  try {
    FoxgloveView second(taken);
    FAIL() << "listened twice on one port";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(
                  "foxglove: cannot listen on 127.0.0.1:" + std::to_string(first.port()) + ": ", 0),
              0u)
        << e.what();
  }
}

}  // namespace
}  // namespace sgraphs::foxglove
