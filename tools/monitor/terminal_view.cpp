#include "tools/monitor/terminal_view.hpp"

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <set>
#include <sstream>

namespace sgraphs::monitor {

namespace {

std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
std::string format(const char* fmt, ...) {
  char buffer[512];
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(buffer, sizeof(buffer), fmt, args);
  va_end(args);
  return buffer;
}

double yawDeg(const Eigen::Isometry3d& T) {
  return std::atan2(T.rotation()(1, 0), T.rotation()(0, 0)) * 180.0 / M_PI;
}

std::string joined(const std::vector<std::string>& names, const char* separator) {
  std::string text;
  for (const auto& n : names) text += (text.empty() ? "" : separator) + n;
  return text;
}

}  // namespace

std::string fleetTable(const FleetModel& model, const std::string& reference, int domain, double now_s) {
  std::ostringstream out;
  out << format("sgraphs-monitor  domain %d  agents %zu (alive %zu)  reference %s\n\n", domain,
                model.agents().size(), model.aliveCount(now_s), reference.empty() ? "-" : reference.c_str());
  out << format("%-16s %-9s %-5s %7s %9s %6s %6s %6s %8s\n", "AGENT", "STATE", "ALIVE", "AGE s",
                "KEYFRAMES", "ROOMS", "PLANES", "PEERS", "REJECTED");
  for (const auto& [name, v] : model.agents()) {
    out << format("%-16s %-9s %-5s %7.1f %9u %6u %6u %6u %8llu\n", name.c_str(),
                  v.has_status ? v.status.state.c_str() : "?", model.alive(name, now_s) ? "yes" : "no",
                  now_s - v.last_seen_s, v.status.keyframes, v.status.rooms, v.status.planes,
                  v.status.peers, static_cast<unsigned long long>(v.status.samples_rejected));
  }
  out << "\nALIGNMENTS (T_self_peer)\n";
  bool any = false;
  for (const auto& [name, v] : model.agents()) {
    for (const auto& [peer, a] : v.alignments) {
      const Eigen::Vector3d t = a.T_self_peer.translation();
      out << format("  %s <- %s  rev %u  score %.2f  rooms %zu  x %.2f y %.2f yaw %.1f deg%s\n",
                    name.c_str(), peer.c_str(), a.revision, a.score, a.rooms, t.x(), t.y(),
                    yawDeg(a.T_self_peer), a.withdrawn ? "  WITHDRAWN" : "");
      any = true;
    }
  }
  if (!any) out << "  none\n";
  out << "\nCHAINS from " << (reference.empty() ? "-" : reference) << "\n";
  any = false;
  if (!reference.empty()) {
    for (const Chain& c : model.reachable(reference)) {
      if (c.path.size() < 2) continue;
      const std::vector<std::string> via(c.path.begin() + 1, c.path.end() - 1);
      out << "  " << reference << " -> " << c.path.back()
          << (c.direct() ? "  direct" : "  via " + joined(via, ", ")) << '\n';
      any = true;
    }
  }
  if (!any) out << "  none\n";
  out << "\nTRAFFIC (samples/s, bytes/s of serialized samples, by writer)\n";
  std::set<std::string> topics;
  for (const auto& [name, v] : model.agents())
    for (const auto& [topic, meter] : v.traffic) topics.insert(topic);
  for (const auto& topic : topics) {
    out << format("  %-26s", topic.c_str());
    for (const auto& [name, v] : model.agents()) {
      const auto it = v.traffic.find(topic);
      if (it == v.traffic.end()) continue;
      out << format("  %s %.1f/s %.0f B/s", name.c_str(), it->second.samplesPerS(now_s),
                    it->second.bytesPerS(now_s));
    }
    out << '\n';
  }
  out << "\nREJECTED by the monitor:";
  if (model.rejected().empty()) out << " none";
  for (const auto& [reason, n] : model.rejected()) out << ' ' << reason << '=' << n;
  out << '\n';
  return out.str();
}

std::string fleetLogLines(const FleetModel& model, const std::string& reference, double now_s) {
  std::ostringstream out;
  for (const auto& [name, v] : model.agents()) {
    double bytes_per_s = 0.0;
    for (const auto& [topic, meter] : v.traffic) bytes_per_s += meter.bytesPerS(now_s);
    std::vector<std::string> links;
    for (const std::string& peer : model.linkedPeers(name)) links.push_back(peer);
    std::string chain = "-";
    if (!reference.empty() && name != reference) {
      if (const auto c = model.chain(reference, name))
        chain = c->direct() ? "direct" : "via " + joined({c->path.begin() + 1, c->path.end() - 1}, ",");
      else
        chain = "unlinked";
    }
    out << format("agent=%s state=%s alive=%s age=%.1fs keyframes=%u rooms=%u planes=%u "
                  "rooms_seen=%zu planes_seen=%zu linked=%s chain=%s bytes_per_s=%.0f rejected=%llu\n",
                  name.c_str(), v.has_status ? v.status.state.c_str() : "?",
                  model.alive(name, now_s) ? "yes" : "no", now_s - v.last_seen_s, v.status.keyframes,
                  v.status.rooms, v.status.planes, v.rooms.size(), v.planes.size(),
                  links.empty() ? "-" : joined(links, ",").c_str(), chain.c_str(), bytes_per_s,
                  static_cast<unsigned long long>(v.status.samples_rejected));
  }
  return out.str();
}

}  // namespace sgraphs::monitor
