// A scenario: the building's floor plan plus the robots that walk it (format in sim/README.md).
// Plain structs; loadScenario() parses and validates the YAML and throws ScenarioError with a
// message naming the file and the offending key, room or robot.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace sgraphs::sim {

struct ScenarioError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

enum class Side { South, East, North, West };  // walls of a rectangle: y-, x+, y+, x-
const char* sideName(Side side);

struct DoorSpec {
  Side side = Side::South;
  double offset = 0.0;  // m, along the wall from its centre (+x for south/north, +y for east/west)
  double width = 1.0;   // m
};

struct ClutterSpec {
  int boxes = 3;              // furniture boxes standing against the walls
  int pillars = 1;            // floor-to-ceiling pillars near the walls
  std::uint64_t seed = 0;     // rooms with equal seed, size and doors get identical clutter
  bool seed_given = false;    // otherwise the seed is derived from building.seed and the name
};

enum class SpaceKind { Room, Corridor };

// A rectangular free space (room or corridor), given by its interior (wall faces).
struct SpaceSpec {
  std::string name;
  SpaceKind kind = SpaceKind::Room;
  Eigen::Vector2d min = Eigen::Vector2d::Zero();  // m, interior corner (x, y)
  Eigen::Vector2d max = Eigen::Vector2d::Zero();  // m
  std::vector<DoorSpec> doors;
  ClutterSpec clutter;  // corridors default to no clutter
};

struct BuildingSpec {
  std::uint64_t seed = 1;        // clutter only: the building is fixed per scenario
  double floor_z = 0.0;          // m
  double ceiling_height = 2.8;   // m above the floor
  double wall_thickness = 0.2;   // m
  double door_height = 2.1;      // m above the floor (a lintel closes the wall above)
  double door_width = 1.0;       // m, default for doors without width
};

struct OdometryNoise {
  double translation_sigma = 0.02;        // m/sqrt(m): per-axis xy random walk per metre walked
  double heading_sigma_deg = 0.2;         // deg/sqrt(m): yaw random walk per metre walked
  double turn_heading_sigma_deg = 0.2;    // deg/sqrt(rad): yaw random walk per radian turned
  double z_sigma = 0.0;                   // m/sqrt(m): vertical random walk (gravity-aligned: 0)
};

enum class LidarKind { Vlp16, Hdl64 };

struct RobotSpec {
  std::string name;
  Eigen::Vector2d start = Eigen::Vector2d::Zero();  // m, world xy of the start
  double start_yaw = 0.0;                           // rad
  std::vector<std::string> rooms;                   // rooms to walk through, in order, or
  std::vector<Eigen::Vector2d> waypoints;           // m: an explicit path (e.g. in an octree world)
  double speed = 0.8;                               // m/s
  double turn_rate = 0.8;                           // rad/s, turns in place
  double sensor_height = 0.6;                       // m above the floor
  LidarKind lidar = LidarKind::Vlp16;
  OdometryNoise odometry;
};

// Effects that real systems face and the clean simulator leaves out (sim/README.md, "Effects").
// Every one is off by default: a scenario without `effects:` gives bit-identical scans.
struct SwayAxis {
  double amplitude_deg = 0.0;  // deg, peak
  double frequency_hz = 2.0;   // Hz
};

// Roll and pitch of a legged robot's body while it walks (a sine per axis, phase per robot).
struct SwaySpec {
  SwayAxis roll, pitch;
  double imu_sigma_deg = 0.05;  // deg: white noise on the attitude the odometry reports
  bool enabled() const { return roll.amplitude_deg > 0.0 || pitch.amplitude_deg > 0.0; }
};

// Walls that deviate from their plane: delta = A sin(2 pi u / L + phi) sin(2 pi z / L + psi)
// along the face normal (u along the wall, z height; phases from the face's position).
struct WallReliefSpec {
  double amplitude = 0.0;   // m, peak
  double wavelength = 1.5;  // m
};

// Non-box clutter per room (not corridors), placed in the band along the walls like boxes.
struct RoundClutterSpec {
  int cylinders = 0;  // bins, plant pots, stools: r 0.15-0.3 m, h 0.4-1.2 m
  int spheres = 0;    // round chairs, bushes: r 0.2-0.35 m, resting on the floor
};

// A glass band in one wall of a space: rays pass through it (no return from the pane).
struct GlassSpec {
  std::string space;
  Side side = Side::South;
  double z_min = 0.9;  // m above the floor
  double z_max = 2.0;  // m above the floor
};

// People walking straight back and forth along a space's long axis (vertical cylinders).
struct PeopleSpec {
  int count = 0;
  double speed = 1.2;    // m/s
  double radius = 0.25;  // m
  double height = 1.8;   // m
  std::vector<std::string> spaces;  // where they walk; empty = corridors first, then rooms
};

struct EffectsSpec {
  bool motion_distortion = false;  // each azimuth step cast from the pose at its time in the sweep
  SwaySpec sway;
  WallReliefSpec wall_relief;
  RoundClutterSpec round_clutter;
  std::vector<GlassSpec> glass;
  PeopleSpec people;
};

struct Scenario {
  std::string name;
  std::string source;  // file it was read from (for messages)
  BuildingSpec building;
  std::string octree_file;        // world.octree: a real building as an OctoMap .bt (no rooms)
  std::vector<SpaceSpec> spaces;  // rooms and corridors
  std::vector<RobotSpec> robots;
  EffectsSpec effects;

  const SpaceSpec* findSpace(const std::string& name) const;
  const RobotSpec* findRobot(const std::string& name) const;
};

// NAME -> $SGRAPHS_SCENARIO_DIR/NAME.yaml, else <source>/configs/scenarios/NAME.yaml; an
// existing file path is used as is. Throws ScenarioError listing where it looked.
std::string resolveScenarioPath(const std::string& name_or_file);

// Parses and checks keys, sizes and overlaps. Doors, reachability and paths are checked when
// the building and trajectories are built (buildSimulation), with the same error type.
Scenario loadScenario(const std::string& name_or_file);
Scenario parseScenario(const std::string& yaml_text, const std::string& source_name);

}  // namespace sgraphs::sim
