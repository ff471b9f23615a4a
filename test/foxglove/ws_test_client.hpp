// A raw WebSocket client for the Foxglove server tests (websocketpp's client on a thread of its
// own): it sends whatever text or bytes a test asks for and collects what the server sends, so
// that tests can also send what a well-behaved Foxglove client never would. Tests only.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstring>
#include <functional>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>
#include <vector>
#include <websocketpp/client.hpp>
#include <websocketpp/config/asio_no_tls_client.hpp>

namespace sgraphs::test {

// One messageData frame as received.
struct DataFrame {
  std::uint32_t subscription = 0;
  std::uint64_t log_time_ns = 0;
  std::string payload;
};

class WsTestClient {
 public:
  using Client = websocketpp::client<websocketpp::config::asio_client>;

  // Connects to ws://127.0.0.1:port offering `subprotocol` (none if empty).
  explicit WsTestClient(int port, const std::string& subprotocol = "foxglove.websocket.v1") {
    client_.clear_access_channels(websocketpp::log::alevel::all);
    client_.clear_error_channels(websocketpp::log::elevel::all);
    client_.init_asio();
    client_.set_open_handler([this](websocketpp::connection_hdl) { setState(State::open); });
    client_.set_fail_handler([this](websocketpp::connection_hdl hdl) {
      std::error_code ec;
      const auto con = client_.get_con_from_hdl(hdl, ec);
      std::lock_guard<std::mutex> lock(mutex_);
      if (!ec) failed_status_ = static_cast<int>(con->get_response_code());
      state_ = State::failed;
      cv_.notify_all();
    });
    client_.set_close_handler([this](websocketpp::connection_hdl) { setState(State::closed); });
    client_.set_message_handler([this](websocketpp::connection_hdl, Client::message_ptr m) {
      std::lock_guard<std::mutex> lock(mutex_);
      if (m->get_opcode() == websocketpp::frame::opcode::text) {
        texts_.push_back(nlohmann::json::parse(m->get_payload(), nullptr, false));
      } else {
        binaries_.push_back(m->get_payload());
      }
      cv_.notify_all();
    });
    std::error_code ec;
    auto con = client_.get_connection("ws://127.0.0.1:" + std::to_string(port), ec);
    if (ec) throw std::runtime_error("test client: " + ec.message());
    if (!subprotocol.empty()) con->add_subprotocol(subprotocol);
    hdl_ = con->get_handle();
    client_.connect(con);
    thread_ = std::thread([this] { client_.run(); });
  }

  ~WsTestClient() {
    close();
    thread_.join();
  }

  // Waits until the handshake ended: true if open.
  bool waitOpen(std::chrono::milliseconds timeout = std::chrono::seconds(5)) {
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait_for(lock, timeout, [this] { return state_ != State::connecting; });
    return state_ == State::open;
  }
  bool waitClosed(std::chrono::milliseconds timeout = std::chrono::seconds(5)) {
    std::unique_lock<std::mutex> lock(mutex_);
    return cv_.wait_for(lock, timeout,
                        [this] { return state_ == State::closed || state_ == State::failed; });
  }

  void sendText(const std::string& text) {
    std::error_code ec;
    client_.send(hdl_, text, websocketpp::frame::opcode::text, ec);
  }
  void sendJson(const nlohmann::json& message) { sendText(message.dump()); }
  void sendBinary(const std::string& bytes) {
    std::error_code ec;
    client_.send(hdl_, bytes, websocketpp::frame::opcode::binary, ec);
  }

  void close() {
    std::error_code ec;
    client_.close(hdl_, websocketpp::close::status::normal, "", ec);
  }

  // The first text message (from the start) for which `match` holds, waiting up to `timeout`.
  std::optional<nlohmann::json> waitText(
      const std::function<bool(const nlohmann::json&)>& match,
      std::chrono::milliseconds timeout = std::chrono::seconds(5)) {
    std::unique_lock<std::mutex> lock(mutex_);
    std::optional<nlohmann::json> found;
    cv_.wait_for(lock, timeout, [&] {
      for (const auto& t : texts_) {
        if (match(t)) {
          found = t;
          return true;
        }
      }
      return false;
    });
    return found;
  }
  std::optional<nlohmann::json> waitOp(
      const std::string& op, std::size_t nth = 0,
      std::chrono::milliseconds timeout = std::chrono::seconds(5)) {
    std::unique_lock<std::mutex> lock(mutex_);
    std::optional<nlohmann::json> found;
    cv_.wait_for(lock, timeout, [&] {
      std::size_t seen = 0;
      for (const auto& t : texts_) {
        if (t.is_object() && t.value("op", "") == op && seen++ == nth) {
          found = t;
          return true;
        }
      }
      return false;
    });
    return found;
  }

  // Waits until at least `count` binary frames arrived; returns all received so far.
  std::vector<DataFrame> waitData(std::size_t count,
                                  std::chrono::milliseconds timeout = std::chrono::seconds(5)) {
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait_for(lock, timeout, [&] { return binaries_.size() >= count; });
    std::vector<DataFrame> frames;
    for (const auto& b : binaries_) frames.push_back(decode(b));
    return frames;
  }
  // Waits until at least `count` binary frames arrived; returns how many did.
  std::size_t waitDataCount(std::size_t count,
                            std::chrono::milliseconds timeout = std::chrono::seconds(5)) {
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait_for(lock, timeout, [&] { return binaries_.size() >= count; });
    return binaries_.size();
  }
  std::size_t textCount(const std::string& op) {
    std::lock_guard<std::mutex> lock(mutex_);
    std::size_t n = 0;
    for (const auto& t : texts_) n += t.is_object() && t.value("op", "") == op;
    return n;
  }

  // The subprotocol the server selected (its handshake response header).
  std::string subprotocol() {
    std::error_code ec;
    auto con = client_.get_con_from_hdl(hdl_, ec);
    return ec ? std::string() : con->get_response_header("Sec-WebSocket-Protocol");
  }
  // The HTTP status of a refused handshake (0 if it was not refused).
  int refusedStatus() {
    std::lock_guard<std::mutex> lock(mutex_);
    return failed_status_;
  }

 private:
  enum class State { connecting, open, failed, closed };

  static DataFrame decode(const std::string& b) {
    DataFrame f;
    if (b.size() < 13 || static_cast<std::uint8_t>(b[0]) != 0x01) return f;
    for (int i = 0; i < 4; ++i)
      f.subscription |= std::uint32_t(static_cast<std::uint8_t>(b[1 + i])) << (8 * i);
    for (int i = 0; i < 8; ++i)
      f.log_time_ns |= std::uint64_t(static_cast<std::uint8_t>(b[5 + i])) << (8 * i);
    f.payload = b.substr(13);
    return f;
  }

  void setState(State s) {
    std::lock_guard<std::mutex> lock(mutex_);
    state_ = s;
    cv_.notify_all();
  }

  Client client_;
  websocketpp::connection_hdl hdl_;
  std::thread thread_;
  std::mutex mutex_;
  std::condition_variable cv_;
  State state_ = State::connecting;
  int failed_status_ = 0;
  std::vector<nlohmann::json> texts_;
  std::vector<std::string> binaries_;
};

}  // namespace sgraphs::test
