// Addressed topics (issue 7): room geometry reaches only the agent that asked for it and a
// request only the room's owner, filtered by the writer (AddressedFilterFactory), so nobody
// receives or counts the others' answers. UDP only, loopback, DDS domain 106.
#include <gtest/gtest.h>

#include "test/support/agent_process.hpp"

namespace sgraphs::test {
namespace {

using namespace std::chrono_literals;

std::uint64_t topicCount(const nlohmann::json& stats, const std::string& topic,
                         const std::string& key) {
  const auto& topics = stats["topics"];
  if (!topics.contains(topic)) return 0;
  return topics[topic][key].get<std::uint64_t>();
}

TEST(BandwidthAddressed, GeometryGoesOnlyToItsRequester) {
  const auto dir = testDir("bandwidth-addressed");
  const std::vector<std::string> names{"a", "b", "c"};
  std::vector<std::unique_ptr<AgentProcess>> agents;
  for (const auto& name : names) {
    // Every agent asks each peer once for one room's geometry and answers every request.
    agents.push_back(std::make_unique<AgentProcess>(
        name, dir,
        std::vector<std::string>{"dds.domain_id=106", "dds.shared_memory=false",
                                 "agent.stats_period_s=0.2", "synthetic.rooms=2",
                                 "synthetic.planes=1", "synthetic.request_geometry=true",
                                 "synthetic.geometry_points=2000"}));
  }
  auto geometryFromBothPeers = [](const AgentProcess& agent) {
    const auto received = agent.read("received.json");
    return received && received->contains("room_geometry") &&
           (*received)["room_geometry"].size() == 2u;
  };
  for (const auto& agent : agents) {
    EXPECT_TRUE(eventually(20s, [&] { return geometryFromBothPeers(*agent); }))
        << agent->name() << " did not get the geometry it asked both peers for";
  }
  std::this_thread::sleep_for(1500ms);  // late, unaddressed copies would have arrived by now
  for (const auto& agent : agents) {
    const auto stats = agent->read("stats.json");
    ASSERT_TRUE(stats.has_value());
    // Two requests in and two answers out; exactly its own two answers in.
    EXPECT_EQ(topicCount(*stats, "sgraphs/geometry_requests", "samples_received"), 2u)
        << agent->name();
    EXPECT_EQ(topicCount(*stats, "sgraphs/room_geometry", "samples_received"), 2u)
        << agent->name();
    EXPECT_EQ(topicCount(*stats, "sgraphs/room_geometry", "samples_sent"), 2u) << agent->name();
    // Each answer is charged once (one reader), not once per matched reader (two).
    const auto sent = topicCount(*stats, "sgraphs/room_geometry", "bytes_sent");
    const auto received = topicCount(*stats, "sgraphs/room_geometry", "bytes_received");
    EXPECT_NEAR(static_cast<double>(sent), static_cast<double>(received), 0.05 * received)
        << agent->name();
  }
  for (auto& agent : agents) EXPECT_EQ(agent->stop(), 0) << agent->name();
}

}  // namespace
}  // namespace sgraphs::test
