// A server of the Foxglove WebSocket protocol (subprotocol foxglove.websocket.v1) for JSON
// channels: it advertises channels to every client, streams the messages of the channels a
// client subscribed to, and keeps the last message of each channel (latched) for clients that
// subscribe later.
//
// On connect a client gets serverInfo (no optional capabilities, supportedEncodings ["json"])
// and an advertise of the current channels. It may send subscribe and unsubscribe; anything
// else (not JSON, an unknown op, an unknown channel or subscription, a binary message) is
// answered with a status message of level 2 (error) and counted.
//
// Threads: asio runs on a thread the server owns. advertise(), unadvertise() and publish() may
// be called from any thread; publish() to a channel nobody subscribed to only stores the
// latched copy. A client that reads too slowly loses messages (counted), it never holds up
// the publisher or other clients. The messages themselves are in foxglove_protocol.hpp.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "tools/foxglove/foxglove_protocol.hpp"

namespace sgraphs::foxglove {

struct ServerOptions {
  std::string address = "127.0.0.1";           // IPv4 or IPv6 address to listen on
  int port = 0;                                // 0: an ephemeral port (port() tells which)
  std::string name = "sgraphs";                // serverInfo.name
  std::size_t max_buffered_bytes = 16u << 20;  // per client; messages beyond it are dropped
};

struct ServerCounters {
  std::uint64_t connections = 0;          // clients accepted since start
  std::uint64_t rejected_handshakes = 0;  // without the foxglove.websocket.v1 subprotocol
  std::uint64_t bad_client_messages = 0;  // answered with a status message
  std::uint64_t messages_sent = 0;        // messageData frames handed to a client's socket
  std::uint64_t messages_dropped = 0;     // not sent: the client's send buffer was full
};

class FoxgloveServer {
 public:
  // Listens at once; throws std::runtime_error "foxglove: cannot listen on ADDR:PORT: reason".
  explicit FoxgloveServer(const ServerOptions& options);
  // Closes every connection and stops the asio thread (bounded: about one second at most).
  ~FoxgloveServer();
  FoxgloveServer(const FoxgloveServer&) = delete;
  FoxgloveServer& operator=(const FoxgloveServer&) = delete;

  int port() const;     // the bound port
  int clients() const;  // clients connected now

  // Advertises a new channel to every client; ids are never reused.
  ChannelId advertise(const ChannelSpec& channel);
  // Unadvertises it (and ends its subscriptions); an unknown id is ignored.
  void unadvertise(ChannelId channel);
  // Sends `json` to the channel's subscribers and keeps it as the channel's latched message.
  // Returns false for an unknown channel.
  bool publish(ChannelId channel, std::uint64_t log_time_ns, const std::string& json);

  ServerCounters counters() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sgraphs::foxglove
