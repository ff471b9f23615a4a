// sgraphs-eval --world DIR/world.yaml --robot NAME --run RUNDIR  ->  RUNDIR/report.json
// Exit codes: 0 written, 2 bad input (missing/malformed files, unknown robot), 1 write failed.
#include <CLI/CLI.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>

#include "sim/eval/report.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Compare one agent's outputs (trajectory.tum, odometry.tum, map.json) with the "
               "simulator's ground truth; writes RUNDIR/report.json"};
  std::string world, robot, run;
  app.add_option("--world", world, "world.yaml written by sgraphs-sim export")->required();
  app.add_option("--robot", robot, "robot name in the world file")->required();
  app.add_option("--run", run, "the agent's output directory")->required();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  namespace fs = std::filesystem;
  sgraphs::sim::GroundTruth gt;
  try {
    gt = sgraphs::sim::loadWorldYaml(world);
  } catch (const std::exception& e) {
    std::cerr << "sgraphs-eval: " << e.what() << '\n';
    return 2;
  }
  const fs::path truth = fs::path(world).parent_path() / robot / "groundtruth.tum";
  if (!fs::exists(truth)) {
    std::cerr << "sgraphs-eval: missing ground truth " << truth << '\n';
    return 2;
  }
  sgraphs::eval::AgentEvaluation evaluation;
  std::string error;
  if (!sgraphs::eval::evaluateAgent(gt, robot, truth.string(), run, evaluation, error)) {
    std::cerr << "sgraphs-eval: " << error << '\n';
    return 2;
  }
  nlohmann::json report;
  report["agents"][robot] = sgraphs::eval::agentReport(evaluation);
  const fs::path out = fs::path(run) / "report.json";
  std::ofstream file(out);
  if (!(file << report.dump(2) << '\n')) {
    std::cerr << "sgraphs-eval: cannot write " << out << '\n';
    return 1;
  }
  std::cout << "ATE " << evaluation.ate.rmse_m << " m (odometry " << evaluation.odometry_ate.rmse_m
            << " m), rooms precision " << evaluation.rooms.rooms_precision << " recall "
            << evaluation.rooms.rooms_recall << " centre error "
            << evaluation.rooms.room_centre_error_m << " m -> " << out.string() << '\n';
  return 0;
}
