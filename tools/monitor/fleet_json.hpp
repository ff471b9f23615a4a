// The fleet model and a scene as JSON, for the web page (/fleet.json, /scene.json) and tests.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "common/viz/scene.hpp"
#include "tools/monitor/fleet_model.hpp"

namespace sgraphs::monitor {

// {"frame", "stamp_s", "rooms": [{agent, id, kind, centre [x,y,z], size_x_m, size_y_m, yaw_rad,
// colour "#rrggbb"}], "walls": [{agent, id, a, b, z_min_m, z_max_m, colour}],
// "trajectories": [{agent, colour, points: [[x,y,z], ...]}],
// "transforms": [{parent, child, translation [x,y,z], rotation_xyzw}]}
nlohmann::json sceneJson(const viz::Scene& scene);

// {"reference", "alive", "agents": [{name, colour, alive, state, incarnation, age_s, keyframes,
// rooms, planes, peers (from status), rooms_seen, planes_seen (vertices read), trajectory_poses
// (of its path, as kept), samples_rejected,
// alignments: [{peer, revision, score, rooms, withdrawn, T_self_peer {x,y,z,yaw_deg}}],
// topics: {topic: {samples_per_s, bytes_per_s, samples, bytes}}}],
// "chains": [{from, to, via: [...]}] (from the reference), "rejected": {reason: count}}
nlohmann::json fleetJson(const FleetModel& model, const std::string& reference, double now_s);

}  // namespace sgraphs::monitor
