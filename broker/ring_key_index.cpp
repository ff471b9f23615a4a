#include "broker/ring_key_index.hpp"

#include <nanoflann.hpp>

namespace sgraphs::broker {
namespace {

struct KeysAdaptor {
  const std::vector<Eigen::VectorXd>* keys = nullptr;
  size_t kdtree_get_point_count() const { return keys->size(); }
  double kdtree_get_pt(size_t index, size_t dim) const { return (*keys)[index](dim); }
  template <class BBox>
  bool kdtree_get_bbox(BBox&) const {
    return false;
  }
};

using KdTree = nanoflann::KDTreeSingleIndexAdaptor<
    nanoflann::L2_Simple_Adaptor<double, KeysAdaptor>, KeysAdaptor, -1, size_t>;

}  // namespace

struct RingKeyIndex::Tree {
  KeysAdaptor adaptor;
  std::unique_ptr<KdTree> index;
};

RingKeyIndex::RingKeyIndex() = default;
RingKeyIndex::~RingKeyIndex() = default;

void RingKeyIndex::build(std::vector<Eigen::VectorXd> keys) {
  keys_ = std::move(keys);
  tree_.reset();
  if (keys_.empty()) return;
  tree_ = std::make_unique<Tree>();
  tree_->adaptor.keys = &keys_;
  tree_->index = std::make_unique<KdTree>(static_cast<int>(keys_.front().size()), tree_->adaptor,
                                          nanoflann::KDTreeSingleIndexAdaptorParams(10));
  tree_->index->buildIndex();
}

std::vector<std::size_t> RingKeyIndex::nearest(const Eigen::VectorXd& key, std::size_t k) const {
  if (!tree_ || k == 0 || key.size() != keys_.front().size()) return {};
  k = std::min(k, keys_.size());
  std::vector<size_t> indices(k);
  std::vector<double> distances(k);
  const size_t found = tree_->index->knnSearch(key.data(), k, indices.data(), distances.data());
  indices.resize(found);
  return indices;
}

}  // namespace sgraphs::broker
