// sgraphs-eval --world DIR/world.yaml --robot NAME --run RUNDIR  ->  RUNDIR/report.json
// sgraphs-eval --world DIR/world.yaml --fleet RUN  ->  RUN/<robot>/report.json for every robot,
//   RUN/report.json (the fleet's, with RUN/baselines.json's figures if present),
//   RUN/merged_map.svg, and the summary table on stdout.
// Exit codes: 0 written, 2 bad input (missing/malformed files, unknown robot), 1 write failed.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "sim/eval/fleet_report.hpp"
#include "sim/eval/fleet_table.hpp"
#include "sim/eval/merged_map.hpp"
#include "sim/eval/report.hpp"

namespace {

namespace fs = std::filesystem;

bool writeFile(const fs::path& path, const std::string& text) {
  std::ofstream file(path);
  if (file << text) return true;
  std::cerr << "sgraphs-eval: cannot write " << path << '\n';
  return false;
}

int evaluateOne(const sgraphs::sim::GroundTruth& gt, const fs::path& world_dir,
                const std::string& robot, const fs::path& run, bool verbose) {
  const fs::path truth = world_dir / robot / "groundtruth.tum";
  if (!fs::exists(truth)) {
    std::cerr << "sgraphs-eval: missing ground truth " << truth << '\n';
    return 2;
  }
  sgraphs::eval::AgentEvaluation evaluation;
  std::string error;
  if (!sgraphs::eval::evaluateAgent(gt, robot, truth.string(), run.string(), evaluation, error)) {
    std::cerr << "sgraphs-eval: " << error << '\n';
    return 2;
  }
  nlohmann::json report;
  report["agents"][robot] = sgraphs::eval::agentReport(evaluation);
  const fs::path out = run / "report.json";
  if (!writeFile(out, report.dump(2) + '\n')) return 1;
  if (verbose)
    std::cout << "ATE " << evaluation.ate.rmse_m << " m (odometry " << evaluation.odometry_ate.rmse_m
            << " m), rooms precision " << evaluation.rooms.rooms_precision << " recall "
            << evaluation.rooms.rooms_recall << " centre error "
            << evaluation.rooms.room_centre_error_m << " m -> " << out.string() << '\n';
  return 0;
}

int evaluateFleet(const sgraphs::sim::GroundTruth& gt, const fs::path& world_dir, const fs::path& run) {
  // Every agent's own report.json first; one that cannot be evaluated keeps only the fleet
  // figures in RUN/report.json, and the exit code says so.
  std::vector<std::string> robots;
  int status = 0;
  for (const auto& r : gt.robots) {
    robots.push_back(r.name);
    const int code = evaluateOne(gt, world_dir, r.name, run / r.name, false);
    if (code == 1) return 1;
    status = std::max(status, code);
  }
  std::vector<std::string> warnings;
  const nlohmann::json report = sgraphs::eval::fleetReport(gt, world_dir, run, warnings);
  if (!writeFile(run / "report.json", report.dump(1) + '\n')) return 1;
  const std::string svg = sgraphs::sim::renderMergedMap(sgraphs::eval::mergedMapLayers(robots, run), robots.front());
  if (!svg.empty() && !writeFile(run / "merged_map.svg", svg)) return 1;
  std::cout << sgraphs::eval::fleetTable(report);
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Compare agents' outputs (trajectory.tum, odometry.tum, map.json, alignments.json) "
               "with the simulator's ground truth; writes report.json"};
  std::string world, robot, run, fleet;
  app.add_option("--world", world, "world.yaml written by sgraphs-sim export")->required();
  auto* robot_option = app.add_option("--robot", robot, "robot name in the world file");
  auto* run_option = app.add_option("--run", run, "the agent's output directory");
  auto* fleet_option = app.add_option("--fleet", fleet, "a run with one directory per robot (RUN/<robot>/)");
  robot_option->needs(run_option);
  run_option->needs(robot_option);
  fleet_option->excludes(robot_option)->excludes(run_option);
  try {
    app.parse(argc, argv);
    if (fleet.empty() && robot.empty()) throw CLI::RequiredError("--robot and --run, or --fleet,");
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  sgraphs::sim::GroundTruth gt;
  try {
    gt = sgraphs::sim::loadWorldYaml(world);
  } catch (const std::exception& e) {
    std::cerr << "sgraphs-eval: " << e.what() << '\n';
    return 2;
  }
  const fs::path world_dir = fs::path(world).parent_path();
  if (!fleet.empty()) {
    if (gt.robots.empty()) {
      std::cerr << "sgraphs-eval: no robots in " << world << '\n';
      return 2;
    }
    return evaluateFleet(gt, world_dir, fleet);
  }
  return evaluateOne(gt, world_dir, robot, run, true);
}
