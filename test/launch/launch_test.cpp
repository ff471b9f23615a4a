// The launcher against a stand-in agent (a shell script that records its command line and
// environment, exits on SIGTERM with code 7, or at once with the code of `fake.exit=N`).
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <thread>

#include "tools/launch/fleet.hpp"

namespace sgraphs::launch {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

const char* kFakeAgent = R"(#!/bin/sh
for a in "$@"; do
  case "$a" in
    output.dir=*) dir=${a#output.dir=} ;;
    fake.exit=*) code=${a#fake.exit=} ;;
  esac
done
printf '%s\n' "$@" > "$dir/args.txt"
echo "prefix=${FAKE_PREFIX:-none}" > "$dir/env.txt"
echo "to stderr" >&2
[ -n "$code" ] && exit "$code"
trap 'exit 7' TERM
while :; do sleep 0.05; done
)";

class LaunchTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("sgraphs-launch-test-" + std::to_string(getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    agent_ = root_ / "fake-agent";
    std::ofstream(agent_) << kFakeAgent;
    fs::permissions(agent_, fs::perms::owner_all);
  }
  void TearDown() override { fs::remove_all(root_); }

  static std::vector<std::string> lines(const fs::path& file) {
    std::ifstream in(file);
    std::vector<std::string> out;
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
  }
  // Waits until the stand-in has written args.txt (it is running its loop then).
  static bool started(const fs::path& dir) {
    for (int i = 0; i < 100; ++i) {
      if (fs::exists(dir / "env.txt")) return true;
      std::this_thread::sleep_for(20ms);
    }
    return false;
  }

  FleetConfig config() const {
    FleetConfig c;
    c.agent_binary = agent_;
    c.out = root_ / "run";
    c.domain_id = 161;
    return c;
  }

  fs::path root_, agent_;
};

TEST(AgentCommand, PrefixThenBinaryThenIdentityThenSetsInOrder) {
  AgentSpec spec{"a", "/tmp/run/a", {"x.y=1", "out={dir}/f"}, {"/usr/bin/time", "-o", "{dir}/time.txt"}};
  const std::vector<std::string> expected{
      "/usr/bin/time", "-o", "/tmp/run/a/time.txt", "/bin/agent", "--set", "agent.name=a",
      "--set", "output.dir=/tmp/run/a", "--set", "log.file=/tmp/run/a/agent.log",
      "--set", "x.y=1", "--set", "out=/tmp/run/a/f"};
  EXPECT_EQ(agentCommand("/bin/agent", spec), expected);
}

TEST(FleetSpec, SharedDefaultsReplayClockThenCommonThenPerAgentOverrides) {
  FleetConfig c;
  c.agent_binary = "/bin/agent";
  c.out = "/tmp/run";
  c.domain_id = 162;
  c.replay = {"office_4", 3, 8.0, 0.0};
  c.sets = {"agent.linger_s=1"};
  c.agent_sets["b"] = {"agent.linger_s=2"};
  c.prefix = {"nice"};
  c.agent_prefix["b"] = {"ip", "netns", "exec", "ns_b"};
  const AgentSpec a = fleetAgentSpec(c, "a", 1700000000.25);
  const std::vector<std::string> expected{
      "dds.domain_id=162", "dds.user_multicast=239.255.0.2", "input.type=sim",
      "input.scenario=office_4", "input.seed=3", "input.robot=a", "input.rate=8",
      "input.start_unix_s=1700000000.250", "agent.linger_s=5", "agent.linger_s=1"};
  EXPECT_EQ(a.sets, expected);
  EXPECT_EQ(a.dir, fs::path("/tmp/run/a"));
  EXPECT_EQ(a.prefix, std::vector<std::string>{"nice"});
  const AgentSpec b = fleetAgentSpec(c, "b", 1700000000.25);
  EXPECT_EQ(b.sets.back(), "agent.linger_s=2");  // the agent's own override comes last and wins
  EXPECT_EQ(b.prefix, (std::vector<std::string>{"ip", "netns", "exec", "ns_b"}));
}

TEST(FleetSpec, WithoutReplayNoInputAndNoLinger) {
  FleetConfig c;
  c.out = "/tmp/run";
  c.domain_id = 163;
  c.defaults.user_multicast.clear();
  const AgentSpec s = fleetAgentSpec(c, "solo", 0.0);
  EXPECT_EQ(s.sets, (std::vector<std::string>{"dds.domain_id=163", "dds.user_multicast=\"\""}));
}

TEST_F(LaunchTest, AFleetNeedsAnExplicitDomain) {
  FleetConfig c = config();
  c.domain_id = -1;
  EXPECT_THROW(Fleet(c, {"a"}), std::invalid_argument);
  EXPECT_THROW(Fleet(config(), {"a", "a"}), std::invalid_argument);
}

TEST_F(LaunchTest, StartsWithLogsStopsKillsAndRestarts) {
  AgentProcess agent(agent_, {"a", root_ / "a", {"x.y=2"}, {"/usr/bin/env", "FAKE_PREFIX={name}"}});
  std::string error;
  ASSERT_TRUE(agent.start(error)) << error;
  ASSERT_TRUE(started(agent.dir()));
  EXPECT_FALSE(agent.start(error)) << "a running agent must not start twice";
  const auto args = lines(agent.dir() / "args.txt");
  EXPECT_NE(std::find(args.begin(), args.end(), "x.y=2"), args.end());
  EXPECT_NE(std::find(args.begin(), args.end(), "log.file=" + (agent.dir() / "agent.log").string()),
            args.end());
  EXPECT_EQ(lines(agent.dir() / "env.txt"), std::vector<std::string>{"prefix=a"});
  EXPECT_EQ(agent.stop(), 7) << "SIGTERM reaches the agent through the prefix";
  EXPECT_FALSE(agent.running());
  EXPECT_EQ(lines(agent.dir() / "stderr.log"), std::vector<std::string>{"to stderr"});

  fs::remove(agent.dir() / "env.txt");
  ASSERT_TRUE(agent.start(error)) << error;  // restart with the same command
  ASSERT_TRUE(started(agent.dir()));
  const pid_t pid = agent.pid();
  agent.kill();
  EXPECT_FALSE(agent.running());
  EXPECT_EQ(agent.exitCode(), -1);
  EXPECT_NE(::kill(pid, 0), 0) << "a killed agent is reaped";
  EXPECT_EQ(lines(agent.dir() / "stderr.log").size(), 2u) << "the log is appended to";
}

TEST_F(LaunchTest, AMissingBinaryIsAClearError) {
  AgentProcess agent(root_ / "no-such-agent", {"a", root_ / "a", {}, {}});
  std::string error;
  EXPECT_FALSE(agent.start(error));
  EXPECT_NE(error.find("no-such-agent"), std::string::npos) << error;
}

TEST_F(LaunchTest, AFleetSharesOneClockAndReportsEachExitCode) {
  FleetConfig c = config();
  c.replay.scenario = "construction_site";
  c.agent_sets["b"] = {"fake.exit=3"};
  Fleet fleet(c, {"a", "b"});
  EXPECT_GT(fleet.startUnixS(), unixNow() + 1.5);
  std::string error;
  ASSERT_TRUE(fleet.start(error)) << error;
  ASSERT_TRUE(started(c.out / "a"));
  ASSERT_TRUE(started(c.out / "b"));
  const auto a_args = lines(c.out / "a" / "args.txt");
  const auto b_args = lines(c.out / "b" / "args.txt");
  auto clock = [](const std::vector<std::string>& args) {
    const auto it = std::find_if(args.begin(), args.end(),
                                 [](const std::string& s) { return s.rfind("input.start_unix_s=", 0) == 0; });
    return it == args.end() ? std::string("no input.start_unix_s") : *it;
  };
  EXPECT_EQ(clock(a_args), clock(b_args));
  char expected[64];
  std::snprintf(expected, sizeof(expected), "input.start_unix_s=%.3f", fleet.startUnixS());
  EXPECT_EQ(clock(a_args), expected) << "launch.json's start is the agents' own";

  const pid_t first = fleet.agent("a").pid();
  fs::remove(c.out / "a" / "env.txt");
  ASSERT_TRUE(fleet.restart("a", error)) << error;
  ASSERT_TRUE(started(c.out / "a"));
  EXPECT_NE(fleet.agent("a").pid(), first);
  EXPECT_EQ(clock(lines(c.out / "a" / "args.txt")), expected) << "a restart keeps the clock";

  const auto codes = fleet.wait(300ms);  // b ends by itself, a is stopped at the timeout
  EXPECT_EQ(codes.at("a"), 7);
  EXPECT_EQ(codes.at("b"), 3);
  EXPECT_FALSE(fleet.anyRunning());
}

}  // namespace
}  // namespace sgraphs::launch
