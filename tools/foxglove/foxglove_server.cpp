#include "tools/foxglove/foxglove_server.hpp"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <utility>
#include <vector>
#include <websocketpp/config/asio_no_tls.hpp>
#include <websocketpp/server.hpp>

namespace sgraphs::foxglove {
namespace {

using Endpoint = websocketpp::server<websocketpp::config::asio>;
using Hdl = websocketpp::connection_hdl;
using Opcode = websocketpp::frame::opcode::value;
using protocol::ClientRequest;

constexpr auto kShutdownBound = std::chrono::seconds(1);
constexpr std::size_t kMaxClientMessageBytes = 1u << 20;

struct Channel {
  ChannelSpec spec;
  std::shared_ptr<const std::string> latched;  // the last payload published, if any
  std::uint64_t latched_time_ns = 0;
};

struct Client {
  std::map<std::uint32_t, ChannelId> channel_of;       // subscription id -> channel
  std::map<ChannelId, std::uint32_t> subscription_of;  // channel -> subscription id
};

// A frame for one client, built under the lock and sent outside it.
struct Outgoing {
  Hdl hdl;
  std::string frame;
  Opcode opcode;
};

}  // namespace

struct FoxgloveServer::Impl {
  ServerOptions options;
  Endpoint endpoint;
  std::thread thread;
  int port = 0;

  mutable std::mutex mutex;  // channels, clients, next_id
  std::map<ChannelId, Channel> channels;
  std::map<Hdl, Client, std::owner_less<Hdl>> clients;
  ChannelId next_id = 1;

  std::atomic<std::uint64_t> connections{0}, rejected{0}, bad{0}, sent{0}, dropped{0};

  std::mutex done_mutex;
  std::condition_variable done_cv;
  bool done = false;

  // On the asio thread: hands one frame to the client's socket unless its buffer is full.
  void sendNow(const Outgoing& out) {
    std::error_code ec;
    const auto con = endpoint.get_con_from_hdl(out.hdl, ec);
    if (ec || con->get_state() != websocketpp::session::state::open) return;
    const bool data = out.opcode == websocketpp::frame::opcode::binary;
    if (data && con->get_buffered_amount() > options.max_buffered_bytes) {
      ++dropped;
      return;
    }
    ec = con->send(out.frame.data(), out.frame.size(), out.opcode);
    if (!ec && data) ++sent;
  }

  // From any thread: the frames go out on the asio thread, in the order queued.
  void queue(std::vector<Outgoing> outs) {
    if (outs.empty()) return;
    asio::post(endpoint.get_io_service(), [this, outs = std::move(outs)] {
      for (const auto& out : outs) sendNow(out);
    });
  }

  void replyStatus(const Hdl& hdl, const std::string& message) {
    ++bad;
    sendNow({hdl, protocol::status(protocol::StatusLevel::error, message),
             websocketpp::frame::opcode::text});
  }

  bool onValidate(const Hdl& hdl) {
    const auto con = endpoint.get_con_from_hdl(hdl);
    for (const auto& offered : con->get_requested_subprotocols()) {
      if (offered == kSubprotocol) {
        con->select_subprotocol(kSubprotocol);
        return true;
      }
    }
    ++rejected;
    con->set_status(websocketpp::http::status_code::bad_request);
    con->set_body(std::string("this server speaks only the subprotocol ") + kSubprotocol + "\n");
    return false;
  }

  void onOpen(const Hdl& hdl) {
    std::vector<std::pair<ChannelId, ChannelSpec>> current;
    {
      std::lock_guard<std::mutex> lock(mutex);
      clients.emplace(hdl, Client{});
      for (const auto& [id, channel] : channels) current.emplace_back(id, channel.spec);
    }
    ++connections;
    sendNow({hdl, protocol::serverInfo(options.name), websocketpp::frame::opcode::text});
    sendNow({hdl, protocol::advertise(current), websocketpp::frame::opcode::text});
  }

  void onClose(const Hdl& hdl) {
    std::lock_guard<std::mutex> lock(mutex);
    clients.erase(hdl);
  }

  // Subscriptions to unknown channels, or that reuse an id or a channel, are refused.
  void onSubscribe(const Hdl& hdl, const ClientRequest& request,
                   std::vector<std::string>& problems) {
    std::vector<Outgoing> latched;
    {
      std::lock_guard<std::mutex> lock(mutex);
      const auto client = clients.find(hdl);
      if (client == clients.end()) return;
      Client& c = client->second;
      for (const auto& [id, channel_id] : request.subscriptions) {
        const auto channel = channels.find(channel_id);
        if (channel == channels.end()) {
          problems.push_back("subscribe: unknown channel " + std::to_string(channel_id));
        } else if (c.channel_of.count(id)) {
          problems.push_back("subscribe: subscription id " + std::to_string(id) + " is in use");
        } else if (c.subscription_of.count(channel_id)) {
          problems.push_back("subscribe: channel " + std::to_string(channel_id) +
                             " is already subscribed");
        } else {
          c.channel_of[id] = channel_id;
          c.subscription_of[channel_id] = id;
          if (channel->second.latched) {
            latched.push_back({hdl,
                               protocol::messageData(id, channel->second.latched_time_ns,
                                                     *channel->second.latched),
                               websocketpp::frame::opcode::binary});
          }
        }
      }
    }
    for (const auto& out : latched) sendNow(out);
  }

  void onUnsubscribe(const Hdl& hdl, const ClientRequest& request,
                     std::vector<std::string>& problems) {
    std::lock_guard<std::mutex> lock(mutex);
    const auto client = clients.find(hdl);
    if (client == clients.end()) return;
    for (const auto id : request.subscription_ids) {
      const auto sub = client->second.channel_of.find(id);
      if (sub == client->second.channel_of.end()) {
        problems.push_back("unsubscribe: unknown subscription " + std::to_string(id));
        continue;
      }
      client->second.subscription_of.erase(sub->second);
      client->second.channel_of.erase(sub);
    }
  }

  void onMessage(const Hdl& hdl, const Endpoint::message_ptr& message) {
    if (message->get_opcode() != websocketpp::frame::opcode::text) {
      replyStatus(hdl, "binary client messages are not supported (no clientPublish capability)");
      return;
    }
    ClientRequest request = protocol::parseClientText(message->get_payload());
    std::vector<std::string> problems = std::move(request.problems);
    if (request.op == ClientRequest::Op::subscribe) onSubscribe(hdl, request, problems);
    if (request.op == ClientRequest::Op::unsubscribe) onUnsubscribe(hdl, request, problems);
    for (const auto& problem : problems) replyStatus(hdl, problem);
  }

  // One text message to every client.
  std::vector<Outgoing> toAll(const std::string& text) const {
    std::vector<Outgoing> outs;
    for (const auto& entry : clients)
      outs.push_back({entry.first, text, websocketpp::frame::opcode::text});
    return outs;
  }
};

FoxgloveServer::FoxgloveServer(const ServerOptions& options) : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.options = options;
  const std::string where = options.address + ":" + std::to_string(options.port);
  auto fail = [&](const std::string& reason) {
    throw std::runtime_error("foxglove: cannot listen on " + where + ": " + reason);
  };
  if (options.port < 0 || options.port > 65535) fail("port out of range 0-65535");
  std::error_code ec;
  const auto address = asio::ip::make_address(options.address, ec);
  if (ec) fail("not an IP address");

  s.endpoint.clear_access_channels(websocketpp::log::alevel::all);
  s.endpoint.clear_error_channels(websocketpp::log::elevel::all);
  s.endpoint.init_asio(ec);
  if (ec) fail(ec.message());
  s.endpoint.set_reuse_addr(true);
  s.endpoint.set_max_message_size(kMaxClientMessageBytes);
  s.endpoint.set_validate_handler([&s](Hdl hdl) { return s.onValidate(hdl); });
  s.endpoint.set_open_handler([&s](Hdl hdl) { s.onOpen(hdl); });
  s.endpoint.set_close_handler([&s](Hdl hdl) { s.onClose(hdl); });
  s.endpoint.set_fail_handler([&s](Hdl hdl) { s.onClose(hdl); });
  s.endpoint.set_message_handler([&s](Hdl hdl, Endpoint::message_ptr m) { s.onMessage(hdl, m); });

  s.endpoint.listen(asio::ip::tcp::endpoint(address, static_cast<unsigned short>(options.port)),
                    ec);
  if (ec) fail(ec.message());
  const auto local = s.endpoint.get_local_endpoint(ec);
  if (ec) fail(ec.message());
  s.port = local.port();
  s.endpoint.start_accept(ec);
  if (ec) fail(ec.message());

  s.thread = std::thread([&s] {
    for (;;) {
      try {
        s.endpoint.run();  // returns once stopped, or once listening and every connection ended
        break;
      } catch (const std::exception&) {
        // A handler threw; the connection it served is lost, the server goes on.
      }
    }
    std::lock_guard<std::mutex> lock(s.done_mutex);
    s.done = true;
    s.done_cv.notify_all();
  });
}

FoxgloveServer::~FoxgloveServer() {
  Impl& s = *impl_;
  asio::post(s.endpoint.get_io_service(), [&s] {
    std::error_code ec;
    s.endpoint.stop_listening(ec);
    std::vector<Hdl> open;
    {
      std::lock_guard<std::mutex> lock(s.mutex);
      for (const auto& entry : s.clients) open.push_back(entry.first);
    }
    for (const auto& hdl : open)
      s.endpoint.close(hdl, websocketpp::close::status::going_away, "server stopped", ec);
  });
  {
    std::unique_lock<std::mutex> lock(s.done_mutex);
    if (!s.done_cv.wait_for(lock, kShutdownBound, [&s] { return s.done; })) s.endpoint.stop();
  }
  s.thread.join();
}

int FoxgloveServer::port() const { return impl_->port; }

int FoxgloveServer::clients() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return static_cast<int>(impl_->clients.size());
}

ChannelId FoxgloveServer::advertise(const ChannelSpec& channel) {
  Impl& s = *impl_;
  std::vector<Outgoing> outs;
  ChannelId id = 0;
  {
    std::lock_guard<std::mutex> lock(s.mutex);
    id = s.next_id++;
    s.channels[id] = Channel{channel, nullptr, 0};
    outs = s.toAll(protocol::advertise({{id, channel}}));
  }
  s.queue(std::move(outs));
  return id;
}

void FoxgloveServer::unadvertise(ChannelId channel) {
  Impl& s = *impl_;
  std::vector<Outgoing> outs;
  {
    std::lock_guard<std::mutex> lock(s.mutex);
    if (!s.channels.erase(channel)) return;
    for (auto& [hdl, client] : s.clients) {
      const auto sub = client.subscription_of.find(channel);
      if (sub == client.subscription_of.end()) continue;
      client.channel_of.erase(sub->second);
      client.subscription_of.erase(sub);
    }
    outs = s.toAll(protocol::unadvertise({channel}));
  }
  s.queue(std::move(outs));
}

bool FoxgloveServer::publish(ChannelId channel, std::uint64_t log_time_ns,
                             const std::string& json) {
  Impl& s = *impl_;
  auto payload = std::make_shared<const std::string>(json);
  std::vector<Outgoing> outs;
  {
    std::lock_guard<std::mutex> lock(s.mutex);
    const auto it = s.channels.find(channel);
    if (it == s.channels.end()) return false;
    it->second.latched = payload;
    it->second.latched_time_ns = log_time_ns;
    for (const auto& [hdl, client] : s.clients) {
      const auto sub = client.subscription_of.find(channel);
      if (sub != client.subscription_of.end()) {
        outs.push_back({hdl, protocol::messageData(sub->second, log_time_ns, *payload),
                        websocketpp::frame::opcode::binary});
      }
    }
  }
  s.queue(std::move(outs));
  return true;
}

ServerCounters FoxgloveServer::counters() const {
  const Impl& s = *impl_;
  return {s.connections.load(), s.rejected.load(), s.bad.load(), s.sent.load(), s.dropped.load()};
}

}  // namespace sgraphs::foxglove
