// Two brokers whose agents' map frames are unrelated, and the moves of a test between them:
// rooms placed in the world, descriptors handed over (the test is the transport).
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "broker/graph_broker.hpp"
#include "broker_scene.hpp"

namespace sgraphs::test {

inline broker::BrokerConfig configFor(const std::string& self, int min_rooms_each = 2) {
  broker::BrokerConfig config;
  config.self_agent = self;
  config.min_rooms_each = min_rooms_each;
  return config;
}

inline void shareDescriptors(broker::GraphBroker& from, broker::GraphBroker& to,
                             const std::vector<broker::RoomId>& ids) {
  for (const broker::RoomId id : ids) {
    const auto d = from.ownDescriptor(id);
    ASSERT_TRUE(d.has_value());
    EXPECT_TRUE(to.onPeerDescriptor(*d));
  }
}

struct TwoAgents {
  Isometry3 T_world_a = makePose(1.0, -2.0, 0.0, 0.4);
  Isometry3 T_world_b = makePose(-3.0, 5.0, 0.0, -2.0);
  explicit TwoAgents(int min_rooms_each = 2)
      : a(configFor("a", min_rooms_each)), b(configFor("b", min_rooms_each)) {}
  broker::GraphBroker a;
  broker::GraphBroker b;
  Isometry3 T_a_b() const { return T_world_a.inverse() * T_world_b; }
};

inline PlacedRoom place(const RoomSpec& spec, double x, double y, double yaw) {
  return {spec, makePose(x, y, 0.0, yaw)};
}

}  // namespace sgraphs::test
