// The agent's saved state (agent/daemon/state_store.hpp): a round trip restores every field;
// a restored S-Graph and broker go on exactly as the uninterrupted ones; corrupt, truncated
// and foreign state files are refused with the file named; the input resumes where it should.
#include "agent/daemon/state_store.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "agent/daemon/state_fields.hpp"
#include "agent/input/resume.hpp"
#include "broker_scene.hpp"
#include "sim/sensor_sources.hpp"
#include "test/fusion/synthetic_floor.hpp"

namespace sgraphs::agent {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("sgraphs-state-test-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

template <class T>
std::string encoded(const T& value) {
  state::Writer w;
  w(value);
  return w.take();
}

// The S-Graph of robot a on construction_site up to robot time `until_s`, frame by frame as the
// session plays it; returns the index of the first frame not played.
std::uint64_t play(slam::SGraph& graph, input::SensorSource& source,
                   std::optional<input::SensorFrame>& pending, double until_s) {
  while (pending && pending->stamp_s < until_s) {
    if (graph.addOdometry(*pending)) graph.addKeyframe(*pending, source.scan(*pending));
    pending = source.next();
  }
  return pending ? pending->index : 0;
}

// A broker that has aligned with a peer (the broker tests' shared-room scene).
struct AlignedBrokers {
  broker::GraphBroker a{config("a")}, b{config("b")};
  static broker::BrokerConfig config(const std::string& self) {
    broker::BrokerConfig c;
    c.self_agent = self;
    c.min_rooms_each = 1;
    return c;
  }
  AlignedBrokers() {
    std::mt19937 rng(7);
    const Isometry3 T_world_a = makePose(1.0, -2.0, 0.0, 0.4),
                    T_world_b = makePose(-3.0, 5.0, 0.0, -2.0);
    const test::PlacedRoom shared{test::officeRoom(6.0, 4.0), Isometry3::Identity()};
    const test::PlacedRoom only_a{test::officeRoom(4.0, 3.0), makePose(8.0, 0.0, 0.0, 0.0)};
    a.setOwnRoom(test::ownRoomFor(shared, T_world_a, 1, test::centreError(rng, 0.05)));
    a.setOwnRoom(test::ownRoomFor(only_a, T_world_a, 2, test::centreError(rng, 0.05)));
    b.setOwnRoom(test::ownRoomFor(shared, T_world_b, 11, test::centreError(rng, 0.05)));
    a.onPeerDescriptor(*b.ownDescriptor(11));
    b.onPeerDescriptor(*a.ownDescriptor(1));
    test::exchange(a, b, 1.0);
  }
};

// A fusion that holds two peers' vertices, alignments and imports (the fusion tests' floor).
fusion::PeerFusion::State fusionState() {
  using namespace fusion::testing;
  ThreeAgents agents;
  const Floor floor = makeFloor();
  const MapLayer alpha = agentLayer(floor, "alpha", agents.T_world_alpha, {kR0, kR1, kCorridor}, 1,
                                    localPlaneId, localRoomId);
  const MapLayer bravo = agentLayer(floor, "bravo", agents.T_world_bravo, {kR1, kCorridor, kR3}, 2,
                                    peerPlaneId, peerRoomId);
  fusion::FusionConfig config;
  fusion::PeerFusion fusion("alpha", config);
  for (const auto& r : bravo.rooms) fusion.addPeerRoom(r);
  for (const auto& p : bravo.planes) fusion.addPeerPlane(p);
  broker::Alignment a;
  a.self = "alpha";
  a.peer = "bravo";
  a.T_self_peer = agents.T_world_alpha.inverse() * agents.T_world_bravo;
  a.covariance = Matrix6::Identity() * 1e-4;
  a.rooms = {{localRoomId(kR1), peerRoomId(kR1)}};
  a.revision = 1;
  fusion.addBrokerAlignment(a, 5.0);
  fusion.update(alpha.rooms, alpha.planes, 6.0);
  fusion.peerLeft("bravo", 7.0);
  return fusion.state();
}

// A state with every part filled: robot a's S-Graph after 40 s of construction_site, an aligned
// broker, a fusion with imports, publication records, counters and one earlier restart.
AgentState fullState(const AgentConfig& config) {
  auto source = sim::makeSimSource("construction_site", 1, "a");
  std::optional<input::SensorFrame> pending = source->next();
  slam::SGraph graph(config.slam, config.agent.name);
  AgentState s;
  s.identity = identityOf(config);
  s.saved_unix_s = 1.7e9;
  s.incarnation = 0x1234567890abcdefULL;
  s.session.next_frame = play(graph, *source, pending, 40.0);
  s.session.robot_time_s = 40.0;
  s.session.sgraph = graph.state();
  Publisher publisher(config.publish);
  for (const auto& room : graph.rooms()) {
    publisher.descriptorBuilt(room, 3);
    publisher.sent(room, 12.5);
  }
  for (const auto& plane : graph.planes()) publisher.sent(plane);
  s.session.publisher = publisher.state();
  s.session.broker = AlignedBrokers().a.state();
  s.session.fusion = fusionState();
  s.traffic["sgraphs/status"] = {10, 2000, 11, 2100};
  RestartRecord earlier;
  earlier.unix_s = 1.6e9;
  earlier.frames_skipped = 17;
  earlier.keyframes = 5;
  s.restarts.push_back(earlier);
  return s;
}

AgentConfig simConfig(const std::string& name = "a") {
  AgentConfig c;
  c.agent.name = name;
  c.input.type = "sim";
  c.input.scenario = "construction_site";
  c.input.seed = 1;
  c.input.robot = "a";
  c.slam.backend.asynchronous = false;
  return c;
}

class StateStoreTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { saved_ = new AgentState(fullState(simConfig())); }
  static void TearDownTestSuite() { delete saved_; }
  static AgentState* saved_;
};
AgentState* StateStoreTest::saved_ = nullptr;

TEST_F(StateStoreTest, RoundTripRestoresEveryField) {
  const AgentState& s = *saved_;
  ASSERT_GT(s.session.sgraph.keyframes.size(), 10u);
  ASSERT_FALSE(s.session.sgraph.rooms.active.empty());
  ASSERT_TRUE(s.session.broker.peers.at("b").alignment.has_value());
  ASSERT_FALSE(s.session.fusion.imports.rooms.empty());

  const fs::path dir = scratch("roundtrip");
  StateStore store(dir);
  std::string error;
  ASSERT_TRUE(store.save(s, error)) << error;
  StateStore reopened(dir);
  const std::optional<AgentState> loaded = reopened.load(s.identity);
  ASSERT_TRUE(loaded.has_value());
  // Every field the format holds, compared through its encoding (doubles bit for bit) ...
  EXPECT_TRUE(encoded(loaded->identity) == encoded(s.identity));
  EXPECT_EQ(loaded->saved_unix_s, s.saved_unix_s);
  EXPECT_EQ(loaded->incarnation, s.incarnation);
  EXPECT_TRUE(encoded(loaded->session.sgraph) == encoded(s.session.sgraph));
  EXPECT_TRUE(encoded(loaded->session.publisher) == encoded(s.session.publisher));
  EXPECT_TRUE(encoded(loaded->session.broker) == encoded(s.session.broker));
  EXPECT_TRUE(encoded(loaded->session.fusion) == encoded(s.session.fusion));
  EXPECT_TRUE(encoded(*loaded) == encoded(s));
  // ... the keyframe clouds, kept in files of their own ...
  ASSERT_EQ(loaded->session.sgraph.keyframes.size(), s.session.sgraph.keyframes.size());
  for (std::size_t k = 0; k < s.session.sgraph.keyframes.size(); ++k) {
    ASSERT_TRUE(loaded->session.sgraph.keyframes[k].points_keyframe);
    EXPECT_EQ(*loaded->session.sgraph.keyframes[k].points_keyframe,
              *s.session.sgraph.keyframes[k].points_keyframe)
        << "keyframe " << k;
  }
  // ... and a few fields by value, so that an encoding that dropped them would show.
  EXPECT_EQ(loaded->session.next_frame, s.session.next_frame);
  EXPECT_EQ(loaded->traffic.at("sgraphs/status").bytes_received, 2100u);
  EXPECT_EQ(loaded->restarts.at(0).frames_skipped, 17u);
  EXPECT_EQ(loaded->session.fusion.peers.at("bravo").broker_found_s, 5.0);
  EXPECT_FALSE(loaded->session.fusion.peers.at("bravo").alive);
  EXPECT_TRUE(loaded->session.sgraph.keyframes.back().T_map_keyframe.isApprox(
      s.session.sgraph.keyframes.back().T_map_keyframe, 0.0));
  fs::remove_all(dir);
}

TEST_F(StateStoreTest, ASecondSaveWritesOnlyTheNewClouds) {
  const fs::path dir = scratch("incremental");
  StateStore store(dir);
  std::string error;
  AgentState s = *saved_;
  const auto all = s.session.sgraph.keyframes;
  s.session.sgraph.keyframes.resize(all.size() / 2);
  ASSERT_TRUE(store.save(s, error)) << error;
  const auto first_cloud = dir / "keyframes" / "000000.cloud";
  const auto written = fs::last_write_time(first_cloud);
  s.session.sgraph.keyframes = all;
  ASSERT_TRUE(store.save(s, error)) << error;
  EXPECT_EQ(fs::last_write_time(first_cloud), written);
  EXPECT_EQ(static_cast<std::size_t>(std::distance(fs::directory_iterator(dir / "keyframes"), {})),
            all.size());
  EXPECT_EQ(StateStore(dir).load(s.identity)->session.sgraph.keyframes.size(), all.size());
  fs::remove_all(dir);
}

// Restored into a fresh S-Graph, the graph goes on exactly as the one never interrupted.
TEST_F(StateStoreTest, RestoredSGraphGoesOnAsTheUninterruptedOne) {
  const AgentConfig config = simConfig();
  auto source = sim::makeSimSource("construction_site", 1, "a");
  std::optional<input::SensorFrame> pending = source->next();
  slam::SGraph uninterrupted(config.slam, "a");
  const std::uint64_t next = play(uninterrupted, *source, pending, 40.0);

  const fs::path dir = scratch("continue");
  AgentState s;
  s.identity = identityOf(config);
  s.session.next_frame = next;
  s.session.sgraph = uninterrupted.state();
  std::string error;
  ASSERT_TRUE(StateStore(dir).save(s, error)) << error;
  std::optional<AgentState> loaded = StateStore(dir).load(s.identity);
  ASSERT_TRUE(loaded);
  slam::SGraph resumed(config.slam, "a");
  resumed.restore(std::move(loaded->session.sgraph));

  auto second = sim::makeSimSource("construction_site", 1, "a");
  std::optional<input::SensorFrame> resumed_pending = second->next();
  EXPECT_EQ(input::resumeInput(*second, resumed_pending, loaded->session.next_frame, std::nullopt),
            0u);
  ASSERT_TRUE(resumed_pending && pending);
  EXPECT_EQ(resumed_pending->index, pending->index);
  play(uninterrupted, *source, pending, 70.0);
  play(resumed, *second, resumed_pending, 70.0);
  uninterrupted.finish();
  resumed.finish();
  ASSERT_GT(resumed.keyframes().size(), s.session.sgraph.keyframes.size()) << "it went on";
  // Everything but the wall-clock stage timings, bit for bit.
  slam::SGraphState resumed_state = resumed.state(), uninterrupted_state = uninterrupted.state();
  resumed_state.timings = uninterrupted_state.timings = {};
  EXPECT_TRUE(encoded(resumed_state) == encoded(uninterrupted_state));
  EXPECT_EQ(resumed.rooms().size(), uninterrupted.rooms().size());
  fs::remove_all(dir);
}

// A restored broker holds the same state and takes the same decisions on new input.
TEST(BrokerState, RestoredBrokerGoesOnAsTheUninterruptedOne) {
  AlignedBrokers scene;
  ASSERT_TRUE(scene.a.alignment("b").has_value()) << test::describeRejections(scene.a);
  broker::BrokerState state;
  {
    state::Writer w;
    w(scene.a.state());
    state::Reader r(w.bytes().data(), w.bytes().size());
    r(state);
  }
  broker::GraphBroker restored(AlignedBrokers::config("a"));
  ASSERT_TRUE(restored.restore(state));
  EXPECT_TRUE(encoded(restored.state()) == encoded(scene.a.state()));
  EXPECT_EQ(restored.alignment("b")->revision, scene.a.alignment("b")->revision);
  EXPECT_EQ(restored.stats().room_registrations, scene.a.stats().room_registrations);
  // A second shared room refines both the same way.
  std::mt19937 rng(5);
  const Isometry3 T_world_a = makePose(1.0, -2.0, 0.0, 0.4),
                  T_world_b = makePose(-3.0, 5.0, 0.0, -2.0);
  // Clear of a's room at (8, 0): a peer room laid over a room of another size withdraws.
  const test::PlacedRoom second{test::officeRoom(7.0, 3.5), makePose(0.0, 9.0, 0.0, M_PI / 2)};
  const broker::OwnRoom own = test::ownRoomFor(second, T_world_a, 3, test::centreError(rng, 0.05));
  scene.b.setOwnRoom(test::ownRoomFor(second, T_world_b, 12, test::centreError(rng, 0.05)));
  for (broker::GraphBroker* broker : {&scene.a, &restored}) {
    broker->setOwnRoom(own);
    broker->onPeerDescriptor(*scene.b.ownDescriptor(12));
    for (int round = 0; round < 3; ++round) {
      for (const auto& request : broker->step(2.0 + round).geometry_requests) {
        if (auto answer = scene.b.geometryFor(request.room_id)) broker->onPeerGeometry(*answer);
      }
    }
  }
  EXPECT_EQ(restored.alignment("b")->revision, scene.a.alignment("b")->revision);
  EXPECT_GE(scene.a.stats().hypotheses, 2u) << "the second room matched too";
  EXPECT_TRUE(encoded(restored.state()) == encoded(scene.a.state()));
  EXPECT_EQ(restored.stats().room_registrations, scene.a.stats().room_registrations)
      << "nothing validated twice";
}

// --- a peer that comes back ------------------------------------------------------------------

// Started over without its state, a peer's revisions begin again: after peerRestarted its lower
// revisions replace what we hold instead of being refused as stale.
TEST(PeerRestart, ANewIncarnationsRevisionsReplaceTheHeldOnes) {
  AlignedBrokers scene;
  broker::PeerRoomDescriptor d = *scene.b.ownDescriptor(11);
  d.revision = 7;
  d.T_map_room.translation().x() += 0.5;  // a new look
  ASSERT_TRUE(scene.a.onPeerDescriptor(d));
  d.revision = 1;
  d.T_map_room.translation().x() -= 0.5;
  EXPECT_FALSE(scene.a.onPeerDescriptor(d));
  EXPECT_EQ(scene.a.counters().at("descriptor_stale"), 1u);
  scene.a.peerRestarted("b");
  EXPECT_TRUE(scene.a.onPeerDescriptor(d));
  EXPECT_EQ(scene.a.counters().at("descriptor_stale"), 1u);
  EXPECT_EQ(scene.a.state().peers.at("b").rooms.at(11).descriptor.revision, 1u);

  fusion::PeerStore store;
  slam::Room room;
  room.id = 3;
  room.source_agent = "b";
  room.revision = 9;
  ASSERT_TRUE(store.add(room));
  room.revision = 2;
  EXPECT_FALSE(store.add(room));
  store.peerRestarted("b");
  EXPECT_TRUE(store.add(room));
  room.revision = 1;
  EXPECT_FALSE(store.add(room)) << "renewed once: then revisions go on as usual";
}

// A resumed peer publishes its rooms again under higher revisions: the same look only updates
// the revision (no candidate examined or validated again).
TEST(PeerRestart, AHigherRevisionWithTheSameLookRedoesNothing) {
  AlignedBrokers scene;
  const auto registrations = scene.a.stats().room_registrations;
  broker::PeerRoomDescriptor d = *scene.b.ownDescriptor(11);
  d.revision += 1 << 16;
  ASSERT_TRUE(scene.a.onPeerDescriptor(d));
  EXPECT_EQ(scene.a.state().peers.at("b").rooms.at(11).descriptor.revision, d.revision);
  EXPECT_FALSE(scene.a.state().peers.at("b").candidates.empty());
  for (int round = 0; round < 3; ++round) scene.a.step(2.0 + round);
  EXPECT_EQ(scene.a.stats().room_registrations, registrations);
  EXPECT_EQ(scene.a.alignment("b")->revision, 1u);
}

// --- refusals ------------------------------------------------------------------------------

std::string loadError(const fs::path& dir, const StateIdentity& identity) {
  try {
    StateStore(dir).load(identity);
  } catch (const StateError& e) {
    return e.what();
  }
  return "";
}

class StateRefusal : public StateStoreTest {
 protected:
  void SetUp() override {
    dir = scratch(::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::string error;
    ASSERT_TRUE(StateStore(dir).save(*saved_, error)) << error;
  }
  void TearDown() override { fs::remove_all(dir); }
  std::string bytes(const fs::path& path) const {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  void write(const fs::path& path, const std::string& text) const {
    std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
  }
  fs::path dir;
};

TEST_F(StateRefusal, AnEmptyDirectoryIsAFreshStart) {
  const fs::path empty = scratch("empty");
  EXPECT_FALSE(StateStore(empty).load(saved_->identity).has_value());
  EXPECT_TRUE(fs::is_directory(empty / "keyframes"));
  fs::remove_all(empty);
}

TEST_F(StateRefusal, AnotherAgentsStateIsRefused) {
  const std::string error = loadError(dir, identityOf(simConfig("b")));
  EXPECT_NE(error.find((dir / "state.bin").string()), std::string::npos) << error;
  EXPECT_NE(error.find("agent 'a'"), std::string::npos) << error;
}

TEST_F(StateRefusal, AnotherInputsStateIsRefused) {
  AgentConfig other = simConfig();
  other.input.seed = 2;
  EXPECT_NE(loadError(dir, identityOf(other)).find("seed 1"), std::string::npos);
  other = simConfig();
  other.input.scenario = "office_4";
  EXPECT_NE(loadError(dir, identityOf(other)).find("construction_site"), std::string::npos);
}

TEST_F(StateRefusal, AFlippedByteIsRefused) {
  std::string b = bytes(dir / "state.bin");
  b[b.size() / 2] = static_cast<char>(b[b.size() / 2] ^ 0x5a);
  write(dir / "state.bin", b);
  const std::string error = loadError(dir, saved_->identity);
  EXPECT_NE(error.find("state.bin"), std::string::npos) << error;
  EXPECT_NE(error.find("corrupt"), std::string::npos) << error;
}

TEST_F(StateRefusal, ATruncatedFileIsRefused) {
  for (const std::size_t keep :
       {std::size_t{0}, std::size_t{5}, std::size_t{30}, bytes(dir / "state.bin").size() - 1}) {
    write(dir / "state.bin", bytes(dir / "state.bin").substr(0, keep));
    std::string error = loadError(dir, saved_->identity);
    EXPECT_NE(error.find("state.bin"), std::string::npos) << keep << ": " << error;
    std::string again;
    ASSERT_TRUE(StateStore(dir).save(*saved_, again)) << again;
  }
}

TEST_F(StateRefusal, AMissingOrDamagedCloudIsRefused) {
  const fs::path cloud = dir / "keyframes" / "000003.cloud";
  const std::string original = bytes(cloud);
  fs::remove(cloud);
  EXPECT_NE(loadError(dir, saved_->identity).find("000003.cloud"), std::string::npos);
  write(cloud, original.substr(0, original.size() - 8));
  EXPECT_NE(loadError(dir, saved_->identity).find("000003.cloud"), std::string::npos);
  // Another keyframe's cloud under this name.
  fs::copy_file(dir / "keyframes" / "000004.cloud", cloud, fs::copy_options::overwrite_existing);
  const std::string error = loadError(dir, saved_->identity);
  EXPECT_NE(error.find("keyframe 4"), std::string::npos) << error;
}

TEST_F(StateRefusal, GarbageAndOtherVersionsAreRefused) {
  write(dir / "state.bin", "not a state at all, just text");
  EXPECT_NE(loadError(dir, saved_->identity).find("no SGSTATE header"), std::string::npos);
  std::string b = (std::string("SGSTATE") + '\0') + std::string(24, '\0');
  b[8] = 9;  // format version 9
  write(dir / "state.bin", b);
  EXPECT_NE(loadError(dir, saved_->identity).find("format version 9"), std::string::npos);
}

// A payload with a valid checksum that still does not decode (a count beyond its bytes).
TEST(StateCodec, CountsBeyondTheBytesLeftThrow) {
  state::Writer w;
  w(std::uint64_t{1000000});
  state::Reader r(w.bytes().data(), w.bytes().size());
  std::vector<slam::Room> rooms;
  EXPECT_THROW(r(rooms), state::StateFormatError);
  state::Reader short_read(w.bytes().data(), 3);
  std::uint64_t n = 0;
  EXPECT_THROW(short_read(n), state::StateFormatError);
}

// --- where the input goes on ----------------------------------------------------------------

TEST(ResumeInput, GoesOnFromTheFirstFrameNotPlayedOrTheOneDueNow) {
  auto source = sim::makeSimSource("construction_site", 1, "b");
  std::optional<input::SensorFrame> pending = source->next();
  // Rate 0 (no clock): the next frame after the save.
  EXPECT_EQ(input::resumeInput(*source, pending, 120, std::nullopt), 0u);
  ASSERT_TRUE(pending);
  EXPECT_EQ(pending->index, 120u);
  const double saved_s = pending->stamp_s;

  // On the shared clock 10 s later: every frame earlier than the clock is skipped.
  auto clocked = sim::makeSimSource("construction_site", 1, "b");
  std::optional<input::SensorFrame> at = clocked->next();
  const std::uint64_t skipped = input::resumeInput(*clocked, at, 120, saved_s + 10.0);
  ASSERT_TRUE(at);
  EXPECT_GE(at->stamp_s, saved_s + 10.0);
  EXPECT_EQ(at->index, 120u + skipped);
  EXPECT_NEAR(static_cast<double>(skipped), 10.0 * 10.0, 1.0) << "10 Hz frames over 10 s";

  // The input had ended before the save: nothing left to play.
  auto ended = sim::makeSimSource("construction_site", 1, "b");
  std::optional<input::SensorFrame> none = ended->next();
  EXPECT_EQ(input::resumeInput(*ended, none, std::nullopt, 50.0), 0u);
  EXPECT_FALSE(none);
}

}  // namespace
}  // namespace sgraphs::agent
