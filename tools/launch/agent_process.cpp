#include "tools/launch/agent_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <thread>

extern char** environ;

namespace sgraphs::launch {
namespace {

void replaceAll(std::string& text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
}

}  // namespace

std::string expand(const std::string& text, const AgentSpec& spec) {
  std::string out = text;
  replaceAll(out, "{dir}", spec.dir.string());
  replaceAll(out, "{name}", spec.name);
  return out;
}

std::vector<std::string> agentCommand(const std::filesystem::path& binary, const AgentSpec& spec) {
  std::vector<std::string> args;
  for (const auto& word : spec.prefix) args.push_back(expand(word, spec));
  args.push_back(binary.string());
  for (const std::string& set : {"agent.name=" + spec.name, "output.dir=" + spec.dir.string(),
                                 "log.file=" + (spec.dir / "agent.log").string()}) {
    args.push_back("--set");
    args.push_back(set);
  }
  for (const auto& set : spec.sets) {
    args.push_back("--set");
    args.push_back(expand(set, spec));
  }
  return args;
}

AgentProcess::AgentProcess(std::filesystem::path binary, AgentSpec spec)
    : binary_(std::move(binary)), spec_(std::move(spec)) {}

AgentProcess::~AgentProcess() { stop(); }

bool AgentProcess::start(std::string& error) {
  if (running()) {
    error = spec_.name + " is already running (pid " + std::to_string(pid_) + ")";
    return false;
  }
  std::error_code ec;
  std::filesystem::create_directories(spec_.dir, ec);
  if (ec) {
    error = "cannot create " + spec_.dir.string() + ": " + ec.message();
    return false;
  }
  std::vector<std::string> args = command();
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  const std::string log = (spec_.dir / "stderr.log").string();
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  const int rc = posix_spawnp(&pid_, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    pid_ = -1;
    error = "cannot start " + args[0] + ": " + std::strerror(rc);
    return false;
  }
  exit_code_ = -1;
  terminated_ = false;
  return true;
}

void AgentProcess::reaped(int status) {
  exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  pid_ = -1;
}

void AgentProcess::kill() {
  if (!running()) return;
  ::kill(pid_, SIGKILL);
  int status = 0;
  if (waitpid(pid_, &status, 0) == pid_) reaped(status);
  else pid_ = -1;
  exit_code_ = -1;
}

void AgentProcess::terminate() {
  if (running() && !terminated_) ::kill(pid_, SIGTERM);
  terminated_ = true;
}

int AgentProcess::stop(std::chrono::milliseconds grace) {
  if (!running()) return exit_code_;
  terminate();
  return wait(grace);
}

std::optional<int> AgentProcess::poll() {
  if (!running()) return exit_code_;
  int status = 0;
  const pid_t r = waitpid(pid_, &status, WNOHANG);
  if (r == pid_) {
    reaped(status);
    return exit_code_;
  }
  if (r < 0) {  // not our child any more (reaped elsewhere)
    pid_ = -1;
    return exit_code_;
  }
  return std::nullopt;
}

int AgentProcess::wait(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (running()) {
    if (poll()) break;
    if (std::chrono::steady_clock::now() > deadline) {
      kill();
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return exit_code_;
}

}  // namespace sgraphs::launch
