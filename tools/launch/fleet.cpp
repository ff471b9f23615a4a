#include "tools/launch/fleet.hpp"

#include <signal.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <thread>

namespace sgraphs::launch {
namespace {

std::string fixed3(double v) {
  char b[32];
  std::snprintf(b, sizeof(b), "%.3f", v);
  return b;
}

std::string numberText(double v) {
  char b[32];
  std::snprintf(b, sizeof(b), "%g", v);
  return b;
}

}  // namespace

double unixNow() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

AgentSpec fleetAgentSpec(const FleetConfig& config, const std::string& name, double start_unix_s) {
  AgentSpec spec;
  spec.name = name;
  spec.dir = config.out / name;
  spec.sets.push_back("dds.domain_id=" + std::to_string(config.domain_id));
  // An empty value reads as YAML null; quoted it is the empty string (unicast per reader).
  const std::string& group = config.defaults.user_multicast;
  spec.sets.push_back("dds.user_multicast=" + (group.empty() ? std::string("\"\"") : group));
  const Replay& r = config.replay;
  if (!r.scenario.empty()) {
    for (const std::string& set :
         {std::string("input.type=sim"), "input.scenario=" + r.scenario,
          "input.seed=" + std::to_string(r.seed), "input.robot=" + name,
          "input.rate=" + numberText(r.rate), "input.start_unix_s=" + fixed3(start_unix_s),
          "agent.linger_s=" + numberText(config.defaults.linger_s)})
      spec.sets.push_back(set);
  }
  spec.sets.insert(spec.sets.end(), config.sets.begin(), config.sets.end());
  if (auto it = config.agent_sets.find(name); it != config.agent_sets.end())
    spec.sets.insert(spec.sets.end(), it->second.begin(), it->second.end());
  auto prefix = config.agent_prefix.find(name);
  spec.prefix = prefix != config.agent_prefix.end() ? prefix->second : config.prefix;
  return spec;
}

Fleet::Fleet(FleetConfig config, const std::vector<std::string>& names)
    : config_(std::move(config)), names_(names) {
  if (config_.domain_id < 0) throw std::invalid_argument("a fleet needs an explicit DDS domain id");
  if (config_.agent_binary.empty()) throw std::invalid_argument("a fleet needs the agent binary");
  const double start = config_.replay.start_unix_s > 0.0
                           ? config_.replay.start_unix_s
                           : unixNow() + config_.defaults.start_delay_s +
                                 config_.defaults.start_delay_per_agent_s * static_cast<double>(names.size());
  start_unix_s_ = std::round(start * 1000.0) / 1000.0;  // as the agents get it (ms)
  for (const auto& name : names_) {
    if (agents_.count(name)) throw std::invalid_argument("agent '" + name + "' named twice");
    agents_[name] = std::make_unique<AgentProcess>(config_.agent_binary,
                                                   fleetAgentSpec(config_, name, start_unix_s_));
  }
}

Fleet::~Fleet() { stopAll(); }

bool Fleet::start(std::string& error) {
  for (const auto& name : names_) {
    if (!agents_.at(name)->start(error)) {
      stopAll();
      return false;
    }
  }
  return true;
}

std::map<std::string, int> Fleet::wait(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (anyRunning() && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  return stopAll();
}

std::map<std::string, int> Fleet::stopAll() {
  for (auto& [name, agent] : agents_) agent->terminate();
  std::map<std::string, int> codes;
  for (auto& [name, agent] : agents_) codes[name] = agent->stop();
  return codes;
}

bool Fleet::anyRunning() {
  bool any = false;
  for (auto& [name, agent] : agents_) any = !agent->poll().has_value() || any;
  return any;
}

bool Fleet::restart(const std::string& name, std::string& error) {
  AgentProcess& process = agent(name);
  process.stop();
  return process.start(error);
}

AgentProcess& Fleet::agent(const std::string& name) { return *agents_.at(name); }

}  // namespace sgraphs::launch
