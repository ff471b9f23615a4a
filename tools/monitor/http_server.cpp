#include "tools/monitor/http_server.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace sgraphs::monitor {

namespace {

constexpr std::size_t kMaxRequestBytes = 8192;

void sendAll(int fd, const std::string& data) {
  std::size_t sent = 0;
  while (sent < data.size()) {
    const ssize_t n = ::send(fd, data.data() + sent, data.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) return;  // timeout or a closed peer: give up on this client
    sent += static_cast<std::size_t>(n);
  }
}

std::string response(int code, const char* reason, const std::string& type, const std::string& body) {
  return "HTTP/1.0 " + std::to_string(code) + " " + reason + "\r\nContent-Type: " + type +
         "\r\nContent-Length: " + std::to_string(body.size()) +
         "\r\nCache-Control: no-store\r\nConnection: close\r\n\r\n" + body;
}

}  // namespace

HttpServer::HttpServer(const std::string& address, int port) {
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  const std::string where = address + ":" + std::to_string(port);
  if (port < 0 || port > 65535 || inet_pton(AF_INET, address.c_str(), &addr.sin_addr) != 1)
    throw std::runtime_error("http: " + where + " is not an IPv4 address and port");
  listener_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (listener_ < 0) throw std::runtime_error("http: socket: " + std::string(std::strerror(errno)));
  const int one = 1;
  ::setsockopt(listener_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one));
  if (::bind(listener_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0 || ::listen(listener_, 16) != 0) {
    const std::string reason = std::strerror(errno);
    ::close(listener_);
    throw std::runtime_error("http: cannot listen on " + where + ": " + reason);
  }
  socklen_t length = sizeof(addr);
  ::getsockname(listener_, reinterpret_cast<sockaddr*>(&addr), &length);
  port_ = ntohs(addr.sin_port);
  thread_ = std::thread([this] { run(); });
}

HttpServer::~HttpServer() {
  stop_.store(true);
  if (thread_.joinable()) thread_.join();
  ::close(listener_);
}

void HttpServer::set(const std::string& path, const std::string& content_type, std::string body) {
  std::lock_guard<std::mutex> lock(mutex_);
  bodies_[path] = Body{content_type, std::move(body)};
}

void HttpServer::run() {
  while (!stop_.load()) {
    pollfd fd{listener_, POLLIN, 0};
    if (::poll(&fd, 1, 200) <= 0) continue;  // the stop flag is seen within 200 ms
    const int client = ::accept4(listener_, nullptr, nullptr, SOCK_CLOEXEC);
    if (client < 0) continue;
    timeval timeout{1, 0};
    ::setsockopt(client, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof(timeout));
    ::setsockopt(client, SOL_SOCKET, SO_SNDTIMEO, &timeout, sizeof(timeout));
    serve(client);
    ::close(client);
  }
}

void HttpServer::serve(int client) {
  std::string request;
  char buffer[2048];
  while (request.find("\r\n\r\n") == std::string::npos && request.size() < kMaxRequestBytes) {
    const ssize_t n = ::recv(client, buffer, sizeof(buffer), 0);
    if (n <= 0) break;
    request.append(buffer, static_cast<std::size_t>(n));
  }
  requests_ += 1;
  const std::size_t line_end = request.find("\r\n");
  const std::string line = request.substr(0, line_end);
  const std::size_t space = line.find(' '), second = line.find(' ', space + 1);
  if (line.rfind("GET ", 0) != 0 || second == std::string::npos) {
    sendAll(client, response(400, "Bad Request", "text/plain", "only GET is served\n"));
    return;
  }
  std::string path = line.substr(space + 1, second - space - 1);
  path = path.substr(0, path.find('?'));
  Body body;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = bodies_.find(path);
    if (it == bodies_.end()) {
      body.content_type.clear();
    } else {
      body = it->second;
    }
  }
  if (body.content_type.empty()) {
    sendAll(client, response(404, "Not Found", "text/plain", "no such page: " + path + "\n"));
    return;
  }
  sendAll(client, response(200, "OK", body.content_type, body.body));
}

}  // namespace sgraphs::monitor
