// A Cyclone DDS program of build/bin (cyclone_ros2_publisher, cyclone_ros2_reader) as a child
// process, kept on loopback (CYCLONEDDS_URI), its stdout in a file; SIGKILLed on destruction if
// it still runs. Tests only.
#pragma once

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace sgraphs::test {

inline constexpr const char* kCycloneLoopback =
    "<CycloneDDS><Domain><General><Interfaces><NetworkInterface address=\"127.0.0.1\" multicast=\"true\"/>"
    "</Interfaces></General></Domain></CycloneDDS>";

class CycloneProcess {
 public:
  // build/bin/`program` with `args`.
  CycloneProcess(const std::string& program, std::vector<std::string> args, const std::filesystem::path& out)
      : out_(out) {
    args.insert(args.begin(), std::string(SGRAPHS_BIN_DIR) + "/" + program);
    // Everything the child needs is built before fork: DDS threads run in this process, and
    // the child only calls async-signal-safe functions.
    std::vector<std::string> env = {std::string("CYCLONEDDS_URI=") + kCycloneLoopback};
    for (char** e = environ; *e != nullptr; ++e) {
      if (std::string(*e).rfind("CYCLONEDDS_URI=", 0) != 0) env.emplace_back(*e);
    }
    std::vector<char*> argv, envp;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    for (auto& e : env) envp.push_back(e.data());
    envp.push_back(nullptr);
    const std::string out_path = out.string();
    pid_ = fork();
    if (pid_ < 0) throw std::runtime_error("fork failed");
    if (pid_ == 0) {
      const int fd = open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (fd >= 0) dup2(fd, STDOUT_FILENO);
      execve(argv[0], argv.data(), envp.data());
      _exit(127);
    }
  }
  ~CycloneProcess() {
    if (pid_ > 0 && !exited_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }
  CycloneProcess(const CycloneProcess&) = delete;
  CycloneProcess& operator=(const CycloneProcess&) = delete;

  // The exit code, or -1 if it did not end within `timeout` (it is then killed).
  int wait(std::chrono::seconds timeout) {
    const auto until = std::chrono::steady_clock::now() + timeout;
    int status = 0;
    while (std::chrono::steady_clock::now() < until) {
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        exited_ = true;
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return -1;
  }

  std::string output() const {
    std::ifstream in(out_);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }

 private:
  pid_t pid_ = -1;
  bool exited_ = false;
  std::filesystem::path out_;
};

class PublisherProcess : public CycloneProcess {
 public:
  // cyclone_ros2_publisher DOMAIN ROBOT_DIR RATE QOS MAX_CLOUDS STAMP_BASE_S
  PublisherProcess(int domain, const std::filesystem::path& robot_dir, double rate, const std::string& qos,
                   long max_clouds, double stamp_base_s, const std::filesystem::path& out)
      : CycloneProcess("cyclone_ros2_publisher",
                       {std::to_string(domain), robot_dir.string(), std::to_string(rate), qos,
                        std::to_string(max_clouds), std::to_string(stamp_base_s)},
                       out) {}
};

}  // namespace sgraphs::test
