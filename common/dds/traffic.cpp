#include "common/dds/traffic.hpp"

namespace sgraphs::dds {

std::uint64_t wireBytes(std::uint64_t serialized) {
  const std::uint64_t payload = serialized + 4;
  // A sample that fits one UDP datagram (64 KB on loopback and in Fast DDS) goes as DATA.
  if (payload + kDatagramOverheadBytes <= 65500) return payload + kDatagramOverheadBytes;
  const std::uint64_t fragments = (payload + kFragmentBytes - 1) / kFragmentBytes;
  return payload + fragments * kFragmentOverheadBytes;
}

std::uint64_t sentBytes(std::uint64_t serialized, std::uint64_t remote_readers, bool multicast) {
  if (remote_readers == 0) return 0;
  // A group datagram has no INFO_DST; with one matched reader the capture shows the datagram
  // addressed to it (construction_site, two agents: 16 B more per sample than the group rule).
  if (multicast && remote_readers > 1) return wireBytes(serialized) - kInfoDstBytes;
  return remote_readers * wireBytes(serialized);
}

TopicTraffic& TrafficCounters::topic(const std::string& name) {
  std::lock_guard<std::mutex> lock(mutex_);
  return topics_[name];
}

std::map<std::string, TrafficCounters::Totals> TrafficCounters::snapshot() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::map<std::string, Totals> out;
  for (const auto& [name, t] : topics_) {
    out[name] = Totals{t.samples_sent.load(), t.bytes_sent.load(), t.samples_received.load(),
                       t.bytes_received.load(), t.samples_lost.load(), t.writes_failed.load()};
  }
  return out;
}

TrafficCounters::Totals TrafficCounters::total() const {
  Totals sum;
  for (const auto& [name, t] : snapshot()) {
    sum.samples_sent += t.samples_sent;
    sum.bytes_sent += t.bytes_sent;
    sum.samples_received += t.samples_received;
    sum.bytes_received += t.bytes_received;
    sum.samples_lost += t.samples_lost;
    sum.writes_failed += t.writes_failed;
  }
  return sum;
}

void TrafficCounters::add(const std::map<std::string, Totals>& counts) {
  for (const auto& [name, t] : counts) {
    TopicTraffic& topic = this->topic(name);
    topic.samples_sent += t.samples_sent;
    topic.bytes_sent += t.bytes_sent;
    topic.samples_received += t.samples_received;
    topic.bytes_received += t.bytes_received;
  }
}

}  // namespace sgraphs::dds
