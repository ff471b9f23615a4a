// Recordings written by writers outside this project (the MCAP project's @mcap/core, Python's
// sqlite3 in the rosbag2 schema) from the simulator's data, played through sgraphs-agent with
// input.type bag, against the same robot through input.type sim: the same map (rooms, walls)
// and the same trajectory error within 1 cm. Then broken recordings: each ends the agent with
// exit 3 and a message naming the file, the topic and what is wrong.
//
// The recordings carry the 10 Hz odometry and the clouds of the simulated run's keyframes only
// (the keyframer picks the same frames from them), Ouster-like float32 x y z intensity +
// uint32 t, with the LiDAR 0.1 m ahead of and 0.3 m above the odometry's base frame.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "test/support/test_domain.hpp"

namespace sgraphs::test {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

const std::string kBin = SGRAPHS_BIN_DIR;
const std::string kSource = SGRAPHS_SOURCE_DIR;
const std::string kWriterDir = kSource + "/test/input/mcap_writer";

int run(const std::string& command, const std::string& log) {
  const int status = std::system((command + " > " + log + " 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct AgentRun {
  int exit_code = -1;
  std::string log;
};

class Recordings : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (!fs::exists(kWriterDir + "/node_modules/@mcap/core")) {
      missing_ = "no " + kWriterDir + "/node_modules/@mcap/core (scripts/setup runs npm ci there)";
      return;
    }
    dir_ = (fs::temp_directory_path() / ("sgraphs-recording-test-" + std::to_string(::getpid()))).string();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    ASSERT_EQ(run(kBin + "/sgraphs-sim export --scenario construction_site --seed 1 --out " + dir_ + "/world",
                  dir_ + "/export.log"), 0) << readText(dir_ + "/export.log");
    fs::remove_all(dir_ + "/world/b");  // robot a only
    sim_ = agent("--set input.type=sim --set input.robot=a", "sim");
    ASSERT_EQ(sim_.exit_code, 0) << sim_.log;
    sim_report_ = evaluate("sim");
    keyframes_ = dir_ + "/sim/trajectory.tum";  // the stamps of the clouds the recordings carry
    const std::string dataset = " --dataset " + dir_ + "/world/a --base-lidar 0.1,0,0.3";
    for (const std::string c : {"lz4", "zstd"}) {
      ASSERT_EQ(run("node " + kWriterDir + "/write_recording.mjs" + dataset + " --frames " + keyframes_ +
                        " --compression " + c + " --out " + dir_ + "/a_" + c + ".mcap",
                    dir_ + "/write_" + c + ".log"), 0) << readText(dir_ + "/write_" + c + ".log");
    }
    ASSERT_EQ(run("python3 " + kSource + "/test/input/write_db3.py" + dataset + " --frames " + keyframes_ +
                      " --out " + dir_ + "/a_rosbag2", dir_ + "/write_db3.log"), 0)
        << readText(dir_ + "/write_db3.log");
#ifdef SGRAPHS_ROS1_WRITE_BAG
    // A ROS 1 bag by Debian's python3-rosbag: odometry of the sensor itself (no T_base_lidar).
    ASSERT_EQ(run(std::string(SGRAPHS_ROS1_PYTHON) + " " + SGRAPHS_ROS1_WRITE_BAG + " " + dir_ + "/world/a " + dir_ +
                      "/a_ros1.bag --compression lz4 --cloud-topic /points --frames " + keyframes_,
                  dir_ + "/write_ros1.log"), 0)
        << readText(dir_ + "/write_ros1.log");
#endif
    // Small broken recordings: the first keyframes' clouds only.
    {
      std::ifstream in(keyframes_);
      std::ofstream out(dir_ + "/first_keyframes.txt");
      std::string line;
      for (int k = 0; k < 6 && std::getline(in, line); ++k) out << line << '\n';
    }
    const std::string few = dataset + " --frames " + dir_ + "/first_keyframes.txt";
    ASSERT_EQ(run("node " + kWriterDir + "/write_recording.mjs" + few + " --no-xyz --out " + dir_ + "/no_xyz.mcap",
                  dir_ + "/write_no_xyz.log"), 0);
    ASSERT_EQ(run("node " + kWriterDir + "/write_recording.mjs" + few + " --chunk-size 100000 --out " + dir_ +
                  "/small.mcap", dir_ + "/write_small.log"), 0);
    ASSERT_EQ(run("node " + kWriterDir + "/write_recording.mjs" + few + " --compression none --out " + dir_ +
                  "/plain.mcap", dir_ + "/write_plain.log"), 0);
    ASSERT_EQ(run("python3 " + kSource + "/test/input/write_db3.py" + few + " --backwards --out " + dir_ +
                  "/backwards", dir_ + "/write_backwards.log"), 0);
    fs::remove_all(dir_ + "/world/a/scans");
  }

  static void TearDownTestSuite() {
    if (!dir_.empty() && !std::getenv("SGRAPHS_KEEP_TEST_OUTPUT")) fs::remove_all(dir_);
  }

  void SetUp() override {
    ASSERT_TRUE(missing_.empty()) << missing_;
    ASSERT_FALSE(sim_report_.is_null()) << "the reference run failed";
  }

  static AgentRun agent(const std::string& input, const std::string& name) {
    const std::string out = dir_ + "/" + name;
    const std::string command = kBin + "/sgraphs-agent --set agent.name=a --set input.rate=0 --set agent.linger_s=0 " +
                                "--set dds.domain_id=" + std::to_string(testDomain(185)) + " --set output.dir=" + out +
                                " " + input;
    AgentRun r;
    r.exit_code = run(command, out + ".log");
    r.log = readText(out + ".log");
    return r;
  }

  static Json evaluate(const std::string& name) {
    const std::string run_dir = dir_ + "/" + name;
    if (run(kBin + "/sgraphs-eval --world " + dir_ + "/world/world.yaml --robot a --run " + run_dir,
            run_dir + "-eval.log") != 0) {
      ADD_FAILURE() << readText(run_dir + "-eval.log");
      return nullptr;
    }
    return Json::parse(readText(run_dir + "/report.json"))["agents"]["a"];
  }

  static AgentRun bag(const std::string& path, const std::string& name, const std::string& extra = "") {
    return agent("--set input.type=bag --set input.path=" + path +
                     " --set input.T_base_lidar.x=0.1 --set input.T_base_lidar.z=0.3 " + extra, name);
  }

  void expectSameMapAsSim(const std::string& recording, const std::string& name, const std::string& extra = "") {
    const AgentRun r = bag(recording, name, extra);
    ASSERT_EQ(r.exit_code, 0) << r.log;
    const Json report = evaluate(name);
    ASSERT_FALSE(report.is_null());
    EXPECT_EQ(report["rooms_in_map"], sim_report_["rooms_in_map"]);
    EXPECT_EQ(report["wall_planes"], sim_report_["wall_planes"]);
    EXPECT_EQ(report["wall_planes_matched"], sim_report_["wall_planes_matched"]);
    EXPECT_EQ(report["poses_associated"], sim_report_["poses_associated"]);
    const double ate = report["ate_rmse_m"].get<double>(), sim_ate = sim_report_["ate_rmse_m"].get<double>();
    EXPECT_NEAR(ate, sim_ate, 0.01);
    std::cout << name << ": rooms " << report["rooms_in_map"] << ", wall planes " << report["wall_planes"]
              << " (matched " << report["wall_planes_matched"] << "), ATE " << ate << " m; sim: rooms "
              << sim_report_["rooms_in_map"] << ", wall planes " << sim_report_["wall_planes"] << " (matched "
              << sim_report_["wall_planes_matched"] << "), ATE " << sim_ate << " m\n";
  }

  void expectExit3(const AgentRun& r, const std::vector<std::string>& words) {
    EXPECT_EQ(r.exit_code, 3) << r.log;
    for (const auto& w : words) EXPECT_NE(r.log.find(w), std::string::npos) << "'" << w << "' not in:\n" << r.log;
  }

  static inline std::string missing_, dir_, keyframes_;
  static inline AgentRun sim_;
  static inline Json sim_report_;
};

TEST_F(Recordings, McapLz4GivesTheMapOfTheSimulatedRun) { expectSameMapAsSim(dir_ + "/a_lz4.mcap", "bag_lz4"); }
TEST_F(Recordings, McapZstdGivesTheMapOfTheSimulatedRun) { expectSameMapAsSim(dir_ + "/a_zstd.mcap", "bag_zstd"); }
TEST_F(Recordings, Rosbag2Sqlite3GivesTheMapOfTheSimulatedRun) { expectSameMapAsSim(dir_ + "/a_rosbag2", "bag_db3"); }
#ifdef SGRAPHS_ROS1_WRITE_BAG
TEST_F(Recordings, Ros1BagGivesTheMapOfTheSimulatedRun) {
  // The bag's per-point times are made up from azimuth (write_bag.py); its points were cast from
  // one pose, so there is no motion to undo.
  expectSameMapAsSim(dir_ + "/a_ros1.bag", "bag_ros1",
                     "--set input.T_base_lidar.x=0 --set input.T_base_lidar.z=0 --set input.deskew=false");
}
#endif

TEST_F(Recordings, TruncatedMcapEndsWithExit3) {
  const std::string cut = dir_ + "/cut.mcap";
  fs::copy_file(dir_ + "/small.mcap", cut, fs::copy_options::overwrite_existing);
  fs::resize_file(cut, fs::file_size(cut) * 2 / 3);
  expectExit3(bag(cut, "cut"), {"cut.mcap", "truncated"});
}

TEST_F(Recordings, UnknownCompressionEndsWithExit3) {
  std::string bytes = readText(dir_ + "/small.mcap");
  const std::string lz4("\x03\x00\x00\x00lz4", 7);
  std::size_t n = 0;
  for (auto at = bytes.find(lz4); at != std::string::npos; at = bytes.find(lz4, at + 1), ++n) bytes[at + 6] = '9';
  ASSERT_GT(n, 0u);
  std::ofstream(dir_ + "/lz9.mcap", std::ios::binary) << bytes;
  expectExit3(bag(dir_ + "/lz9.mcap", "lz9"), {"lz9.mcap", "unknown chunk compression 'lz9'"});
}

TEST_F(Recordings, ChunkCrcMismatchEndsWithExit3) {
  std::string bytes = readText(dir_ + "/plain.mcap");
  bytes[bytes.size() / 2] = static_cast<char>(bytes[bytes.size() / 2] ^ 0x10);  // in a cloud's points
  std::ofstream(dir_ + "/flipped.mcap", std::ios::binary) << bytes;
  expectExit3(bag(dir_ + "/flipped.mcap", "flipped"), {"flipped.mcap", "chunk CRC mismatch"});
}

TEST_F(Recordings, MissingTopicEndsWithExit3AndListsTheTopics) {
  expectExit3(bag(dir_ + "/small.mcap", "topic", "--set input.cloud_topic=/velodyne_points"),
              {"small.mcap", "topic /velodyne_points is not in the file", "/points (sensor_msgs/msg/PointCloud2)",
               "/odom (nav_msgs/msg/Odometry)"});
}

TEST_F(Recordings, CloudWithoutXyzEndsWithExit3) {
  expectExit3(bag(dir_ + "/no_xyz.mcap", "no_xyz"), {"no_xyz.mcap topic /points", "PointCloud2 has no 'x' field"});
}

TEST_F(Recordings, StampsGoingBackwardsMidRunEndWithExit3AndTheOutputsSoFar) {
  const AgentRun r = bag(dir_ + "/backwards", "backwards");
  expectExit3(r, {"backwards.db3 topic /points: stamp goes backwards from"});
  // Frames before the bad one were played: their trajectory is written.
  EXPECT_FALSE(readText(dir_ + "/backwards/trajectory.tum").empty());
}

}  // namespace
}  // namespace sgraphs::test
