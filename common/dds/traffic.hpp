// Bytes and samples per topic, in and out. Counted where samples are written and taken, so that
// what an agent reports can be compared with a packet capture.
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
  // Samples a writer sent that never reached our reader (DDS SampleLost: a gap in the writer's
  // sequence numbers, e.g. a keep-last revision replaced before a lossy link delivered it).
  std::atomic<std::uint64_t> samples_lost{0};
  std::atomic<std::uint64_t> writes_failed{0};  // writes Fast DDS refused
};

// Estimated IP bytes on the wire for one sample of `serialized` CDR bytes sent to one reader:
// the payload with its 4-byte encapsulation header, plus per datagram IPv4 (20), UDP (8),
// RTPS header (20), INFO_DST (16), INFO_TS (12), the DATA submessage header (24; DATA_FRAG
// 36) and the 60-byte vendor submessage (0x80) that this Fast DDS build, compiled with the
// statistics module, appends to every datagram. Fast DDS 2.9 sends no inline QoS with these
// samples. Checked against tshark on loopback (docs/BANDWIDTH.md): 160 bytes per datagram.
// Samples above one datagram go as DATA_FRAG, kFragmentBytes of payload per datagram.
inline constexpr std::uint64_t kDatagramOverheadBytes = 20 + 8 + 20 + 16 + 12 + 24 + 60;
inline constexpr std::uint64_t kFragmentOverheadBytes = kDatagramOverheadBytes + 12;
inline constexpr std::uint64_t kFragmentBytes = 64000;
std::uint64_t wireBytes(std::uint64_t serialized);

// What one write costs the sender: a copy per matched remote reader when user data is unicast;
// one datagram for all of them when two or more readers listen on a multicast group
// (dds.user_multicast, captured: Fast DDS then sends only to the group, without the 16-byte
// INFO_DST); a single reader still gets a datagram addressed to it.
inline constexpr std::uint64_t kInfoDstBytes = 16;
std::uint64_t sentBytes(std::uint64_t serialized, std::uint64_t remote_readers, bool multicast);

class TrafficCounters {
 public:
  TopicTraffic& topic(const std::string& name);
  // A consistent copy for reports: topic -> {samples_sent, bytes_sent, samples_received,
  // bytes_received, samples_lost, writes_failed}.
  struct Totals {
    std::uint64_t samples_sent = 0, bytes_sent = 0, samples_received = 0, bytes_received = 0;
    std::uint64_t samples_lost = 0, writes_failed = 0;
  };
  std::map<std::string, Totals> snapshot() const;
  Totals total() const;
  // Adds counts taken before (a restarted agent's counters go on).
  void add(const std::map<std::string, Totals>& counts);

 private:
  mutable std::mutex mutex_;
  std::map<std::string, TopicTraffic> topics_;  // node-based: references stay valid
};

}  // namespace sgraphs::dds
