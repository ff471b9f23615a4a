// Real agent processes for integration tests: started with posix_spawn, logs to a file, ended
// by pid (SIGTERM, or SIGKILL to simulate a crash). Header-only; tests only.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace sgraphs::test {

class AgentProcess {
 public:
  // `sets` are --set overrides; output.dir and agent.name are added from `dir` and `name`.
  AgentProcess(const std::string& name, const std::filesystem::path& dir,
               std::vector<std::string> sets)
      : name_(name), dir_(dir / name), sets_(std::move(sets)) {
    start();
  }
  ~AgentProcess() { stop(); }
  AgentProcess(const AgentProcess&) = delete;
  AgentProcess& operator=(const AgentProcess&) = delete;

  void start() {
    std::filesystem::create_directories(dir_);
    std::vector<std::string> args{std::string(SGRAPHS_BIN_DIR) + "/sgraphs-agent",
                                  "--set", "agent.name=" + name_,
                                  "--set", "output.dir=" + dir_.string(),
                                  "--set", "log.file=" + (dir_ / "agent.log").string()};
    for (const auto& s : sets_) {
      args.push_back("--set");
      args.push_back(s);
    }
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    const std::string out = (dir_ / "stderr.log").string();
    posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    posix_spawn_file_actions_addopen(&actions, 2, out.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (posix_spawn(&pid_, argv[0], &actions, nullptr, argv.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&actions);
  }

  // SIGKILL: a crash, no goodbye on the wire.
  void kill() {
    if (pid_ <= 0) return;
    ::kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
    pid_ = -1;
  }

  // SIGTERM, then SIGKILL after 10 s; returns the exit code (or -1).
  int stop() {
    if (pid_ <= 0) return exit_code_;
    ::kill(pid_, SIGTERM);
    return wait(std::chrono::seconds(10));
  }

  // Waits for the process to exit by itself; SIGKILL past the timeout.
  int wait(std::chrono::seconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (pid_ > 0) {
      int status = 0;
      const pid_t r = waitpid(pid_, &status, WNOHANG);
      if (r == pid_) {
        exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        pid_ = -1;
        break;
      }
      if (std::chrono::steady_clock::now() > deadline) {
        kill();
        exit_code_ = -1;
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return exit_code_;
  }

  bool running() const { return pid_ > 0; }
  const std::string& name() const { return name_; }
  const std::filesystem::path& dir() const { return dir_; }

  // A JSON output of the agent (stats.json, received.json), or nullopt if not written yet.
  std::optional<nlohmann::json> read(const std::string& file) const {
    std::ifstream in(dir_ / file);
    if (!in) return std::nullopt;
    try {
      return nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception&) {
      return std::nullopt;
    }
  }

  std::vector<std::string> peers() const {
    const auto stats = read("stats.json");
    if (!stats) return {};
    return (*stats)["peers"].get<std::vector<std::string>>();
  }

 private:
  std::string name_;
  std::filesystem::path dir_;
  std::vector<std::string> sets_;
  pid_t pid_ = -1;
  int exit_code_ = -1;
};

// Polls `condition` every 100 ms until it holds or `timeout` passes (a bounded loop).
inline bool eventually(std::chrono::milliseconds timeout, const std::function<bool()>& condition) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (condition()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return condition();
}

inline double unixNow() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

// A fresh directory under the build tree's Testing/ for one test's agents.
inline std::filesystem::path testDir(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() / ("sgraphs-it-" + name + "-" +
                                                       std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace sgraphs::test
