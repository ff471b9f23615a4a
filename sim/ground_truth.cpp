#include "sim/ground_truth.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "sim/simulation.hpp"
#include "sim/text_lines.hpp"

namespace sgraphs::sim {
namespace {

std::vector<double> poseVector(const Isometry3& T) {
  const Eigen::Quaterniond q(T.linear());
  const Vector3 t = T.translation();
  return {t.x(), t.y(), t.z(), q.x(), q.y(), q.z(), q.w()};
}

Isometry3 poseFrom(const std::vector<double>& v) {
  Isometry3 T = Isometry3::Identity();
  T.translation() = Vector3(v[0], v[1], v[2]);
  T.linear() = Eigen::Quaterniond(v[6], v[3], v[4], v[5]).normalized().toRotationMatrix();
  return T;
}

GtWall wallOf(const Space& s, const WallFace& f) {
  return {s.spec.name, sideName(f.side), f.plane_world, f.segments};
}

void emitWall(YAML::Emitter& out, const GtWall& w, bool with_space) {
  out << YAML::BeginMap;
  if (with_space) out << YAML::Key << "space" << YAML::Value << w.space;
  out << YAML::Key << "side" << YAML::Value << w.side;
  out << YAML::Key << "plane" << YAML::Value << YAML::Flow
      << std::vector<double>{w.plane_world.n.x(), w.plane_world.n.y(), w.plane_world.n.z(), w.plane_world.d};
  out << YAML::Key << "segments" << YAML::Value << YAML::BeginSeq;
  for (const auto& s : w.segments)
    out << YAML::Flow << std::vector<double>{s.from.x(), s.from.y(), s.to.x(), s.to.y()};
  out << YAML::EndSeq << YAML::EndMap;
}

struct Reader {
  std::string path;
  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw std::runtime_error(path + ": " + where + ": " + what);
  }
  template <typename T>
  T get(const YAML::Node& n, const std::string& key, const std::string& where) const {
    if (!n[key]) fail(where, "missing key '" + key + "'");
    try {
      return n[key].as<T>();
    } catch (const YAML::Exception&) {
      fail(where + "." + key, "has the wrong type");
    }
  }
  std::vector<double> vec(const YAML::Node& n, const std::string& key, const std::string& where,
                          std::size_t size) const {
    auto v = get<std::vector<double>>(n, key, where);
    if (v.size() != size) fail(where + "." + key, "expected " + std::to_string(size) + " numbers");
    return v;
  }
  GtWall wall(const YAML::Node& n, const std::string& where, const std::string& space) const {
    GtWall w;
    w.space = n["space"] ? get<std::string>(n, "space", where) : space;
    w.side = get<std::string>(n, "side", where);
    const auto p = vec(n, "plane", where, 4);
    w.plane_world.n = Vector3(p[0], p[1], p[2]);
    w.plane_world.d = p[3];
    for (const auto& s : get<std::vector<std::vector<double>>>(n, "segments", where)) {
      if (s.size() != 4) fail(where + ".segments", "expected [x0, y0, x1, y1]");
      w.segments.push_back({{s[0], s[1]}, {s[2], s[3]}});
    }
    return w;
  }
};

}  // namespace

const GtRoom* GroundTruth::findRoom(const std::string& name) const {
  for (const auto& r : rooms)
    if (r.name == name) return &r;
  return nullptr;
}

const GtRobot* GroundTruth::findRobot(const std::string& name) const {
  for (const auto& r : robots)
    if (r.name == name) return &r;
  return nullptr;
}

GroundTruth groundTruthOf(const Simulation& sim) {
  GroundTruth gt;
  const Building& b = sim.building();
  gt.scenario = sim.scenario().name;
  gt.seed = sim.seed();
  gt.floor_z = b.floorZ();
  gt.ceiling_z = b.ceilingZ();
  gt.wall_thickness = b.spec.wall_thickness;
  for (const auto& s : b.spaces) {
    GtRoom r;
    r.name = s.spec.name;
    r.kind = s.spec.kind == SpaceKind::Room ? "room" : "corridor";
    r.centre = Vector3(s.centre().x(), s.centre().y(), b.floorZ());
    r.size = s.spec.max - s.spec.min;
    for (const auto& f : s.faces) {
      r.walls.push_back(wallOf(s, f));
      gt.walls.push_back(wallOf(s, f));
    }
    gt.rooms.push_back(std::move(r));
  }
  for (const auto& run : sim.robots()) {
    GtRobot r;
    r.name = run.spec.name;
    r.T_world_odom = run.T_world_odom;
    r.rooms_assigned = run.spec.rooms;
    r.rooms_visited = run.route.rooms_visited;
    r.duration_s = run.duration_s();
    r.frames = run.frames();
    r.sensor_height = run.spec.sensor_height;
    r.lidar = run.spec.lidar == LidarKind::Hdl64 ? "hdl64" : "vlp16";
    gt.robots.push_back(std::move(r));
  }
  return gt;
}

bool writeWorldYaml(const GroundTruth& gt, const std::string& path, std::string* error) {
  YAML::Emitter out;
  out.SetDoublePrecision(12);
  out << YAML::BeginMap;
  out << YAML::Key << "scenario" << YAML::Value << gt.scenario;
  out << YAML::Key << "seed" << YAML::Value << gt.seed;
  out << YAML::Key << "floor_z" << YAML::Value << gt.floor_z;
  out << YAML::Key << "ceiling_z" << YAML::Value << gt.ceiling_z;
  out << YAML::Key << "wall_thickness" << YAML::Value << gt.wall_thickness;
  out << YAML::Key << "rooms" << YAML::Value << YAML::BeginSeq;
  for (const auto& r : gt.rooms) {
    out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << r.name;
    out << YAML::Key << "kind" << YAML::Value << r.kind;
    out << YAML::Key << "centre" << YAML::Value << YAML::Flow
        << std::vector<double>{r.centre.x(), r.centre.y(), r.centre.z()};
    out << YAML::Key << "size" << YAML::Value << YAML::Flow << std::vector<double>{r.size.x(), r.size.y()};
    out << YAML::Key << "walls" << YAML::Value << YAML::BeginSeq;
    for (const auto& w : r.walls) emitWall(out, w, false);
    out << YAML::EndSeq << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::Key << "walls" << YAML::Value << YAML::BeginSeq;
  for (const auto& w : gt.walls) emitWall(out, w, true);
  out << YAML::EndSeq;
  out << YAML::Key << "robots" << YAML::Value << YAML::BeginSeq;
  for (const auto& r : gt.robots) {
    out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << r.name;
    out << YAML::Key << "T_world_odom" << YAML::Value << YAML::Flow << poseVector(r.T_world_odom);
    out << YAML::Key << "rooms_assigned" << YAML::Value << YAML::Flow << r.rooms_assigned;
    out << YAML::Key << "rooms_visited" << YAML::Value << YAML::Flow << r.rooms_visited;
    out << YAML::Key << "duration_s" << YAML::Value << r.duration_s;
    out << YAML::Key << "frames" << YAML::Value << r.frames;
    out << YAML::Key << "sensor_height" << YAML::Value << r.sensor_height;
    out << YAML::Key << "lidar" << YAML::Value << r.lidar;
    out << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
  std::ofstream file(path);
  file << "# Ground truth of a simulated run (format: sim/ground_truth.hpp, sim/README.md)\n"
       << out.c_str() << "\n";
  if (!file) {
    if (error) *error = "cannot write " + path;
    return false;
  }
  return true;
}

GroundTruth loadWorldYaml(const std::string& path) {
  const Reader rd{path};
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": cannot be read as YAML: " + e.what());
  }
  GroundTruth gt;
  gt.scenario = rd.get<std::string>(root, "scenario", "top level");
  gt.seed = rd.get<std::uint64_t>(root, "seed", "top level");
  gt.floor_z = rd.get<double>(root, "floor_z", "top level");
  gt.ceiling_z = rd.get<double>(root, "ceiling_z", "top level");
  gt.wall_thickness = rd.get<double>(root, "wall_thickness", "top level");
  const YAML::Node rooms = root["rooms"];
  if (!rooms || !rooms.IsSequence()) rd.fail("top level", "missing list 'rooms'");
  for (std::size_t i = 0; i < rooms.size(); ++i) {
    const std::string where = "rooms[" + std::to_string(i) + "]";
    GtRoom r;
    r.name = rd.get<std::string>(rooms[i], "name", where);
    r.kind = rd.get<std::string>(rooms[i], "kind", where);
    const auto c = rd.vec(rooms[i], "centre", where, 3);
    r.centre = Vector3(c[0], c[1], c[2]);
    const auto sz = rd.vec(rooms[i], "size", where, 2);
    r.size = Eigen::Vector2d(sz[0], sz[1]);
    const YAML::Node walls = rooms[i]["walls"];
    if (!walls || !walls.IsSequence()) rd.fail(where, "missing list 'walls'");
    for (std::size_t k = 0; k < walls.size(); ++k)
      r.walls.push_back(rd.wall(walls[k], where + ".walls[" + std::to_string(k) + "]", r.name));
    gt.rooms.push_back(std::move(r));
  }
  const YAML::Node walls = root["walls"];
  if (!walls || !walls.IsSequence()) rd.fail("top level", "missing list 'walls'");
  for (std::size_t k = 0; k < walls.size(); ++k)
    gt.walls.push_back(rd.wall(walls[k], "walls[" + std::to_string(k) + "]", ""));
  const YAML::Node robots = root["robots"];
  if (!robots || !robots.IsSequence()) rd.fail("top level", "missing list 'robots'");
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const std::string where = "robots[" + std::to_string(i) + "]";
    GtRobot r;
    r.name = rd.get<std::string>(robots[i], "name", where);
    r.T_world_odom = poseFrom(rd.vec(robots[i], "T_world_odom", where, 7));
    r.rooms_assigned = rd.get<std::vector<std::string>>(robots[i], "rooms_assigned", where);
    r.rooms_visited = rd.get<std::vector<std::string>>(robots[i], "rooms_visited", where);
    r.duration_s = rd.get<double>(robots[i], "duration_s", where);
    r.frames = rd.get<std::size_t>(robots[i], "frames", where);
    r.sensor_height = rd.get<double>(robots[i], "sensor_height", where);
    r.lidar = rd.get<std::string>(robots[i], "lidar", where);
    gt.robots.push_back(std::move(r));
  }
  return gt;
}

bool writeTum(const std::vector<TumPose>& poses, const std::string& path, std::string* error) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) {
    if (error) *error = "cannot write " + path;
    return false;
  }
  for (const auto& p : poses) {
    const auto v = poseVector(p.pose);
    std::fprintf(f, "%.9f %.9f %.9f %.9f %.9f %.9f %.9f %.9f\n", p.stamp_s, v[0], v[1], v[2], v[3], v[4], v[5], v[6]);
  }
  const bool ok = std::fclose(f) == 0;
  if (!ok && error) *error = "cannot write " + path;
  return ok;
}

std::vector<TumPose> readTum(const std::string& path) {
  std::vector<TumPose> poses;
  forEachDataLine(path, [&](std::istringstream& s, const std::string& where) {
    double t;
    std::vector<double> v(7);
    if (!(s >> t >> v[0] >> v[1] >> v[2] >> v[3] >> v[4] >> v[5] >> v[6]))
      throw std::runtime_error(where + ": expected 't x y z qx qy qz qw'");
    poses.push_back({t, poseFrom(v)});
  });
  return poses;
}

std::vector<TumPose> groundTruthTrajectory(const Simulation& sim, const std::string& robot) {
  std::vector<TumPose> out;
  const RobotRun* run = sim.robot(robot);
  if (!run) return out;
  for (std::size_t k = 0; k < run->frames(); ++k) out.push_back({RobotRun::stamp(k), run->T_odom_sensor_true(k)});
  return out;
}

std::vector<TumPose> odometryTrajectory(const Simulation& sim, const std::string& robot) {
  std::vector<TumPose> out;
  const RobotRun* run = sim.robot(robot);
  if (!run) return out;
  for (std::size_t k = 0; k < run->frames(); ++k) out.push_back({RobotRun::stamp(k), run->T_odom_sensor[k]});
  return out;
}

}  // namespace sgraphs::sim
