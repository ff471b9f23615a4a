// A fleet of agent processes, one per robot, replaying on one shared clock: every caller that
// starts agents together (scripts/demo, the bandwidth and scale benches, the integration
// tests) goes through this, so they share one set of defaults.
#pragma once

#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "tools/launch/agent_process.hpp"

namespace sgraphs::launch {

// The defaults every fleet shares. DDS stays on the agent's own default interfaces
// (dds.interfaces: [127.0.0.1]); the launcher never names another one by itself.
struct FleetDefaults {
  std::string user_multicast = "239.255.0.2";  // dds.user_multicast: one send per sample
  double start_delay_s = 2.0;                 // robot time 0 this long after launch...
  double start_delay_per_agent_s = 0.1;       // ...plus this per agent (spawn and DDS start-up)
  double linger_s = 5.0;                      // agent.linger_s when replaying an input
};

// What the agents replay (input.type: sim); an empty scenario starts them without input
// (synthetic agents of the tests), running until stopped.
struct Replay {
  std::string scenario;  // input.scenario: a name or a scenario file
  std::uint64_t seed = 1;
  double rate = 8.0;     // input.rate
  double start_unix_s = 0.0;  // input.start_unix_s; 0 = now + the defaults' delay
};

struct FleetConfig {
  std::filesystem::path agent_binary;  // sgraphs-agent
  std::filesystem::path out;           // each agent writes out/<name>/
  int domain_id = -1;                  // dds.domain_id, required (each run its own)
  Replay replay;
  FleetDefaults defaults;
  std::vector<std::string> sets;       // --set for every agent, after the defaults
  std::vector<std::string> prefix;     // command prefix for every agent
  // Per agent, after the common ones: extra --set and a prefix that replaces the common one.
  std::map<std::string, std::vector<std::string>> agent_sets;
  std::map<std::string, std::vector<std::string>> agent_prefix;
};

// The spec of agent `name` in the fleet at replay start `start_unix_s`: defaults, input
// (when replaying), domain, common and per-agent overrides, in that order.
AgentSpec fleetAgentSpec(const FleetConfig& config, const std::string& name, double start_unix_s);

class Fleet {
 public:
  // Throws std::invalid_argument on a config without domain id or agent binary.
  Fleet(FleetConfig config, const std::vector<std::string>& names);
  ~Fleet();  // stops every agent still running
  Fleet(const Fleet&) = delete;
  Fleet& operator=(const Fleet&) = delete;

  // Starts every agent; false with `error` (and the started ones stopped) if one could not.
  bool start(std::string& error);
  // Waits until every agent has ended; those past `timeout` are stopped. Exit codes by name.
  std::map<std::string, int> wait(std::chrono::milliseconds timeout);
  std::map<std::string, int> stopAll();
  // Stops agent `name` if it runs (SIGTERM) and starts it again with the same command; a
  // crash first is `agent(name).kill()`.
  bool restart(const std::string& name, std::string& error);
  bool anyRunning();

  AgentProcess& agent(const std::string& name);  // throws std::out_of_range
  std::vector<std::string> names() const { return names_; }
  double startUnixS() const { return start_unix_s_; }  // input.start_unix_s, to the ms
  const FleetConfig& config() const { return config_; }

 private:
  FleetConfig config_;
  std::vector<std::string> names_;
  double start_unix_s_ = 0.0;
  std::map<std::string, std::unique_ptr<AgentProcess>> agents_;
};

double unixNow();

}  // namespace sgraphs::launch
