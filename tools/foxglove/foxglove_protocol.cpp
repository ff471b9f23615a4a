#include "tools/foxglove/foxglove_protocol.hpp"

#include <cstring>
#include <nlohmann/json.hpp>

namespace sgraphs::foxglove::protocol {
namespace {

using Json = nlohmann::json;

constexpr std::uint8_t kMessageDataOpcode = 0x01;
constexpr std::size_t kMessageDataHeader = 1 + 4 + 8;

// A u32 from a JSON value that is a non-negative integer small enough.
bool asU32(const Json& value, std::uint32_t& out) {
  if (!value.is_number_integer()) return false;
  if (value.is_number_unsigned()) {
    const auto v = value.get<std::uint64_t>();
    if (v > 0xffffffffu) return false;
    out = static_cast<std::uint32_t>(v);
    return true;
  }
  const auto v = value.get<std::int64_t>();
  if (v < 0 || v > 0xffffffffLL) return false;
  out = static_cast<std::uint32_t>(v);
  return true;
}

bool fieldU32(const Json& object, const char* key, std::uint32_t& out) {
  if (!object.is_object()) return false;
  const auto it = object.find(key);
  return it != object.end() && asU32(*it, out);
}

ClientRequest invalid(std::string problem) {
  ClientRequest request;
  request.problems.push_back(std::move(problem));
  return request;
}

}  // namespace

std::string serverInfo(const std::string& name) {
  return Json{{"op", "serverInfo"},
              {"name", name},
              {"capabilities", Json::array()},
              {"supportedEncodings", Json::array({"json"})}}
      .dump();
}

std::string advertise(const std::vector<std::pair<ChannelId, ChannelSpec>>& channels) {
  Json list = Json::array();
  for (const auto& [id, spec] : channels) {
    list.push_back({{"id", id},
                    {"topic", spec.topic},
                    {"encoding", "json"},
                    {"schemaName", spec.schema_name},
                    {"schema", spec.schema},
                    {"schemaEncoding", "jsonschema"}});
  }
  return Json{{"op", "advertise"}, {"channels", std::move(list)}}.dump();
}

std::string unadvertise(const std::vector<ChannelId>& channels) {
  return Json{{"op", "unadvertise"}, {"channelIds", channels}}.dump();
}

std::string status(StatusLevel level, const std::string& message) {
  return Json{{"op", "status"}, {"level", static_cast<int>(level)}, {"message", message}}.dump();
}

std::string messageData(std::uint32_t subscription, std::uint64_t log_time_ns,
                        const std::string& payload) {
  std::string frame(kMessageDataHeader + payload.size(), '\0');
  frame[0] = static_cast<char>(kMessageDataOpcode);
  for (int i = 0; i < 4; ++i) frame[1 + i] = static_cast<char>((subscription >> (8 * i)) & 0xff);
  for (int i = 0; i < 8; ++i) frame[5 + i] = static_cast<char>((log_time_ns >> (8 * i)) & 0xff);
  if (!payload.empty())
    std::memcpy(frame.data() + kMessageDataHeader, payload.data(), payload.size());
  return frame;
}

ClientRequest parseClientText(const std::string& text) {
  const Json message = Json::parse(text, nullptr, false);
  if (message.is_discarded() || !message.is_object())
    return invalid("client message is not a JSON object");
  const auto op = message.find("op");
  if (op == message.end() || !op->is_string())
    return invalid("client message has no string \"op\"");

  ClientRequest request;
  if (*op == "subscribe") {
    const auto list = message.find("subscriptions");
    if (list == message.end() || !list->is_array())
      return invalid("subscribe: \"subscriptions\" must be an array");
    request.op = ClientRequest::Op::subscribe;
    for (const auto& entry : *list) {
      Subscription s;
      if (fieldU32(entry, "id", s.id) && fieldU32(entry, "channelId", s.channel)) {
        request.subscriptions.push_back(s);
      } else {
        request.problems.push_back("subscribe: " + entry.dump() +
                                   " needs an unsigned 32-bit \"id\" and \"channelId\"");
      }
    }
  } else if (*op == "unsubscribe") {
    const auto list = message.find("subscriptionIds");
    if (list == message.end() || !list->is_array())
      return invalid("unsubscribe: \"subscriptionIds\" must be an array");
    request.op = ClientRequest::Op::unsubscribe;
    for (const auto& entry : *list) {
      std::uint32_t id = 0;
      if (asU32(entry, id)) {
        request.subscription_ids.push_back(id);
      } else {
        request.problems.push_back("unsubscribe: " + entry.dump() + " is not a subscription id");
      }
    }
  } else {
    return invalid("unsupported op \"" + op->get<std::string>() + "\"");
  }
  return request;
}

}  // namespace sgraphs::foxglove::protocol
