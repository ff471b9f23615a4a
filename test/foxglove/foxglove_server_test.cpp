// FoxgloveServer against a raw WebSocket client: handshake, advertise, subscriptions, latched
// messages, unadvertise, bad client messages, several clients, shutdown.
#include "tools/foxglove/foxglove_server.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <memory>
#include <stdexcept>
#include <thread>
#include <vector>

#include "test/foxglove/ws_test_client.hpp"

namespace sgraphs::foxglove {
namespace {

using nlohmann::json;
using test::WsTestClient;

const ChannelSpec kPose{"/pose", "test.Pose",
                        R"({"type":"object","properties":{"x":{"type":"number"}}})"};
const ChannelSpec kName{"/name", "test.Name",
                        R"({"type":"object","properties":{"name":{"type":"string"}}})"};

std::unique_ptr<FoxgloveServer> startServer() {
  ServerOptions options;
  options.name = "test-server";
  return std::make_unique<FoxgloveServer>(options);
}

// The channel with `topic` in an advertise message, or null.
json channelOf(const json& advertise, const std::string& topic) {
  for (const auto& c : advertise["channels"]) {
    if (c["topic"] == topic) return c;
  }
  return nullptr;
}

void subscribe(WsTestClient& client, std::uint32_t subscription, ChannelId channel) {
  client.sendJson(
      {{"op", "subscribe"}, {"subscriptions", {{{"id", subscription}, {"channelId", channel}}}}});
}

TEST(FoxgloveServer, SendsServerInfoAndAdvertisesChannelsOnConnect) {
  auto server = startServer();
  ASSERT_GT(server->port(), 0);
  const ChannelId pose = server->advertise(kPose);
  const ChannelId name = server->advertise(kName);
  EXPECT_NE(pose, name);

  WsTestClient client(server->port());
  ASSERT_TRUE(client.waitOpen());
  EXPECT_EQ(client.subprotocol(), "foxglove.websocket.v1");
  const auto info = client.waitOp("serverInfo");
  ASSERT_TRUE(info);
  EXPECT_EQ((*info)["name"], "test-server");
  EXPECT_EQ((*info)["capabilities"], json::array());
  EXPECT_EQ((*info)["supportedEncodings"], json::array({"json"}));

  const auto advertise = client.waitOp("advertise");
  ASSERT_TRUE(advertise);
  ASSERT_EQ((*advertise)["channels"].size(), 2u);
  const json c = channelOf(*advertise, "/pose");
  ASSERT_FALSE(c.is_null());
  EXPECT_EQ(c["id"], pose);
  EXPECT_EQ(c["encoding"], "json");
  EXPECT_EQ(c["schemaName"], "test.Pose");
  EXPECT_EQ(c["schema"], kPose.schema);
  EXPECT_EQ(c["schemaEncoding"], "jsonschema");
  EXPECT_EQ(server->clients(), 1);

  // A channel added later is advertised to the connected client.
  const ChannelId later = server->advertise({"/later", "test.Later", "{}"});
  const auto second = client.waitOp("advertise", 1);
  ASSERT_TRUE(second);
  ASSERT_EQ((*second)["channels"].size(), 1u);
  EXPECT_EQ((*second)["channels"][0]["id"], later);
}

TEST(FoxgloveServer, RefusesClientsWithoutItsSubprotocol) {
  auto server = startServer();
  {
    WsTestClient none(server->port(), "");
    EXPECT_FALSE(none.waitOpen());
    EXPECT_EQ(none.refusedStatus(), 400);
  }
  {
    WsTestClient other(server->port(), "other.websocket.v1");
    EXPECT_FALSE(other.waitOpen());
  }
  EXPECT_EQ(server->counters().rejected_handshakes, 2u);
  EXPECT_EQ(server->counters().connections, 0u);
  EXPECT_EQ(server->clients(), 0);
}

TEST(FoxgloveServer, StreamsEachClientItsSubscriptions) {
  auto server = startServer();
  const ChannelId pose = server->advertise(kPose);
  const ChannelId name = server->advertise(kName);
  WsTestClient a(server->port()), b(server->port());
  ASSERT_TRUE(a.waitOpen());
  ASSERT_TRUE(b.waitOpen());
  ASSERT_TRUE(a.waitOp("advertise"));
  ASSERT_TRUE(b.waitOp("advertise"));
  subscribe(a, 7, pose);
  subscribe(b, 0, pose);
  subscribe(b, 1, name);
  // Subscriptions are handled in order on the server's thread; a bad message after them is
  // answered only once they are in place.
  a.sendText("sync");
  b.sendText("sync");
  ASSERT_TRUE(a.waitOp("status"));
  ASSERT_TRUE(b.waitOp("status"));
  EXPECT_EQ(server->clients(), 2);

  ASSERT_TRUE(server->publish(pose, 1'700'000'000'123'456'789ull, R"({"x":1.5})"));
  ASSERT_TRUE(server->publish(name, 42, R"({"name":"b"})"));

  const auto fa = a.waitData(1);
  ASSERT_EQ(fa.size(), 1u);
  EXPECT_EQ(fa[0].subscription, 7u);
  EXPECT_EQ(fa[0].log_time_ns, 1'700'000'000'123'456'789ull);
  EXPECT_EQ(fa[0].payload, R"({"x":1.5})");

  const auto fb = b.waitData(2);
  ASSERT_EQ(fb.size(), 2u);
  EXPECT_EQ(fb[0].subscription, 0u);
  EXPECT_EQ(fb[0].payload, R"({"x":1.5})");
  EXPECT_EQ(fb[1].subscription, 1u);
  EXPECT_EQ(fb[1].log_time_ns, 42u);
  EXPECT_EQ(fb[1].payload, R"({"name":"b"})");

  // After unsubscribe, b gets only the channel it still follows.
  b.sendJson({{"op", "unsubscribe"}, {"subscriptionIds", {0}}});
  b.sendText("sync");
  ASSERT_TRUE(b.waitOp("status", 1));
  server->publish(pose, 43, R"({"x":2})");
  server->publish(name, 44, R"({"name":"c"})");
  const auto fb2 = b.waitData(3);
  ASSERT_EQ(fb2.size(), 3u);
  EXPECT_EQ(fb2[2].subscription, 1u);
  EXPECT_EQ(fb2[2].payload, R"({"name":"c"})");
  const auto fa2 = a.waitData(2);
  ASSERT_EQ(fa2.size(), 2u);
  EXPECT_EQ(fa2[1].payload, R"({"x":2})");
  EXPECT_EQ(server->counters().messages_sent, 5u);  // a: 2, b: 3
}

TEST(FoxgloveServer, LateSubscriberGetsTheLastMessageAtOnce) {
  auto server = startServer();
  const ChannelId pose = server->advertise(kPose);
  const ChannelId name = server->advertise(kName);
  server->publish(pose, 10, R"({"x":1})");
  server->publish(pose, 20, R"({"x":2})");  // the latched one

  WsTestClient client(server->port());
  ASSERT_TRUE(client.waitOpen());
  ASSERT_TRUE(client.waitOp("advertise"));
  subscribe(client, 3, pose);
  subscribe(client, 4, name);  // nothing published there yet: nothing sent
  const auto frames = client.waitData(1);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].subscription, 3u);
  EXPECT_EQ(frames[0].log_time_ns, 20u);
  EXPECT_EQ(frames[0].payload, R"({"x":2})");

  server->publish(name, 30, R"({"name":"n"})");
  const auto more = client.waitData(2);
  ASSERT_EQ(more.size(), 2u);
  EXPECT_EQ(more[1].subscription, 4u);
}

TEST(FoxgloveServer, UnadvertiseTellsClientsAndEndsSubscriptions) {
  auto server = startServer();
  const ChannelId pose = server->advertise(kPose);
  const ChannelId name = server->advertise(kName);
  WsTestClient client(server->port());
  ASSERT_TRUE(client.waitOpen());
  ASSERT_TRUE(client.waitOp("advertise"));
  subscribe(client, 1, pose);

  server->unadvertise(pose);
  server->unadvertise(pose);  // unknown by now: ignored
  const auto gone = client.waitOp("unadvertise");
  ASSERT_TRUE(gone);
  EXPECT_EQ((*gone)["channelIds"], json::array({pose}));
  EXPECT_FALSE(server->publish(pose, 1, "{}"));

  // A new client sees only the remaining channel; subscribing to the old one is an error.
  WsTestClient late(server->port());
  ASSERT_TRUE(late.waitOpen());
  const auto advertise = late.waitOp("advertise");
  ASSERT_TRUE(advertise);
  ASSERT_EQ((*advertise)["channels"].size(), 1u);
  EXPECT_EQ((*advertise)["channels"][0]["id"], name);
  subscribe(late, 1, pose);
  const auto status = late.waitOp("status");
  ASSERT_TRUE(status);
  EXPECT_EQ((*status)["level"], 2);
  EXPECT_NE((*status)["message"].get<std::string>().find("unknown channel"), std::string::npos);
  EXPECT_EQ(client.textCount("unadvertise"), 1u);
}

TEST(FoxgloveServer, AnswersBadClientMessagesWithStatusAndGoesOn) {
  auto server = startServer();
  const ChannelId pose = server->advertise(kPose);
  WsTestClient client(server->port());
  ASSERT_TRUE(client.waitOpen());
  ASSERT_TRUE(client.waitOp("advertise"));

  const std::vector<std::string> bad = {
      "not json",
      "[1, 2]",
      R"({"no_op": 1})",
      R"({"op": "teleport"})",
      R"({"op": "subscribe"})",
      R"({"op": "subscribe", "subscriptions": [{"id": 1, "channelId": 999}]})",
      R"({"op": "subscribe", "subscriptions": [{"id": -1, "channelId": 1}]})",
      R"({"op": "subscribe", "subscriptions": ["x"]})",
      R"({"op": "unsubscribe", "subscriptionIds": [12]})",
      R"({"op": "unsubscribe", "subscriptionIds": "all"})",
  };
  for (const auto& text : bad) client.sendText(text);
  client.sendBinary(std::string("\x01\x00\x00\x00\x00", 5));
  // A good subscription, then two that collide with it (same id; same channel).
  subscribe(client, 5, pose);
  subscribe(client, 5, pose);
  client.sendJson({{"op", "subscribe"}, {"subscriptions", {{{"id", 6}, {"channelId", pose}}}}});
  const std::size_t expected = bad.size() + 1 + 2;

  ASSERT_TRUE(client.waitOp("status", expected - 1));
  for (std::size_t i = 0; i < expected; ++i) {
    const auto status = client.waitOp("status", i);
    ASSERT_TRUE(status);
    EXPECT_EQ((*status)["level"], 2) << (*status).dump();
    EXPECT_FALSE((*status)["message"].get<std::string>().empty());
  }
  EXPECT_EQ(server->counters().bad_client_messages, expected);
  EXPECT_EQ(server->clients(), 1);

  // The connection still works: the good subscription streams.
  server->publish(pose, 99, R"({"x":3})");
  const auto frames = client.waitData(1);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].subscription, 5u);
  EXPECT_EQ(frames[0].payload, R"({"x":3})");
}

// Publishers on several threads while clients come and go: each client gets every channel's
// messages in the order they were published, ending with the last one.
TEST(FoxgloveServer, KeepsEachChannelsOrderAcrossPublisherThreads) {
  auto server = startServer();
  constexpr int kChannels = 3, kMessages = 300;
  std::vector<ChannelId> ids;
  for (int c = 0; c < kChannels; ++c)
    ids.push_back(server->advertise({"/c" + std::to_string(c), "test.Seq", "{}"}));

  WsTestClient steady(server->port());
  ASSERT_TRUE(steady.waitOpen());
  ASSERT_TRUE(steady.waitOp("advertise"));
  for (int c = 0; c < kChannels; ++c) subscribe(steady, 100 + c, ids[c]);
  steady.sendText("sync");  // answered once the subscriptions are in place
  ASSERT_TRUE(steady.waitOp("status"));

  std::vector<std::thread> publishers;
  for (int c = 0; c < kChannels; ++c) {
    publishers.emplace_back([&, c] {
      for (int i = 1; i <= kMessages; ++i) server->publish(ids[c], i, json{{"seq", i}}.dump());
    });
  }
  for (int round = 0; round < 5; ++round) {  // a client that subscribes mid-stream, then leaves
    WsTestClient passing(server->port());
    ASSERT_TRUE(passing.waitOpen());
    ASSERT_TRUE(passing.waitOp("advertise"));
    for (int c = 0; c < kChannels; ++c) subscribe(passing, c, ids[c]);
  }
  for (auto& t : publishers) t.join();

  std::vector<std::vector<std::uint64_t>> seen(kChannels);
  for (int tries = 0; tries < 100; ++tries) {
    for (auto& s : seen) s.clear();
    for (const auto& f : steady.waitData(0)) seen.at(f.subscription - 100).push_back(f.log_time_ns);
    bool complete = true;
    for (const auto& s : seen) complete = complete && !s.empty() && s.back() == kMessages;
    if (complete) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  for (int c = 0; c < kChannels; ++c) {
    ASSERT_EQ(seen[c].size(), std::size_t(kMessages)) << "channel " << c;
    for (std::size_t i = 0; i < seen[c].size(); ++i)
      ASSERT_EQ(seen[c][i], i + 1) << "channel " << c;
  }
  EXPECT_EQ(server->counters().messages_dropped, 0u);
  EXPECT_EQ(server->counters().connections, 6u);
}

TEST(FoxgloveServer, ClosesClientsWhenDestroyed) {
  auto server = startServer();
  server->advertise(kPose);
  WsTestClient a(server->port()), b(server->port());
  ASSERT_TRUE(a.waitOpen());
  ASSERT_TRUE(b.waitOpen());
  server.reset();
  EXPECT_TRUE(a.waitClosed());
  EXPECT_TRUE(b.waitClosed());
}

TEST(FoxgloveServer, NamesTheAddressWhenItCannotListen) {
  auto first = startServer();
  ServerOptions taken;
  taken.port = first->port();
  try {
    FoxgloveServer second(taken);
    FAIL() << "listened twice on one port";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "foxglove: cannot listen on 127.0.0.1:" + std::to_string(first->port()) + ": "),
              std::string::npos)
        << e.what();
  }
  ServerOptions bad_address;
  bad_address.address = "no-such-address";
  EXPECT_THROW(FoxgloveServer{bad_address}, std::runtime_error);
  ServerOptions bad_port;
  bad_port.port = 70000;
  EXPECT_THROW(FoxgloveServer{bad_port}, std::runtime_error);
}

}  // namespace
}  // namespace sgraphs::foxglove
