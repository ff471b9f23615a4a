// Nearest ring keys (rotation-invariant Scan Context rows means) with a nanoflann kd-tree:
// the first, cheap stage of candidate search, before the sector-shift distance.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include <Eigen/Core>

namespace sgraphs::broker {

class RingKeyIndex {
 public:
  RingKeyIndex();
  ~RingKeyIndex();
  RingKeyIndex(const RingKeyIndex&) = delete;
  RingKeyIndex& operator=(const RingKeyIndex&) = delete;

  // Replaces the indexed keys (all of the same dimension). Cheap: rooms are few.
  void build(std::vector<Eigen::VectorXd> keys);
  // Indices into the built keys of the k nearest (Euclidean), nearest first.
  std::vector<std::size_t> nearest(const Eigen::VectorXd& key, std::size_t k) const;
  std::size_t size() const { return keys_.size(); }

 private:
  struct Tree;
  std::vector<Eigen::VectorXd> keys_;
  std::unique_ptr<Tree> tree_;
};

}  // namespace sgraphs::broker
