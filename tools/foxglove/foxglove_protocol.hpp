// The messages of the Foxglove WebSocket protocol (foxglove.websocket.v1) that the server
// speaks, as text and bytes: what it sends (serverInfo, advertise, unadvertise, status, binary
// messageData) and what it reads from clients (subscribe, unsubscribe). No sockets here.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace sgraphs::foxglove {

inline constexpr const char* kSubprotocol = "foxglove.websocket.v1";

using ChannelId = std::uint32_t;

// One channel as the clients see it: JSON messages described by a JSON Schema.
struct ChannelSpec {
  std::string topic;
  std::string schema_name;  // e.g. "foxglove.SceneUpdate"
  std::string schema;       // JSON Schema text (schemaEncoding "jsonschema")
};

namespace protocol {

enum class StatusLevel { info = 0, warning = 1, error = 2 };

// serverInfo: no optional capabilities, supportedEncodings ["json"].
std::string serverInfo(const std::string& name);
std::string advertise(const std::vector<std::pair<ChannelId, ChannelSpec>>& channels);
std::string unadvertise(const std::vector<ChannelId>& channels);
std::string status(StatusLevel level, const std::string& message);
// messageData: opcode 0x01, subscription id (u32 LE), log time (u64 ns LE), payload.
std::string messageData(std::uint32_t subscription, std::uint64_t log_time_ns,
                        const std::string& payload);

struct Subscription {
  std::uint32_t id = 0;  // chosen by the client
  ChannelId channel = 0;
};

// A client's text message. Entries of a list that are malformed are skipped, each with a
// problem; a message that is not a subscribe or unsubscribe is `invalid` with one problem.
struct ClientRequest {
  enum class Op { subscribe, unsubscribe, invalid };
  Op op = Op::invalid;
  std::vector<Subscription> subscriptions;      // Op::subscribe
  std::vector<std::uint32_t> subscription_ids;  // Op::unsubscribe
  std::vector<std::string> problems;
};

ClientRequest parseClientText(const std::string& text);

}  // namespace protocol
}  // namespace sgraphs::foxglove
