#include "common/dds/participant.hpp"

#include <arpa/inet.h>
#include <ifaddrs.h>
#include <netinet/in.h>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/rtps/flowcontrol/FlowControllerDescriptor.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include <spdlog/spdlog.h>

#include <cmath>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

namespace sgraphs::dds {

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

namespace {

// "IP" or "IP:PORT"; port 0 lets Fast DDS use the well-known ports of the domain.
rtps::Locator_t parseLocator(const std::string& text, const char* what) {
  rtps::Locator_t locator;
  const auto colon = text.find(':');
  const std::string address = text.substr(0, colon);
  in_addr parsed{};
  if (inet_pton(AF_INET, address.c_str(), &parsed) != 1) {
    throw std::runtime_error(std::string(what) + ": '" + text + "' is not an IPv4 address");
  }
  rtps::IPLocator::setIPv4(locator, address);
  if (colon != std::string::npos) {
    const int port = std::stoi(text.substr(colon + 1));
    if (port <= 0 || port > 65535) {
      throw std::runtime_error(std::string(what) + ": bad port in '" + text + "'");
    }
    locator.port = static_cast<uint32_t>(port);
  }
  return locator;
}

// A Discovery Server's GUID prefix as `fastdds discovery -i ID` makes it.
rtps::GuidPrefix_t serverPrefix(int id) {
  rtps::GuidPrefix_t prefix;
  std::istringstream("44.53.00.5f.45.50.52.4f.53.49.4d.41") >> prefix;
  prefix.value[2] = static_cast<rtps::octet>(id);
  return prefix;
}

// Every IPv4 address of this host with its interface name (getifaddrs).
std::vector<std::pair<std::string, std::string>> hostInterfaces() {
  ifaddrs* list = nullptr;
  if (getifaddrs(&list) != 0) throw std::runtime_error("dds.interfaces: getifaddrs failed");
  std::vector<std::pair<std::string, std::string>> result;
  for (ifaddrs* it = list; it != nullptr; it = it->ifa_next) {
    if (it->ifa_addr == nullptr || it->ifa_addr->sa_family != AF_INET) continue;
    char text[INET_ADDRSTRLEN];
    const auto* sin = reinterpret_cast<const sockaddr_in*>(it->ifa_addr);
    inet_ntop(AF_INET, &sin->sin_addr, text, sizeof(text));
    result.emplace_back(it->ifa_name, text);
  }
  freeifaddrs(list);
  return result;
}

fdds::DomainParticipantQos buildQos(const DdsConfig& config, const std::string& name) {
  fdds::DomainParticipantQos qos;
  qos.name(name);
  auto& builtin = qos.wire_protocol().builtin;
  const auto lease = config.liveliness_lease_s;
  // Participant lease a few times the liveliness lease, announced often enough to keep it.
  builtin.discovery_config.leaseDuration = eprosima::fastrtps::Duration_t(std::max(3.0 * lease, 3.0));
  builtin.discovery_config.leaseDuration_announcementperiod =
      eprosima::fastrtps::Duration_t(std::max(lease / 2.0, 0.5));

  // Transports: UDPv4 restricted to the configured interfaces, SHM optionally. The builtin
  // transports would use every interface, so they are off.
  const auto addresses = resolveInterfaces(config.interfaces);
  qos.transport().use_builtin_transports = false;
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList = addresses;
  udp->sendBufferSize = 1 << 21;
  udp->receiveBufferSize = 1 << 21;
  udp->maxMessageSize = config.max_message_bytes;
  qos.transport().user_transports.push_back(udp);
  if (config.shared_memory) {
    qos.transport().user_transports.push_back(
        std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>());
  }

  for (const auto& peer : config.initial_peers) {
    builtin.initialPeersList.push_back(parseLocator(peer, "dds.initial_peers"));
  }
  if (!config.multicast) {
    // A unicast metatraffic locator per interface (port 0: the well-known port of this
    // participant) replaces the default multicast one.
    for (const auto& address : addresses) {
      builtin.metatrafficUnicastLocatorList.push_back(parseLocator(address, "dds.interfaces"));
    }
  }
  if (!config.discovery_server.empty()) {
    std::string text = config.discovery_server;
    int id = 0;
    if (const auto hash = text.find('#'); hash != std::string::npos) {
      id = std::stoi(text.substr(hash + 1));
      text = text.substr(0, hash);
    }
    eprosima::fastdds::rtps::RemoteServerAttributes server;
    server.guidPrefix = serverPrefix(id);
    server.metatrafficUnicastLocatorList.push_back(parseLocator(text, "dds.discovery_server"));
    builtin.discovery_config.discoveryProtocol = rtps::DiscoveryProtocol_t::CLIENT;
    builtin.discovery_config.m_DiscoveryServers.push_back(server);
  }

  // Bulk topics (room geometry) are paced so that they never flood a robot's link.
  auto controller = std::make_shared<eprosima::fastdds::rtps::FlowControllerDescriptor>();
  controller->name = kBulkFlowController;
  controller->period_ms = 50;
  controller->max_bytes_per_period =
      static_cast<int32_t>(std::max(1.0, config.bulk_bytes_per_s * 0.05));
  qos.flow_controllers().push_back(controller);
  return qos;
}

}  // namespace

// Discovery callbacks (Fast DDS threads): the partition of every remote writer, and the
// participants that authentication refused (as far as Fast DDS reports them: a handshake that
// fails; a certificate of an unknown CA is dropped before any handshake, silently).
class Participant::Discovery : public fdds::DomainParticipantListener {
 public:
  void on_publisher_discovery(fdds::DomainParticipant* self, rtps::WriterDiscoveryInfo&& info) override {
    if (info.info.guid().guidPrefix == self->guid().guidPrefix) return;  // our own writers
    const auto& names = info.info.m_qos.m_partition.names();
    std::lock_guard<std::mutex> lock(mutex_);
    if (info.status == rtps::WriterDiscoveryInfo::REMOVED_WRITER) {
      partitions_.erase(info.info.guid());
    } else {
      partitions_[info.info.guid()] = names.empty() ? std::string() : names.front();
    }
  }

#if HAVE_SECURITY
  void onParticipantAuthentication(fdds::DomainParticipant*, rtps::ParticipantAuthenticationInfo&& info) override {
    if (info.status != rtps::ParticipantAuthenticationInfo::UNAUTHORIZED_PARTICIPANT) return;
    const auto n = ++refused_;
    if (n == 1 || n % 100 == 0) spdlog::warn("DDS security: refused a participant that failed authentication ({} so far)", n);
  }
#endif

  std::optional<std::string> partition(const rtps::GUID_t& writer) const {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = partitions_.find(writer);
    if (it == partitions_.end()) return std::nullopt;
    return it->second;
  }
  std::uint64_t refused() const { return refused_.load(); }
  std::size_t writers() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return partitions_.size();
  }

 private:
  mutable std::mutex mutex_;
  std::map<rtps::GUID_t, std::string> partitions_;
  std::atomic<std::uint64_t> refused_{0};
};

std::vector<std::string> resolveInterfaces(const std::vector<std::string>& interfaces) {
  const auto host = hostInterfaces();
  std::vector<std::string> addresses;
  for (const auto& entry : interfaces) {
    in_addr parsed{};
    const bool is_address = inet_pton(AF_INET, entry.c_str(), &parsed) == 1;
    bool found = false;
    for (const auto& [name, address] : host) {
      if (entry != (is_address ? address : name)) continue;
      addresses.push_back(address);
      found = true;
      if (is_address) break;
    }
    if (found) continue;
    // Fast DDS would log a transport error for an address that is not ours and run on with
    // no usable UDP transport, so neither kind of entry is passed on unchecked.
    throw std::runtime_error(
        "dds.interfaces: '" + entry +
        (is_address ? "' is not an address of any interface of this host"
                    : "' is neither an IPv4 address nor an interface with one"));
  }
  if (addresses.empty()) throw std::runtime_error("dds.interfaces: empty");
  return addresses;
}

Participant::Participant(const DdsConfig& config, const std::string& name, const std::string& agent,
                         const SecurityConfig& security)
    : config_(config), discovery_(std::make_unique<Discovery>()) {
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipantQos qos;
  if (!config.profiles_file.empty()) {
    if (factory->load_XML_profiles_file(config.profiles_file) != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error("dds.profiles_file: cannot load '" + config.profiles_file + "'");
    }
    factory->get_default_participant_qos(qos);
    qos.name(name);
  } else {
    qos = buildQos(config, name);
  }
  if (security.enabled) {
    const SecurityFiles files = securityFiles(security, agent);
    if (const std::string error = checkSecurityFiles(files); !error.empty()) {
      throw std::runtime_error("security: " + error);
    }
    partition_key_ = files.partition_key;
    for (const auto& [key, value] : securityProperties(files)) qos.properties().properties().emplace_back(key, value);
  }
  // Discovery callbacks only: every other status stays with the endpoints' own listeners.
  participant_ = factory->create_participant(config.domain_id, qos, discovery_.get(), fdds::StatusMask::none());
  if (participant_ == nullptr) {
    throw std::runtime_error("cannot create a DDS participant on domain " +
                             std::to_string(config.domain_id));
  }
  fdds::PublisherQos publisher_qos = fdds::PUBLISHER_QOS_DEFAULT;
  if (!agent.empty()) publisher_qos.partition().push_back(partitionOf(agent).c_str());
  fdds::SubscriberQos subscriber_qos = fdds::SUBSCRIBER_QOS_DEFAULT;
  subscriber_qos.partition().push_back("*");
  publisher_ = participant_->create_publisher(publisher_qos);
  subscriber_ = participant_->create_subscriber(subscriber_qos);
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    factory->delete_participant(participant_);
    throw std::runtime_error("cannot create the DDS publisher/subscriber");
  }
}

Participant::~Participant() {
  if (participant_ == nullptr) return;
  participant_->set_listener(nullptr);
  participant_->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

std::string Participant::partitionOf(const std::string& agent) const {
  return partition_key_.empty() ? agent : securedPartition(partition_key_, agent);
}

std::optional<std::string> Participant::writerPartition(const rtps::InstanceHandle_t& writer) const {
  return discovery_->partition(rtps::iHandle2GUID(writer));
}

std::uint64_t Participant::refusedParticipants() const { return discovery_->refused(); }

std::size_t Participant::discoveredWriters() const { return discovery_->writers(); }

fdds::Topic* Participant::topic(const std::string& name, fdds::TypeSupport type) {
  std::lock_guard<std::mutex> lock(topics_mutex_);
  if (auto it = topics_.find(name); it != topics_.end()) return it->second;
  if (participant_->find_type(type.get_type_name()).empty()) {
    if (type.register_type(participant_) != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error("cannot register DDS type " + type.get_type_name());
    }
  }
  auto* topic = participant_->create_topic(name, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  if (topic == nullptr) throw std::runtime_error("cannot create DDS topic " + name);
  topics_.emplace(name, topic);
  return topic;
}

std::string guidPrefixText(const eprosima::fastrtps::rtps::GuidPrefix_t& prefix) {
  static const char* digits = "0123456789abcdef";
  std::string text;
  for (const auto b : prefix.value) {
    text += digits[b >> 4];
    text += digits[b & 15];
  }
  return text;
}

}  // namespace sgraphs::dds
