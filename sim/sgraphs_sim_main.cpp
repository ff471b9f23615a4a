// sgraphs-sim: export a scenario as datasets + ground truth, or draw it as SVG.
// Exit codes: 0 done, 2 bad input (scenario, arguments), 3 cannot write the output.
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>

#include "sim/export.hpp"
#include "sim/simulation.hpp"
#include "sim/svg.hpp"

int main(int argc, char** argv) {
  using namespace sgraphs::sim;
  CLI::App app{"Simulated buildings, robots and LiDAR with ground truth (Multi S-Graphs)"};
  app.require_subcommand(1);

  std::string scenario, out;
  std::uint64_t seed = 1;
  double scan_hz = kFrameRateHz;
  bool no_scans = false;
  auto* exp = app.add_subcommand("export", "write DIR/world.yaml and DIR/<robot>/ datasets");
  exp->add_option("--scenario", scenario, "scenario NAME (configs/scenarios/NAME.yaml) or FILE")->required();
  exp->add_option("--seed", seed, "seed of odometry drift and LiDAR noise")->capture_default_str();
  exp->add_option("--out", out, "output directory")->required();
  exp->add_option("--scan-hz", scan_hz, "rate of written scans (thinning; odometry stays 10 Hz)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  exp->add_flag("--no-scans", no_scans, "write world.yaml, odometry.tum and groundtruth.tum only");

  std::string svg_scenario, svg_out;
  std::uint64_t svg_seed = 1;
  auto* svg = app.add_subcommand("svg", "draw walls, rooms and ground-truth paths from above");
  svg->add_option("--scenario", svg_scenario, "scenario NAME or FILE")->required();
  svg->add_option("--seed", svg_seed, "seed")->capture_default_str();
  svg->add_option("--out", svg_out, "output FILE.svg")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }

  try {
    if (*exp) {
      const auto t0 = std::chrono::steady_clock::now();
      const Simulation sim(loadScenario(scenario), seed);
      ExportOptions options;
      options.scan_hz = scan_hz;
      options.write_scans = !no_scans;
      const ExportResult r = exportDataset(sim, out, options);
      if (!r.ok) {
        std::cerr << "sgraphs-sim: " << r.error << "\n";
        return 3;
      }
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::printf("exported '%s' (seed %llu) to %s: ", sim.scenario().name.c_str(),
                  static_cast<unsigned long long>(seed), out.c_str());
      for (const auto& run : sim.robots())
        std::printf("%s %.1f s (%zu frames) ", run.spec.name.c_str(), run.duration_s(), run.frames());
      std::printf("; %zu scans, %.1f MB, %.2f s\n", r.scans_written, r.bytes_written / 1e6, s);
    } else {
      const Simulation sim(loadScenario(svg_scenario), svg_seed);
      std::ofstream file(svg_out);
      file << renderSvg(sim);
      if (!file) {
        std::cerr << "sgraphs-sim: cannot write " << svg_out << "\n";
        return 3;
      }
    }
  } catch (const ScenarioError& e) {
    std::cerr << "sgraphs-sim: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
