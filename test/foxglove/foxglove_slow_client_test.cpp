// A client that stops reading loses messages once its send buffer is full; the publisher and the
// other clients go on, and shutdown does not wait for it. The stuck client is a bare socket: it
// does the WebSocket handshake, subscribes, and never reads again.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <memory>
#include <string>

#include "test/foxglove/ws_test_client.hpp"
#include "tools/foxglove/foxglove_server.hpp"

namespace sgraphs::foxglove {
namespace {

// A WebSocket client that only writes after its handshake.
class StuckClient {
 public:
  explicit StuckClient(int port) {
    fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    if (fd_ < 0) throw std::runtime_error("socket");
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(static_cast<std::uint16_t>(port));
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (::connect(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0)
      throw std::runtime_error("connect");
    write(
        "GET / HTTP/1.1\r\nHost: 127.0.0.1\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
        "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n"
        "Sec-WebSocket-Protocol: foxglove.websocket.v1\r\n\r\n");
    // The response header, byte by byte so that nothing after it is read.
    std::string header;
    char c = 0;
    while (header.size() < 4096 && header.find("\r\n\r\n") == std::string::npos &&
           ::read(fd_, &c, 1) == 1)
      header += c;
    if (header.rfind("HTTP/1.1 101", 0) != 0) throw std::runtime_error("handshake: " + header);
  }
  ~StuckClient() { ::close(fd_); }

  // A client text frame: FIN + text opcode, masked (key 0, so the payload goes as it is).
  void sendText(const std::string& text) {
    if (text.size() >= 126) throw std::runtime_error("test frames are short");
    std::string frame = {
        static_cast<char>(0x81), static_cast<char>(0x80 | text.size()), 0, 0, 0, 0};
    write(frame + text);
  }

 private:
  void write(const std::string& bytes) {
    if (::send(fd_, bytes.data(), bytes.size(), MSG_NOSIGNAL) !=
        static_cast<ssize_t>(bytes.size())) {
      throw std::runtime_error("send");
    }
  }
  int fd_ = -1;
};

TEST(FoxgloveServer, DropsMessagesForAClientThatStoppedReading) {
  ServerOptions options;
  options.max_buffered_bytes = 256u << 10;
  auto owned = std::make_unique<FoxgloveServer>(options);
  FoxgloveServer& server = *owned;
  const ChannelId map = server.advertise({"/map", "test.Map", "{}"});

  StuckClient stuck(server.port());
  stuck.sendText(R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":)" +
                 std::to_string(map) + "}]}");
  test::WsTestClient reader(server.port());
  ASSERT_TRUE(reader.waitOpen());
  ASSERT_TRUE(reader.waitOp("advertise"));
  reader.sendJson({{"op", "subscribe"}, {"subscriptions", {{{"id", 2}, {"channelId", map}}}}});
  reader.sendText("sync");  // both subscriptions are in place once this is answered
  ASSERT_TRUE(reader.waitOp("status"));
  ASSERT_EQ(server.clients(), 2);

  // 200 messages of 64 KiB (12.5 MiB, more than loopback's socket buffers hold), each published
  // once the reader has the one before: the reader never lags, the stuck client does.
  constexpr int kMessages = 200;
  const std::string payload = "\"" + std::string(64u << 10, 'm') + "\"";
  for (int i = 1; i <= kMessages; ++i) {
    ASSERT_TRUE(server.publish(map, i, payload));
    ASSERT_EQ(reader.waitDataCount(i), std::size_t(i)) << "message " << i;
  }
  const auto frames = reader.waitData(kMessages);
  for (int i = 0; i < kMessages; ++i) ASSERT_EQ(frames[i].log_time_ns, std::uint64_t(i + 1));

  const ServerCounters counters = server.counters();
  EXPECT_GT(counters.messages_dropped, 0u);
  // Everything the reader got, plus what went into the stuck client's socket before it filled.
  EXPECT_EQ(counters.messages_sent + counters.messages_dropped, 2u * kMessages);
  EXPECT_EQ(server.clients(), 2);

  // Shutdown ends although the stuck client cannot take a close frame (its socket is full).
  const auto start = std::chrono::steady_clock::now();
  owned.reset();
  EXPECT_LT(std::chrono::steady_clock::now() - start,
            std::chrono::seconds(10));  // a hang, not speed
  EXPECT_TRUE(reader.waitClosed());
}

}  // namespace
}  // namespace sgraphs::foxglove
