#include "agent/daemon/inbox.hpp"

#include <nlohmann/json.hpp>

namespace sgraphs::agent {

void RecordingInbox::onRoomDescriptor(const msg::RoomDescriptor& s) {
  descriptors_[s.agent().to_string()][s.room_id()] = s.revision();
}
void RecordingInbox::onRoomVertex(const msg::RoomVertex& s) {
  rooms_[s.agent().to_string()][s.room_id()] = s.revision();
}
void RecordingInbox::onPlaneVertex(const msg::PlaneVertex& s) {
  planes_[s.agent().to_string()][s.plane_id()] = s.revision();
}
void RecordingInbox::onRoomGeometry(const msg::RoomGeometry& s) {
  geometry_[s.owner().to_string()][s.room_id()] = s.points_room().size() / 3;
}
void RecordingInbox::onAlignment(const msg::Alignment& s) {
  alignments_[s.self_agent().to_string()][0] = s.revision();
}

std::string RecordingInbox::toJson() const {
  auto table = [](const PerPeer& per_peer) {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [peer, keys] : per_peer) {
      nlohmann::json entries = nlohmann::json::object();
      for (const auto& [key, value] : keys) entries[std::to_string(key)] = value;
      out[peer] = entries;
    }
    return out;
  };
  nlohmann::json j;
  j["room_descriptors"] = table(descriptors_);
  j["room_vertices"] = table(rooms_);
  j["plane_vertices"] = table(planes_);
  j["room_geometry"] = table(geometry_);
  j["alignments"] = table(alignments_);
  return j.dump(1);
}

}  // namespace sgraphs::agent
