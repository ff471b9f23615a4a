// Where validated peer samples go: the Session (input.type sim | dataset); for bare peers and
// transport tests, RecordingInbox keeps the latest sample per key and writes received.json.
#pragma once

#include <map>
#include <string>
#include <tuple>

#include "idl/sgraphs.h"

namespace sgraphs::agent {

class Inbox {
 public:
  virtual ~Inbox() = default;
  virtual void onRoomDescriptor(const msg::RoomDescriptor& sample) = 0;
  virtual void onRoomVertex(const msg::RoomVertex& sample) = 0;
  virtual void onPlaneVertex(const msg::PlaneVertex& sample) = 0;
  virtual void onRoomGeometry(const msg::RoomGeometry& sample) = 0;
  virtual void onAlignment(const msg::Alignment& sample) = 0;
  // The peer's liveliness was lost (PeerTable): it may come back with a new incarnation.
  virtual void onPeerLeft(const std::string& peer) = 0;
};

class RecordingInbox : public Inbox {
 public:
  void onRoomDescriptor(const msg::RoomDescriptor& s) override;
  void onRoomVertex(const msg::RoomVertex& s) override;
  void onPlaneVertex(const msg::PlaneVertex& s) override;
  void onRoomGeometry(const msg::RoomGeometry& s) override;
  void onAlignment(const msg::Alignment& s) override;
  void onPeerLeft(const std::string&) override {}

  // {"room_descriptors": {peer: {room_id: revision}}, ..., "room_geometry": {peer: {room_id:
  // points}}}: what a test compares with what the peers published.
  std::string toJson() const;

 private:
  using PerPeer = std::map<std::string, std::map<unsigned long long, unsigned long long>>;
  PerPeer descriptors_, rooms_, planes_, geometry_, alignments_;
};

}  // namespace sgraphs::agent
