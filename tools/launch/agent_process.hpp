// One agent process: started with posix_spawn (optionally behind a command prefix such as
// `/usr/bin/time -v` or `ip netns exec NS`), stdout and stderr appended to DIR/stderr.log,
// ended by pid (SIGTERM, or SIGKILL to simulate a crash), restartable with the same command.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace sgraphs::launch {

struct AgentSpec {
  std::string name;                 // agent.name
  std::filesystem::path dir;        // output.dir; logs go to dir/agent.log and dir/stderr.log
  std::vector<std::string> sets;    // --set key=value, applied in order (a later one wins)
  std::vector<std::string> prefix;  // command run in front of the agent; "{dir}", "{name}" expand
};

// The full command line: prefix, binary, then --set agent.name, output.dir, log.file and `sets`.
std::vector<std::string> agentCommand(const std::filesystem::path& binary, const AgentSpec& spec);

// "{dir}" and "{name}" in `text` replaced by the spec's directory and name.
std::string expand(const std::string& text, const AgentSpec& spec);

class AgentProcess {
 public:
  AgentProcess(std::filesystem::path binary, AgentSpec spec);
  ~AgentProcess();  // stop()
  AgentProcess(const AgentProcess&) = delete;
  AgentProcess& operator=(const AgentProcess&) = delete;

  // Spawns the command (PATH lookup for a bare prefix word); false with `error` if it could
  // not. Starting a running process is an error.
  bool start(std::string& error);
  // SIGKILL and reap: a crash, no goodbye on the wire.
  void kill();
  // SIGTERM without waiting (several agents then end in parallel).
  void terminate();
  // SIGTERM, then SIGKILL past `grace`; the exit code (-1 if killed by a signal or never run).
  int stop(std::chrono::milliseconds grace = std::chrono::seconds(10));
  // Waits for the process to end by itself; SIGKILL past `timeout`.
  int wait(std::chrono::milliseconds timeout);
  // The exit code once the process has ended (reaped here), nullopt while it runs.
  std::optional<int> poll();

  bool running() const { return pid_ > 0; }
  pid_t pid() const { return pid_; }
  int exitCode() const { return exit_code_; }
  const AgentSpec& spec() const { return spec_; }
  const std::string& name() const { return spec_.name; }
  const std::filesystem::path& dir() const { return spec_.dir; }
  std::vector<std::string> command() const { return agentCommand(binary_, spec_); }

 private:
  void reaped(int status);

  std::filesystem::path binary_;
  AgentSpec spec_;
  pid_t pid_ = -1;
  int exit_code_ = -1;
  bool terminated_ = false;  // SIGTERM sent to the current process
};

}  // namespace sgraphs::launch
