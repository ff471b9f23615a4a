// The protocol's messages as bytes and text, and client messages read back, good and bad.
#include "tools/foxglove/foxglove_protocol.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

namespace sgraphs::foxglove::protocol {
namespace {

using nlohmann::json;

TEST(FoxgloveProtocol, MessageDataIsOpcodeSubscriptionTimeAndPayloadLittleEndian) {
  const std::string frame = messageData(0x04030201u, 0x0c0b0a0908070605ull, "{}");
  const std::string expected("\x01\x01\x02\x03\x04\x05\x06\x07\x08\x09\x0a\x0b\x0c{}", 15);
  EXPECT_EQ(frame, expected);
  EXPECT_EQ(messageData(0, 0, "").size(), 13u);
}

TEST(FoxgloveProtocol, ServerMessagesHaveTheSpecsFields) {
  const json info = json::parse(serverInfo("srv"));
  EXPECT_EQ(info, (json{{"op", "serverInfo"},
                        {"name", "srv"},
                        {"capabilities", json::array()},
                        {"supportedEncodings", {"json"}}}));
  const json ad = json::parse(advertise({{7, {"/t", "foxglove.Log", "{\"type\":\"object\"}"}}}));
  EXPECT_EQ(ad, (json{{"op", "advertise"},
                      {"channels",
                       {{{"id", 7},
                         {"topic", "/t"},
                         {"encoding", "json"},
                         {"schemaName", "foxglove.Log"},
                         {"schema", "{\"type\":\"object\"}"},
                         {"schemaEncoding", "jsonschema"}}}}}));
  EXPECT_EQ(json::parse(advertise({}))["channels"], json::array());
  EXPECT_EQ(json::parse(unadvertise({1, 2})),
            (json{{"op", "unadvertise"}, {"channelIds", {1, 2}}}));
  EXPECT_EQ(json::parse(status(StatusLevel::error, "bad")),
            (json{{"op", "status"}, {"level", 2}, {"message", "bad"}}));
}

TEST(FoxgloveProtocol, ReadsSubscribeAndUnsubscribe) {
  const auto sub = parseClientText(
      R"({"op":"subscribe","subscriptions":[{"id":0,"channelId":3},{"id":4294967295,"channelId":5}]})");
  ASSERT_EQ(sub.op, ClientRequest::Op::subscribe);
  EXPECT_TRUE(sub.problems.empty());
  ASSERT_EQ(sub.subscriptions.size(), 2u);
  EXPECT_EQ(sub.subscriptions[0].id, 0u);
  EXPECT_EQ(sub.subscriptions[0].channel, 3u);
  EXPECT_EQ(sub.subscriptions[1].id, 4294967295u);

  const auto unsub = parseClientText(R"({"op":"unsubscribe","subscriptionIds":[0,9]})");
  ASSERT_EQ(unsub.op, ClientRequest::Op::unsubscribe);
  EXPECT_EQ(unsub.subscription_ids, (std::vector<std::uint32_t>{0, 9}));
}

TEST(FoxgloveProtocol, SkipsMalformedEntriesEachWithAProblem) {
  const auto sub = parseClientText(
      R"({"op":"subscribe","subscriptions":[{"id":-1,"channelId":1},{"id":1},"x",{"id":4294967296,"channelId":1},)"
      R"({"id":1.5,"channelId":1},{"id":2,"channelId":8}]})");
  ASSERT_EQ(sub.op, ClientRequest::Op::subscribe);
  ASSERT_EQ(sub.subscriptions.size(), 1u);
  EXPECT_EQ(sub.subscriptions[0].channel, 8u);
  EXPECT_EQ(sub.problems.size(), 5u);
  const auto unsub = parseClientText(R"({"op":"unsubscribe","subscriptionIds":[1,"2",null]})");
  EXPECT_EQ(unsub.subscription_ids, (std::vector<std::uint32_t>{1}));
  EXPECT_EQ(unsub.problems.size(), 2u);
}

TEST(FoxgloveProtocol, InvalidMessagesNameWhatIsWrong) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"", "not a JSON object"},
      {"not json", "not a JSON object"},
      {"[1]", "not a JSON object"},
      {R"({"op":3})", "no string \"op\""},
      {R"({"op":"getParameters"})", "unsupported op \"getParameters\""},
      {R"({"op":"subscribe","subscriptions":{}})", "\"subscriptions\" must be an array"},
      {R"({"op":"unsubscribe"})", "\"subscriptionIds\" must be an array"},
  };
  for (const auto& [text, problem] : cases) {
    const auto request = parseClientText(text);
    EXPECT_EQ(request.op, ClientRequest::Op::invalid) << text;
    ASSERT_EQ(request.problems.size(), 1u) << text;
    EXPECT_NE(request.problems[0].find(problem), std::string::npos)
        << text << " -> " << request.problems[0];
  }
}

}  // namespace
}  // namespace sgraphs::foxglove::protocol
