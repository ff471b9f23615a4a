// Samples and bytes per second over a sliding window: the events of the last `window_s` seconds,
// summed and divided by the window. Totals since the start are kept beside.
#pragma once

#include <cstdint>
#include <deque>
#include <utility>

namespace sgraphs::monitor {

class RateMeter {
 public:
  explicit RateMeter(double window_s = 5.0) : window_s_(window_s) {}

  void add(std::uint64_t bytes, double now_s) {
    events_.emplace_back(now_s, bytes);
    samples_ += 1;
    bytes_ += bytes;
    prune(now_s);
  }
  // Events in (now_s - window, now_s], per second.
  double samplesPerS(double now_s) const { return sum(now_s, false) / window_s_; }
  double bytesPerS(double now_s) const { return sum(now_s, true) / window_s_; }
  std::uint64_t samples() const { return samples_; }
  std::uint64_t bytes() const { return bytes_; }

 private:
  double sum(double now_s, bool bytes) const {
    double total = 0.0;
    for (const auto& e : events_) {
      if (e.first > now_s - window_s_ && e.first <= now_s) total += bytes ? static_cast<double>(e.second) : 1.0;
    }
    return total;
  }
  void prune(double now_s) {
    while (!events_.empty() && events_.front().first <= now_s - window_s_) events_.pop_front();
  }

  double window_s_;
  std::deque<std::pair<double, std::uint64_t>> events_;  // (time, bytes)
  std::uint64_t samples_ = 0, bytes_ = 0;
};

}  // namespace sgraphs::monitor
