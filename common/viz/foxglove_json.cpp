#include "common/viz/foxglove_json.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

namespace sgraphs::viz {
namespace {

using nlohmann::json;

constexpr const char* kSceneUpdate = "foxglove.SceneUpdate";
constexpr const char* kFrameTransforms = "foxglove.FrameTransforms";
constexpr const char* kPosesInFrame = "foxglove.PosesInFrame";

constexpr double kRoomSlabM = 0.05;   // rooms are drawn as thin slabs on the floor
constexpr double kWallThicknessM = 0.08;
constexpr float kRoomAlpha = 0.35f, kWallAlpha = 0.85f;

// ---- the JSON Schemas: the fields this project writes, as Foxglove names them ----------------

json number() { return {{"type", "number"}}; }
json integer() { return {{"type", "integer"}}; }
json object(const std::string& title, json properties) {
  json required = json::array();
  for (const auto& item : properties.items()) required.push_back(item.key());
  return {{"title", title}, {"type", "object"}, {"properties", std::move(properties)},
          {"required", std::move(required)}};
}
json arrayOf(json items) { return {{"type", "array"}, {"items", std::move(items)}}; }

json timeSchema() { return object("time", {{"sec", integer()}, {"nsec", integer()}}); }
json vector3Schema() { return object("foxglove.Vector3", {{"x", number()}, {"y", number()}, {"z", number()}}); }
json quaternionSchema() {
  return object("foxglove.Quaternion", {{"x", number()}, {"y", number()}, {"z", number()}, {"w", number()}});
}
json poseSchema() {
  return object("foxglove.Pose", {{"position", vector3Schema()}, {"orientation", quaternionSchema()}});
}
json colorSchema() {
  return object("foxglove.Color", {{"r", number()}, {"g", number()}, {"b", number()}, {"a", number()}});
}

json sceneUpdateSchema() {
  json cube = object("foxglove.CubePrimitive",
                     {{"pose", poseSchema()}, {"size", vector3Schema()}, {"color", colorSchema()}});
  json text = object("foxglove.TextPrimitive",
                     {{"pose", poseSchema()}, {"billboard", {{"type", "boolean"}}}, {"font_size", number()},
                      {"scale_invariant", {{"type", "boolean"}}}, {"color", colorSchema()},
                      {"text", {{"type", "string"}}}});
  // Primitive kinds this project does not draw are listed with open items.
  json other = arrayOf({{"type", "object"}});
  json entity = object("foxglove.SceneEntity",
                       {{"timestamp", timeSchema()}, {"frame_id", {{"type", "string"}}}, {"id", {{"type", "string"}}},
                        {"lifetime", object("duration", {{"sec", integer()}, {"nsec", integer()}})},
                        {"frame_locked", {{"type", "boolean"}}},
                        {"metadata", arrayOf(object("foxglove.KeyValuePair",
                                                    {{"key", {{"type", "string"}}}, {"value", {{"type", "string"}}}}))},
                        {"arrows", other}, {"cubes", arrayOf(cube)}, {"spheres", other}, {"cylinders", other},
                        {"lines", other}, {"triangles", other}, {"texts", arrayOf(text)}, {"models", other}});
  json deletion = object("foxglove.SceneEntityDeletion",
                         {{"timestamp", timeSchema()}, {"type", integer()}, {"id", {{"type", "string"}}}});
  return object(kSceneUpdate, {{"deletions", arrayOf(deletion)}, {"entities", arrayOf(entity)}});
}

json frameTransformsSchema() {
  json transform = object("foxglove.FrameTransform",
                          {{"timestamp", timeSchema()}, {"parent_frame_id", {{"type", "string"}}},
                           {"child_frame_id", {{"type", "string"}}}, {"translation", vector3Schema()},
                           {"rotation", quaternionSchema()}});
  return object(kFrameTransforms, {{"transforms", arrayOf(transform)}});
}

json posesInFrameSchema() {
  return object(kPosesInFrame,
                {{"timestamp", timeSchema()}, {"frame_id", {{"type", "string"}}}, {"poses", arrayOf(poseSchema())}});
}

// ---- the messages -------------------------------------------------------------------------

json time(double stamp_s) {
  const double s = std::max(0.0, stamp_s);
  auto sec = static_cast<std::int64_t>(std::floor(s));
  auto nsec = static_cast<std::int64_t>(std::llround((s - static_cast<double>(sec)) * 1e9));
  if (nsec >= 1000000000) { ++sec; nsec -= 1000000000; }
  return {{"sec", sec}, {"nsec", nsec}};
}
json vector3(const Eigen::Vector3d& v) { return {{"x", v.x()}, {"y", v.y()}, {"z", v.z()}}; }
json quaternion(const Eigen::Quaterniond& q) { return {{"x", q.x()}, {"y", q.y()}, {"z", q.z()}, {"w", q.w()}}; }
json pose(const Eigen::Vector3d& position, const Eigen::Quaterniond& orientation) {
  return {{"position", vector3(position)}, {"orientation", quaternion(orientation)}};
}
json pose(const Eigen::Isometry3d& T) {
  return pose(T.translation(), Eigen::Quaterniond(T.rotation()).normalized());
}
json color(const Rgba& c, float alpha) { return {{"r", c.r}, {"g", c.g}, {"b", c.b}, {"a", alpha}}; }
Eigen::Quaterniond yaw(double rad) { return Eigen::Quaterniond(Eigen::AngleAxisd(rad, Eigen::Vector3d::UnitZ())); }

json entity(const Scene& scene, const std::string& id) {
  return {{"timestamp", time(scene.stamp_s)}, {"frame_id", scene.frame}, {"id", id},
          {"lifetime", {{"sec", 0}, {"nsec", 0}}}, {"frame_locked", true},
          {"metadata", json::array()}, {"arrows", json::array()}, {"cubes", json::array()},
          {"spheres", json::array()}, {"cylinders", json::array()}, {"lines", json::array()},
          {"triangles", json::array()}, {"texts", json::array()}, {"models", json::array()}};
}

json roomCube(const SceneRoom& room) {
  return {{"pose", pose(room.centre, yaw(room.yaw_rad))},
          {"size", {{"x", room.size_x_m}, {"y", room.size_y_m}, {"z", kRoomSlabM}}},
          {"color", color(agentColour(room.agent), kRoomAlpha)}};
}

json roomLabel(const SceneRoom& room) {
  return {{"pose", pose(room.centre + Eigen::Vector3d(0, 0, 0.3), Eigen::Quaterniond::Identity())},
          {"billboard", true}, {"font_size", 14.0}, {"scale_invariant", true},
          {"color", color(agentColour(room.agent), 1.0f)},
          {"text", room.agent + ":" + std::to_string(room.id)}};
}

json wallCube(const SceneWall& wall) {
  const Eigen::Vector3d along = wall.b - wall.a;
  Eigen::Vector3d centre = 0.5 * (wall.a + wall.b);
  centre.z() = 0.5 * (wall.z_min_m + wall.z_max_m);
  const double length = std::hypot(along.x(), along.y());
  return {{"pose", pose(centre, yaw(std::atan2(along.y(), along.x())))},
          {"size", {{"x", length}, {"y", kWallThicknessM}, {"z", std::max(0.0, wall.z_max_m - wall.z_min_m)}}},
          {"color", color(agentColour(wall.agent), kWallAlpha)}};
}

json sceneUpdate(const Scene& scene) {
  std::map<std::string, json> entities;  // by id, so that the order is by agent name
  auto entityOf = [&](const std::string& id) -> json& {
    auto it = entities.find(id);
    if (it == entities.end()) it = entities.emplace(id, entity(scene, id)).first;
    return it->second;
  };
  for (const auto& room : scene.rooms) {
    json& e = entityOf(room.agent + "/rooms");
    e["cubes"].push_back(roomCube(room));
    e["texts"].push_back(roomLabel(room));
  }
  for (const auto& wall : scene.walls) entityOf(wall.agent + "/walls")["cubes"].push_back(wallCube(wall));
  json list = json::array();
  for (auto& [id, e] : entities) list.push_back(std::move(e));
  // Everything drawn before on this topic goes first: a room that left the map leaves the view.
  json deletions = json::array({{{"timestamp", time(scene.stamp_s)}, {"type", 1}, {"id", ""}}});
  return {{"deletions", std::move(deletions)}, {"entities", std::move(list)}};
}

json frameTransforms(const Scene& scene) {
  json transforms = json::array();
  for (const auto& t : scene.transforms)
    transforms.push_back({{"timestamp", time(scene.stamp_s)}, {"parent_frame_id", t.parent},
                          {"child_frame_id", t.child}, {"translation", vector3(t.T_parent_child.translation())},
                          {"rotation", quaternion(Eigen::Quaterniond(t.T_parent_child.rotation()).normalized())}});
  return {{"transforms", std::move(transforms)}};
}

json posesInFrame(const Scene& scene, const SceneTrajectory& trajectory) {
  json poses = json::array();
  for (const auto& [stamp, T] : trajectory.poses) poses.push_back(pose(T));
  return {{"timestamp", time(scene.stamp_s)}, {"frame_id", scene.frame}, {"poses", std::move(poses)}};
}

std::string sceneTopic(const Scene& scene) { return "/" + scene.frame + "/scene"; }
std::string trajectoryTopic(const Scene& scene, const std::string& agent) {
  return "/" + scene.frame + "/trajectory/" + agent;
}

}  // namespace

const std::string& foxgloveSchema(const std::string& schema_name) {
  static const std::map<std::string, std::string> schemas = {
      {kSceneUpdate, sceneUpdateSchema().dump()},
      {kFrameTransforms, frameTransformsSchema().dump()},
      {kPosesInFrame, posesInFrameSchema().dump()},
  };
  static const std::string none;
  auto it = schemas.find(schema_name);
  return it == schemas.end() ? none : it->second;
}

std::vector<FoxgloveChannel> foxgloveChannels(const Scene& scene) {
  auto channel = [](std::string topic, const char* schema) {
    return FoxgloveChannel{std::move(topic), schema, foxgloveSchema(schema)};
  };
  std::vector<FoxgloveChannel> channels{channel(sceneTopic(scene), kSceneUpdate)};
  std::set<std::string> agents;
  for (const auto& trajectory : scene.trajectories)
    if (agents.insert(trajectory.agent).second)
      channels.push_back(channel(trajectoryTopic(scene, trajectory.agent), kPosesInFrame));
  if (!scene.transforms.empty()) channels.push_back(channel("/tf", kFrameTransforms));
  return channels;
}

std::vector<FoxgloveMessage> foxgloveMessages(const Scene& scene) {
  const auto log_time_ns = static_cast<std::uint64_t>(std::llround(std::max(0.0, scene.stamp_s) * 1e9));
  std::vector<FoxgloveMessage> messages{{sceneTopic(scene), log_time_ns, sceneUpdate(scene).dump()}};
  std::set<std::string> agents;
  for (const auto& trajectory : scene.trajectories)
    if (agents.insert(trajectory.agent).second)
      messages.push_back({trajectoryTopic(scene, trajectory.agent), log_time_ns,
                          posesInFrame(scene, trajectory).dump()});
  if (!scene.transforms.empty()) messages.push_back({"/tf", log_time_ns, frameTransforms(scene).dump()});
  return messages;
}

}  // namespace sgraphs::viz
