// Determinism of the engine: a run continued from a checkpoint (io/checkpoint_file.hpp), fused
// runs and the contact-order restoration are bit-for-bit identical to the straight run (thread
// counts 1-8: test_thread_counts.cpp). The scenario is a
// friction-on collision of two 64-monomer aggregates at 5 m/s, so that contacts are made and
// pointers slip during the run (and after the restart point).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <unistd.h>
#include <string>
#include <utility>

#include "dustagg/prepare/compress.hpp"
#include "dustagg/collide/two_body.hpp"
#include "dustagg/io/checkpoint_file.hpp"
#include "dustagg/io/input_error.hpp"
#include "bitwise.hpp"
#include "helpers.hpp"

namespace {

using namespace dustagg;
using dustagg::tsupport::ScopedThreads;

System collision(double dt, double v_m_s = 5.0) { return tsupport::bcca_collision(6, v_m_s, dt); }

void expect_bitwise_equal(const System& a, const System& b) { tsupport::expect_same_state(a, b); }

constexpr int kSteps = 2000;

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string temp_checkpoint(const char* name) {
  const auto dir = std::filesystem::temp_directory_path() / ("dustagg-restart-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

const nlohmann::json kIdentity = {{"test", "restart"}};

TEST(Restart, CheckpointContinuesBitForBit) {
  // N steps straight vs N/2 steps, a checkpoint (named fields), read into a fresh System, N/2 more.
  ScopedThreads one(1);
  System straight = collision(0.1);
  straight.run(kSteps / 2);
  const std::size_t contacts_mid = straight.contacts().size();
  const double created_mid = straight.created_energy();
  const std::string path = temp_checkpoint("a.checkpoint");
  remove_checkpoint(path);
  write_checkpoint(path, "test", kIdentity, {{"k", 1}}, straight);
  straight.run(kSteps / 2);
  // The second half must exercise contact creation, or the restart of the neighbour bookkeeping goes
  // untested.
  ASSERT_NE(straight.created_energy(), created_mid) << "no contact made after the checkpoint";
  ASSERT_NE(straight.contacts().size(), contacts_mid);

  auto ck = find_checkpoint(path, "test", kIdentity);
  ASSERT_TRUE(ck.has_value());
  EXPECT_EQ(ck->run["k"], 1);
  System resumed = std::move(ck->sys);
  EXPECT_EQ(resumed.step_count(), kSteps / 2);
  // A freshly read state writes back to the same bytes.
  const std::string again = temp_checkpoint("b.checkpoint");
  remove_checkpoint(again);
  write_checkpoint(again, "test", kIdentity, {{"k", 1}}, resumed);
  EXPECT_EQ(read_bytes(again), read_bytes(path));
  resumed.run(kSteps / 2);
  expect_bitwise_equal(straight, resumed);
  remove_checkpoint(path);
  remove_checkpoint(again);
}

TEST(Restart, DamagedCheckpointFallsBackToThePreviousOne) {
  // A damaged checkpoint is never used: the previous one (PATH.prev) is, or none; another run's
  // checkpoint is an error, not a silent restart.
  ScopedThreads one(1);
  System sys = collision(0.1);
  const std::string path = temp_checkpoint("c.checkpoint");
  remove_checkpoint(path);
  write_checkpoint(path, "test", kIdentity, {{"k", 1}}, sys);
  sys.run(50);
  write_checkpoint(path, "test", kIdentity, {{"k", 2}}, sys);  // the first becomes c.checkpoint.prev
  ASSERT_EQ(find_checkpoint(path, "test", kIdentity)->run["k"], 2);
  std::string bytes = read_bytes(path);
  bytes[bytes.size() / 2] ^= 0x10;  // one flipped bit in the data block
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  auto back = find_checkpoint(path, "test", kIdentity);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->run["k"], 1);
  EXPECT_EQ(back->sys.step_count(), 0);
  std::ofstream(path + ".prev", std::ios::binary | std::ios::trunc) << bytes.substr(0, bytes.size() / 3);
  EXPECT_FALSE(find_checkpoint(path, "test", kIdentity).has_value());
  write_checkpoint(path, "test", kIdentity, {{"k", 3}}, sys);
  EXPECT_THROW(find_checkpoint(path, "test", {{"test", "another run"}}), InputError);
  EXPECT_FALSE(find_checkpoint(path, "another driver", kIdentity).has_value());
  remove_checkpoint(path);
}

TEST(Run, FusedStepsEqualSingleStepsBitForBit) {
  // run(n) fuses each step's corrector into the next step's predictor; step() n times does not.
  // Across contact creation, slips and the contact-order restoration (kContactSortInterval), on
  // one and on two threads, the two must agree bit for bit, and so must runs split into chunks.
  const int64_t n = System::kContactSortInterval + 7;
  for (const int threads : {1, 2}) {
    ScopedThreads t(threads);
    System fused = collision(0.1), single = collision(0.1), chunked = collision(0.1);
    for (System* s : {&fused, &single, &chunked}) s->set_parallel_min(0);
    fused.run(n);
    for (int64_t k = 0; k < n; ++k) single.step();
    for (int64_t done = 0, chunk = 1; done < n; chunk = 2 * chunk + 1) {
      const int64_t c = std::min(chunk, n - done);
      chunked.run(c);
      done += c;
    }
    chunked.run(0);  // a no-op
    ASSERT_GT(single.counters().contacts_made, 0);
    ASSERT_GT(single.energy().dissipated.roll, 0.0);
    expect_bitwise_equal(fused, single);
    expect_bitwise_equal(chunked, single);
  }
}

TEST(Run, NearListSkinDoesNotChangeResults) {
  // New contacts are looked for among the near list's pairs, rebuilt when the particles may have
  // moved half its skin. Skin 0 rebuilds it every step (the whole neighbour list scanned, as
  // before the near list); other skins must find the very same contacts, bit for bit, across
  // contacts made and broken (broken pairs join the near list between rebuilds), on 1 and 2 threads.
  const double r1 = tsupport::ice_params().r1;
  for (const int threads : {1, 2}) {
    ScopedThreads t(threads);
    System every_step = collision(0.1, 60.0);  // fast enough to break bonds
    every_step.set_parallel_min(0);
    every_step.set_near_skin(0);
    every_step.run(kSteps);
    ASSERT_GT(every_step.counters().contacts_made, 0);
    ASSERT_GT(every_step.counters().contacts_broken, 0) << "no contact broken: the unbond path goes untested";
    EXPECT_GE(every_step.counters().near_builds, kSteps);
    for (const double skin : {0.02 * r1, 0.2 * r1, 1.0 * r1}) {
      System s = collision(0.1, 60.0);
      s.set_parallel_min(0);
      s.set_near_skin(skin);
      s.run(kSteps);
      EXPECT_LT(s.counters().near_builds, skin > 0.1 * r1 ? kSteps / 4 : kSteps) << "skin " << skin;
      EXPECT_EQ(s.counters().contacts_made, every_step.counters().contacts_made) << "skin " << skin;
      expect_bitwise_equal(s, every_step);
    }
  }
}

TEST(Run, NearListRebuiltAfterParticlesAreMovedBetweenRuns) {
  // A driver may move particles between runs through particles() (set-ups, remaps), which the
  // near list's travel bound does not see. Two particles 2.21-2.3 r1 apart (outside the near list,
  // inside the neighbour list) are moved into touch between two runs, by less than the neighbour
  // list's own check would notice: the next run must make that contact, as the near list rebuilt
  // every step does, bit for bit.
  const double r1 = tsupport::ice_params().r1;
  auto moved = [&](double near_skin, int64_t& made_after) {
    System s = collision(0.1);
    s.set_parallel_min(0);
    s.set_near_skin(near_skin);
    s.run(50);
    const Particles& p = std::as_const(s).particles();
    auto bonded = [&](int32_t i, int32_t j) {
      for (const auto& q : s.contacts().pair)
        if ((q[0] == i && q[1] == j) || (q[0] == j && q[1] == i)) return true;
      return false;
    };
    int32_t a = -1, b = -1;
    for (int32_t i = 0; a < 0 && i < static_cast<int32_t>(p.size()); ++i)
      for (int32_t j = i + 1; j < static_cast<int32_t>(p.size()); ++j) {
        const double d = norm(p.x[static_cast<std::size_t>(i)] - p.x[static_cast<std::size_t>(j)]);
        if (d > 2.21 * r1 && d < 2.3 * r1 && !bonded(i, j)) { a = i; b = j; break; }
      }
    EXPECT_GE(a, 0) << "no pair to move";
    if (a < 0) return s;
    Particles& q = s.particles();
    const Vec3 r = q.x[static_cast<std::size_t>(a)] - q.x[static_cast<std::size_t>(b)];
    const Vec3 step = (0.5 * (norm(r) - 1.99 * r1) / norm(r)) * r;
    q.x[static_cast<std::size_t>(a)] -= step;
    q.x[static_cast<std::size_t>(b)] += step;
    const int64_t made_before = s.counters().contacts_made;
    s.run(20);
    made_after = s.counters().contacts_made - made_before;
    return s;
  };
  int64_t made_every = 0, made_default = 0;
  const System every_step = moved(0, made_every), default_skin = moved(0.2 * r1, made_default);
  EXPECT_GT(made_every, 0);
  EXPECT_EQ(made_default, made_every);
  expect_bitwise_equal(default_skin, every_step);
}

TEST(Threads, ContactOrderRestoredOnScheduleWithoutThreadDependence) {
  // Removals and creations put the table out of particle order; step() restores it every
  // kContactSortInterval steps. Across that step the two thread counts must still agree bit for bit.
  auto run_with = [](int threads, int64_t steps) {
    ScopedThreads t(threads);
    System sys = collision(0.1);
    sys.set_parallel_min(0);
    sys.run(steps);
    return sys;
  };
  const int64_t k = System::kContactSortInterval;
  const System before = run_with(1, k - 1);
  ASSERT_GT(before.counters().contacts_made, 0);
  ASSERT_FALSE(before.contacts_sorted()) << "the scenario must disorder the table, or this tests nothing";
  const System one = run_with(1, k + 1);
  const System two = run_with(2, k + 1);
  EXPECT_TRUE(one.contacts_sorted());
  expect_bitwise_equal(one, two);
}

}  // namespace
