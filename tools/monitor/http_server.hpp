// A small HTTP/1.0 server for the monitor's page and JSON: plain POSIX sockets, one thread, one
// connection at a time with 1 s send/receive timeouts, GET only, bodies served from copies the
// monitor replaces each refresh. It never touches the fleet model, so it cannot hold up DDS.
#pragma once

#include <atomic>
#include <map>
#include <mutex>
#include <string>
#include <thread>

namespace sgraphs::monitor {

class HttpServer {
 public:
  // Binds address:port (port 0 = any free one). Throws std::runtime_error naming the address and
  // the reason when it cannot.
  HttpServer(const std::string& address, int port);
  ~HttpServer();
  HttpServer(const HttpServer&) = delete;
  HttpServer& operator=(const HttpServer&) = delete;

  // What GET `path` (query string ignored) answers from now on.
  void set(const std::string& path, const std::string& content_type, std::string body);
  int port() const { return port_; }
  std::uint64_t requests() const { return requests_.load(); }

 private:
  struct Body {
    std::string content_type, body;
  };
  void run();
  void serve(int client);

  int listener_ = -1;
  int port_ = 0;
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> requests_{0};
  std::mutex mutex_;
  std::map<std::string, Body> bodies_;
  std::thread thread_;
};

}  // namespace sgraphs::monitor
