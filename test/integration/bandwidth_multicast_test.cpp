// dds.user_multicast: with the readers on a multicast group, three agents still get
// every synthetic sample of the others, and a writer's counters charge each sample once for
// both readers (unicast: once per reader). UDP only, loopback, DDS domain 105.
#include <gtest/gtest.h>

#include "test/support/agent_process.hpp"

namespace sgraphs::test {
namespace {

using namespace std::chrono_literals;

// Samples `agent` took from `peer` on `topic`, by received.json.
std::size_t receivedFrom(const AgentProcess& agent, const std::string& topic,
                         const std::string& peer) {
  const auto received = agent.read("received.json");
  if (!received || !received->contains(topic) || !(*received)[topic].contains(peer)) return 0;
  return (*received)[topic][peer].size();
}

TEST(BandwidthMulticast, EveryoneGetsEverythingAndEachSampleIsCountedOnce) {
  const auto dir = testDir("bandwidth-multicast");
  const std::vector<std::pair<std::string, int>> agents_planes{{"a", 6}, {"b", 7}, {"c", 8}};
  std::vector<std::unique_ptr<AgentProcess>> agents;
  for (const auto& [name, planes] : agents_planes) {
    // The launcher's default dds.user_multicast is the group (239.255.0.2).
    agents.push_back(std::make_unique<AgentProcess>(
        name, dir, 105,
        std::vector<std::string>{"dds.shared_memory=false", "agent.stats_period_s=0.2",
                                 "synthetic.rooms=3", "synthetic.planes=" + std::to_string(planes)}));
  }
  for (const auto& agent : agents) {
    EXPECT_TRUE(eventually(20s, [&] {
      for (const auto& [peer, planes] : agents_planes) {
        if (peer == agent->name()) continue;
        if (receivedFrom(*agent, "plane_vertices", peer) != static_cast<std::size_t>(planes) ||
            receivedFrom(*agent, "room_descriptors", peer) != 3u) {
          return false;
        }
      }
      return true;
    })) << agent->name() << " did not get every sample of the others over multicast";
  }
  std::this_thread::sleep_for(4s);  // status samples (1 Hz) written with both peers matched
  for (const auto& agent : agents) {
    const auto stats = agent->read("stats.json");
    ASSERT_TRUE(stats.has_value());
    const auto& status = (*stats)["topics"]["sgraphs/status"];
    const double sent_per_sample =
        status["bytes_sent"].get<double>() / status["samples_sent"].get<double>();
    const double received_per_sample =
        status["bytes_received"].get<double>() / status["samples_received"].get<double>();
    // One group datagram per sample for both readers (unicast would charge two, ~2x a received
    // copy): at most one received copy (a group datagram lacks INFO_DST, 16 B; a sample
    // written while one reader was matched is addressed to it and has it; before matching, 0).
    EXPECT_LE(sent_per_sample, received_per_sample + 1.0) << agent->name();
    EXPECT_GT(sent_per_sample, 0.6 * received_per_sample) << agent->name();
  }
  for (auto& agent : agents) EXPECT_EQ(agent->stop(), 0) << agent->name();
}

}  // namespace
}  // namespace sgraphs::test
