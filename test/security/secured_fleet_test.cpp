// DDS Security with real participants on loopback: a secured agent (synthetic rooms and planes)
// against outsiders. Each refusal is checked beside a control that shows the same probe does
// reach an agent that is not secured, or a participant that is allowed, so no check passes
// because nothing was sent.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "agent/daemon/synthetic.hpp"
#include "common/dds/endpoint.hpp"
#include "idl/sgraphsPubSubTypes.h"
#include "test/support/agent_process.hpp"

namespace sgraphs::test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

constexpr int kDomainBase = 200;  // 200..209: one domain per test
const char* kRoomVertices = "sgraphs/room_vertices";
const char* kPlaneVertices = "sgraphs/plane_vertices";

class SecuredFleet : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    pki_ = testDir("pki");
    const std::string make_pki = std::string(SGRAPHS_SOURCE_DIR) + "/scripts/make_pki ";
    ASSERT_EQ(std::system((make_pki + (pki_ / "fleet").string() + " --agents a,b,c >/dev/null").c_str()), 0);
    ASSERT_EQ(std::system((make_pki + (pki_ / "other").string() + " --agents b >/dev/null").c_str()), 0);
  }
  static void TearDownTestSuite() { fs::remove_all(pki_); }

  static dds::SecurityConfig credentials(const std::string& fleet) {
    dds::SecurityConfig s;
    s.enabled = true;
    s.dir = (pki_ / fleet).string();
    return s;
  }
  // Agent `a` publishing 3 synthetic rooms and 6 planes, secured or not.
  std::unique_ptr<AgentProcess> agentA(int domain, bool secured, const std::string& dir_name) {
    std::vector<std::string> sets{"dds.domain_id=" + std::to_string(domain), "agent.stats_period_s=0.2",
                                  "synthetic.rooms=3", "synthetic.planes=6"};
    if (secured) {
      sets.push_back("security.enabled=true");
      sets.push_back("security.dir=" + (pki_ / "fleet").string());
    }
    return std::make_unique<AgentProcess>("a", testDir(dir_name), sets);
  }
  static fs::path pki_;
};
fs::path SecuredFleet::pki_;

dds::DdsConfig ddsOn(int domain) {
  dds::DdsConfig c;
  c.domain_id = domain;
  return c;
}

// A probe participant: reads room and plane vertices, counts what arrives.
struct Probe {
  Probe(int domain, const std::string& partition, const dds::SecurityConfig& security)
      : participant(ddsOn(domain), "probe/" + partition, partition, security),
        rooms(participant, kRoomVertices, dds::TopicKind::kState, traffic,
              [this](msg::RoomVertex&&, const eprosima::fastdds::dds::SampleInfo&) { ++received; }),
        planes(participant, kPlaneVertices, dds::TopicKind::kState, traffic,
               [this](msg::PlaneVertex&&, const eprosima::fastdds::dds::SampleInfo&) { ++received; }) {}
  dds::TrafficCounters traffic;
  dds::Participant participant;
  std::atomic<int> received{0};
  dds::Reader<msg::RoomVertex, msg::RoomVertexPubSubType> rooms;
  dds::Reader<msg::PlaneVertex, msg::PlaneVertexPubSubType> planes;
};

int rejected(const AgentProcess& agent, const std::string& reason) {
  const auto stats = agent.read("stats.json");
  return stats ? (*stats)["rejected"].value(reason, 0) : -1;
}

bool holdsRoomsOf(const AgentProcess& agent, const std::string& peer) {
  const auto received = agent.read("received.json");
  return received && (*received)["room_vertices"].contains(peer);
}

TEST_F(SecuredFleet, ParticipantWithoutCredentialsSeesAndChangesNothing) {
  for (const bool secured : {false, true}) {
    SCOPED_TRACE(secured ? "secured agent" : "control: unsecured agent");
    const int domain = kDomainBase + (secured ? 1 : 0);
    auto a = agentA(domain, secured, secured ? "outsider" : "outsider-control");
    Probe probe(domain, "x", {});
    dds::Writer<msg::RoomVertex, msg::RoomVertexPubSubType> injector(probe.participant, kRoomVertices,
                                                                      dds::TopicKind::kState, probe.traffic);
    const bool reached = eventually(8s, [&] {
      injector.write(agent::synthetic::room("x", 7));
      return probe.received.load() >= 9 && holdsRoomsOf(*a, "x");
    });
    if (secured) {
      EXPECT_FALSE(reached);
      EXPECT_EQ(probe.received.load(), 0) << "an outsider read the secured agent's vertices";
      EXPECT_EQ(probe.participant.discoveredWriters(), 0u) << "an outsider discovered a secured writer";
      EXPECT_FALSE(holdsRoomsOf(*a, "x")) << "the secured agent took an outsider's room";
      EXPECT_TRUE(a->peers().empty());
    } else {
      EXPECT_TRUE(reached) << "the probe does not work: it should reach an unsecured agent";
    }
    EXPECT_EQ(a->stop(), 0);
  }
}

TEST_F(SecuredFleet, CertificateOfAnotherCaIsRefused) {
  const int domain = kDomainBase + 2;
  auto a = agentA(domain, true, "other-ca");
  // b's identity from a CA the fleet does not trust; then b's real identity as the control.
  for (const std::string fleet : {"other", "fleet"}) {
    SCOPED_TRACE(fleet);
    Probe probe(domain, "b", credentials(fleet));
    dds::Writer<msg::RoomVertex, msg::RoomVertexPubSubType> injector(probe.participant, kRoomVertices,
                                                                      dds::TopicKind::kState, probe.traffic);
    const bool reached = eventually(8s, [&] {
      injector.write(agent::synthetic::room("b", 5));
      return probe.received.load() >= 9 && holdsRoomsOf(*a, "b");
    });
    EXPECT_EQ(reached, fleet == "fleet");
    if (fleet == "other") {
      EXPECT_EQ(probe.received.load(), 0) << "a participant of another CA read the agent's vertices";
      EXPECT_EQ(probe.participant.discoveredWriters(), 0u);
      EXPECT_FALSE(holdsRoomsOf(*a, "b")) << "the agent took a room from a participant of another CA";
    }
  }
  EXPECT_EQ(a->stop(), 0);
}

TEST_F(SecuredFleet, AgentWritingUnderAnotherNameIsDroppedAndCounted) {
  const int domain = kDomainBase + 3;
  auto a = agentA(domain, true, "impersonation");
  // b holds valid credentials; it may publish only in its own partition.
  {
    dds::SecurityConfig b_as_c = credentials("fleet");
    b_as_c.certificate = (pki_ / "fleet" / "b" / "cert.pem").string();
    b_as_c.private_key = (pki_ / "fleet" / "b" / "key.pem").string();
    b_as_c.permissions = (pki_ / "fleet" / "b" / "permissions.p7s").string();
    Probe impostor(domain, "c", b_as_c);
    using RoomWriter = dds::Writer<msg::RoomVertex, msg::RoomVertexPubSubType>;
    EXPECT_THROW(RoomWriter(impostor.participant, kRoomVertices, dds::TopicKind::kState, impostor.traffic),
                 std::runtime_error)
        << "b's permissions let it create a writer in c's partition";
  }
  Probe b(domain, "b", credentials("fleet"));
  dds::Writer<msg::RoomVertex, msg::RoomVertexPubSubType> writer(b.participant, kRoomVertices,
                                                                  dds::TopicKind::kState, b.traffic);
  // A room in b's own name is taken (control); one that claims to be c's is dropped.
  EXPECT_TRUE(eventually(10s, [&] {
    writer.write(agent::synthetic::room("b", 1));
    writer.write(agent::synthetic::room("c", 2));
    return holdsRoomsOf(*a, "b") && rejected(*a, "wrong_writer") >= 1;
  }));
  EXPECT_FALSE(holdsRoomsOf(*a, "c"));
  EXPECT_GE(rejected(*a, "wrong_writer"), 1);
  EXPECT_EQ(a->stop(), 0);
}

}  // namespace
}  // namespace sgraphs::test
