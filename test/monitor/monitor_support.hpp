// Helpers of the monitor's integration tests: a child process with its output in files (the
// monitor, tshark), and a plain Fast DDS participant that watches discovery on the test's domain
// (which endpoints each participant announces). Tests only.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "common/dds/participant.hpp"

extern char** environ;

namespace sgraphs::test {

inline std::string fileText(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// `args` spawned with stdout to `out` and stderr to `err`; ended by pid.
class ChildProcess {
 public:
  ChildProcess(std::vector<std::string> args, const std::filesystem::path& out, const std::filesystem::path& err) {
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (posix_spawnp(&pid_, argv[0], &actions, nullptr, argv.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&actions);
  }
  ~ChildProcess() { stop(SIGKILL); }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  bool started() const { return pid_ > 0 || exit_code_ != kNotEnded; }
  pid_t pid() const { return pid_; }
  // The exit code once ended (-1 after a signal), or kNotEnded while it runs past `timeout`.
  int wait(std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (pid_ > 0) {
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        break;
      }
      if (std::chrono::steady_clock::now() > deadline) return kNotEnded;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return exit_code_;
  }
  // Sends `signal` and reaps; the exit code.
  int stop(int signal = SIGTERM) {
    if (pid_ <= 0) return exit_code_;
    ::kill(pid_, signal);
    return wait(std::chrono::seconds(30));
  }
  static constexpr int kNotEnded = -1000;

 private:
  pid_t pid_ = -1;
  int exit_code_ = kNotEnded;
};

// A participant on `domain` (UDPv4 on 127.0.0.1, multicast discovery, as the agents' default)
// that records the user endpoints every other participant announces, by GUID prefix.
class DiscoveryWatcher : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  explicit DiscoveryWatcher(int domain) {
    namespace fdds = eprosima::fastdds::dds;
    fdds::DomainParticipantQos qos;
    qos.name("sgraphs-monitor-test-watcher");
    qos.transport().use_builtin_transports = false;
    auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
    udp->interfaceWhiteList = {"127.0.0.1"};
    qos.transport().user_transports.push_back(udp);
    participant_ = fdds::DomainParticipantFactory::get_instance()->create_participant(domain, qos, this);
  }
  ~DiscoveryWatcher() override {
    if (participant_ == nullptr) return;
    participant_->set_listener(nullptr);
    eprosima::fastdds::dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
  bool started() const { return participant_ != nullptr; }

  void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant*,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override {
    record(writers_, dds::guidPrefixText(info.info.guid().guidPrefix), info.info.topicName().to_string());
  }
  void on_subscriber_discovery(eprosima::fastdds::dds::DomainParticipant*,
                               eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& info) override {
    record(readers_, dds::guidPrefixText(info.info.guid().guidPrefix), info.info.topicName().to_string());
  }

  // Topics of the writers / readers the participant of that prefix (24 hex digits) announced.
  std::set<std::string> writersOf(const std::string& prefix) const { return of(writers_, prefix); }
  std::set<std::string> readersOf(const std::string& prefix) const { return of(readers_, prefix); }
  // The participants that announced a writer of `topic`.
  std::vector<std::string> writersOfTopic(const std::string& topic) const {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<std::string> prefixes;
    for (const auto& [prefix, topics] : writers_)
      if (topics.count(topic) > 0) prefixes.push_back(prefix);
    return prefixes;
  }

 private:
  using Table = std::map<std::string, std::set<std::string>>;
  void record(Table& table, const std::string& prefix, const std::string& topic) {
    std::lock_guard<std::mutex> lock(mutex_);
    table[prefix].insert(topic);
  }
  std::set<std::string> of(const Table& table, const std::string& prefix) const {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = table.find(prefix);
    return it == table.end() ? std::set<std::string>{} : it->second;
  }

  mutable std::mutex mutex_;
  Table writers_, readers_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
};

}  // namespace sgraphs::test
