// Bytes and samples per topic, in and out. Counted where samples are written and taken, so that
// what an agent reports can be compared with a packet capture (issue 7).
#pragma once

#include <atomic>
#include <cstdint>
#include <map>
#include <mutex>
#include <string>

namespace sgraphs::dds {

struct TopicTraffic {
  std::atomic<std::uint64_t> samples_sent{0};
  std::atomic<std::uint64_t> bytes_sent{0};
  std::atomic<std::uint64_t> samples_received{0};
  std::atomic<std::uint64_t> bytes_received{0};
};

// Estimated bytes on the wire for one sample of `serialized` bytes delivered to one reader:
// the CDR payload with its encapsulation, plus per datagram the IPv4 (20), UDP (8), RTPS
// header (20), INFO_TS (12) and DATA / DATA_FRAG submessage with key-hash inline QoS (~60).
std::uint64_t wireBytes(std::uint64_t serialized);

class TrafficCounters {
 public:
  TopicTraffic& topic(const std::string& name);
  // A consistent copy for reports: topic -> {samples_sent, bytes_sent, samples_received,
  // bytes_received}.
  struct Totals {
    std::uint64_t samples_sent = 0, bytes_sent = 0, samples_received = 0, bytes_received = 0;
  };
  std::map<std::string, Totals> snapshot() const;
  Totals total() const;

 private:
  mutable std::mutex mutex_;
  std::map<std::string, TopicTraffic> topics_;  // node-based: references stay valid
};

}  // namespace sgraphs::dds
