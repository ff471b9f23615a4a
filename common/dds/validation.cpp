#include "common/dds/validation.hpp"

#include <cmath>

namespace sgraphs::dds {

namespace {

bool finite(double v) { return std::isfinite(v); }

template <class Container>
bool allFinite(const Container& values) {
  for (const auto v : values) {
    if (!std::isfinite(static_cast<double>(v))) return false;
  }
  return true;
}

// An agent name: 1..63 printable characters, no spaces.
bool saneAgent(const std::string& name) {
  if (name.empty() || name.size() > 63) return false;
  for (const char c : name) {
    if (c <= ' ' || c > '~') return false;
  }
  return true;
}

Verdict checkSender(const std::string& sender, const std::string& self) {
  if (!saneAgent(sender)) return RejectReason::kBadId;
  if (sender == self) return RejectReason::kOwnId;
  return std::nullopt;
}

Verdict checkTransform(const msg::Transform& T, double tolerance) {
  const double values[] = {T.x(), T.y(), T.z(), T.qx(), T.qy(), T.qz(), T.qw()};
  for (const double v : values) {
    if (!finite(v)) return RejectReason::kNonFinite;
  }
  const double norm = std::sqrt(T.qx() * T.qx() + T.qy() * T.qy() + T.qz() * T.qz() + T.qw() * T.qw());
  if (std::abs(norm - 1.0) > tolerance) return RejectReason::kNonUnit;
  return std::nullopt;
}

bool knownRoomKind(std::uint8_t kind) { return kind == 2 || kind == 4; }

}  // namespace

const char* toString(RejectReason reason) {
  switch (reason) {
    case RejectReason::kNonFinite: return "non_finite";
    case RejectReason::kNonUnit: return "non_unit";
    case RejectReason::kOversize: return "oversize";
    case RejectReason::kBadShape: return "bad_shape";
    case RejectReason::kBadEnum: return "bad_enum";
    case RejectReason::kBadId: return "bad_id";
    case RejectReason::kOwnId: return "own_id";
    case RejectReason::kWrongWriter: return "wrong_writer";
    case RejectReason::kCount: break;
  }
  return "unknown";
}

Verdict validate(const msg::AgentStatus& s, const ValidationLimits&, const std::string& self) {
  if (auto v = checkSender(s.agent().to_string(), self)) return v;
  if (!finite(s.stamp_s())) return RejectReason::kNonFinite;
  return std::nullopt;
}

Verdict validate(const msg::RoomDescriptor& s, const ValidationLimits& limits,
                 const std::string& self) {
  if (auto v = checkSender(s.agent().to_string(), self)) return v;
  if (!finite(s.stamp_s()) || !finite(s.width_m()) || !finite(s.length_m()) ||
      !finite(s.max_radius_m()) || !finite(s.cell_scale_m())) {
    return RejectReason::kNonFinite;
  }
  if (auto v = checkTransform(s.T_map_room(), limits.unit_tolerance)) return v;
  if (!knownRoomKind(s.kind())) return RejectReason::kBadEnum;
  const std::uint64_t cells = std::uint64_t(s.rings()) * s.sectors();
  if (cells > limits.max_descriptor_cells || s.cells().size() > limits.max_descriptor_cells) {
    return RejectReason::kOversize;
  }
  if (cells == 0 || s.cells().size() != cells || s.max_radius_m() <= 0.0f ||
      s.cell_scale_m() <= 0.0f) {
    return RejectReason::kBadShape;
  }
  return std::nullopt;
}

Verdict validate(const msg::RoomVertex& s, const ValidationLimits& limits,
                 const std::string& self) {
  if (auto v = checkSender(s.agent().to_string(), self)) return v;
  if (!finite(s.stamp_s()) || !finite(s.width_m()) || !finite(s.length_m()) ||
      !allFinite(s.covariance_xy())) {
    return RejectReason::kNonFinite;
  }
  if (auto v = checkTransform(s.T_map_room(), limits.unit_tolerance)) return v;
  if (!knownRoomKind(s.kind())) return RejectReason::kBadEnum;
  return std::nullopt;
}

Verdict validate(const msg::PlaneVertex& s, const ValidationLimits& limits,
                 const std::string& self) {
  if (auto v = checkSender(s.agent().to_string(), self)) return v;
  if (!finite(s.stamp_s()) || !allFinite(s.n_map()) || !finite(s.d_map()) ||
      !allFinite(s.extent_min_map()) || !allFinite(s.extent_max_map()) ||
      !allFinite(s.covariance())) {
    return RejectReason::kNonFinite;
  }
  const auto& n = s.n_map();
  const double norm = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (std::abs(norm - 1.0) > limits.unit_tolerance) return RejectReason::kNonUnit;
  if (s.orientation() > 2) return RejectReason::kBadEnum;
  return std::nullopt;
}

Verdict validate(const msg::GeometryRequest& s, const ValidationLimits&, const std::string& self) {
  if (auto v = checkSender(s.requester().to_string(), self)) return v;
  if (!saneAgent(s.owner().to_string())) return RejectReason::kBadId;
  if (!finite(s.stamp_s())) return RejectReason::kNonFinite;
  return std::nullopt;
}

Verdict validate(const msg::RoomGeometry& s, const ValidationLimits& limits,
                 const std::string& self) {
  if (auto v = checkSender(s.owner().to_string(), self)) return v;
  if (!finite(s.stamp_s()) || !finite(s.quantum_m())) return RejectReason::kNonFinite;
  if (s.points_room().size() > 3ull * limits.max_geometry_points) return RejectReason::kOversize;
  if (s.points_room().size() % 3 != 0 || s.quantum_m() <= 0.0f) return RejectReason::kBadShape;
  return std::nullopt;
}

Verdict validate(const msg::Alignment& s, const ValidationLimits& limits,
                 const std::string& self) {
  if (auto v = checkSender(s.self_agent().to_string(), self)) return v;
  if (!saneAgent(s.peer_agent().to_string())) return RejectReason::kBadId;
  if (!finite(s.stamp_s()) || !finite(s.score()) || !allFinite(s.covariance())) {
    return RejectReason::kNonFinite;
  }
  if (auto v = checkTransform(s.T_self_peer(), limits.unit_tolerance)) return v;
  if (s.rooms().size() > limits.max_alignment_rooms) return RejectReason::kOversize;
  return std::nullopt;
}

std::uint64_t RejectCounters::total() const {
  std::uint64_t sum = 0;
  for (const auto& c : counts_) sum += c.load();
  return sum;
}

std::map<std::string, std::uint64_t> RejectCounters::snapshot() const {
  std::map<std::string, std::uint64_t> out;
  for (int i = 0; i < static_cast<int>(RejectReason::kCount); ++i) {
    out[toString(static_cast<RejectReason>(i))] = counts_[i].load();
  }
  return out;
}

std::string authorOf(const msg::AgentStatus& s) { return s.agent().to_string(); }
std::string authorOf(const msg::RoomDescriptor& s) { return s.agent().to_string(); }
std::string authorOf(const msg::RoomVertex& s) { return s.agent().to_string(); }
std::string authorOf(const msg::PlaneVertex& s) { return s.agent().to_string(); }
std::string authorOf(const msg::GeometryRequest& s) { return s.requester().to_string(); }
std::string authorOf(const msg::RoomGeometry& s) { return s.owner().to_string(); }
std::string authorOf(const msg::Alignment& s) { return s.self_agent().to_string(); }

}  // namespace sgraphs::dds
