// A Scene as Foxglove messages in JSON encoding, with the JSON schemas Foxglove knows them by
// (foxglove.SceneUpdate, foxglove.FrameTransforms, foxglove.PosesInFrame). The live server
// (sgraphs-monitor --foxglove) and the recording (output.mcap) send the same messages.
//
// Topics of a scene whose frame is F (F = "<agent>/map"):
//   /F/scene            foxglove.SceneUpdate: one entity per agent's rooms and one per its walls,
//                       coloured by agentColour, ids "<agent>/rooms", "<agent>/walls"
//   /F/trajectory/<a>   foxglove.PosesInFrame: agent a's trajectory in F
//   /tf                 foxglove.FrameTransforms: Scene::transforms
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/viz/scene.hpp"

namespace sgraphs::viz {

struct FoxgloveChannel {
  std::string topic;
  std::string schema_name;  // e.g. "foxglove.SceneUpdate"
  std::string schema;       // its JSON Schema (schemaEncoding "jsonschema", message encoding "json")
};

struct FoxgloveMessage {
  std::string topic;
  std::uint64_t log_time_ns = 0;  // the scene's robot time
  std::string json;
};

// The channels `scene` is drawn on (the topics above that it has content for; /F/scene always).
std::vector<FoxgloveChannel> foxgloveChannels(const Scene& scene);
// One message per channel of foxgloveChannels(scene), stamped with scene.stamp_s.
std::vector<FoxgloveMessage> foxgloveMessages(const Scene& scene);
// The JSON Schema text of one of the three schema names; empty for any other name.
const std::string& foxgloveSchema(const std::string& schema_name);

}  // namespace sgraphs::viz
