// Collision checkpoints of dustagg before named fields (io/legacy_checkpoint.hpp): a file written
// the way commit d9820ef wrote it (its write_state and collision checkpoint writer, reproduced
// below from that commit) is read into an engine that continues bit for bit like the run that
// wrote it; damaged ones are refused with an InputError.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include "dustagg/io/input_error.hpp"
#include "dustagg/io/legacy_checkpoint.hpp"
#include "old_checkpoint_writer.hpp"
#include "bitwise.hpp"
#include "helpers.hpp"

namespace {

using namespace dustagg;
using tsupport::OldRun;
using tsupport::old_checkpoint;

std::string temp_path(const char* name) {
  const auto dir = std::filesystem::temp_directory_path() / ("dustagg-legacy-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}
void write_file(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

OldRun old_run(const System& sys) {
  OldRun r;
  r.header = {{"identity", {{"v_imp_m_s", 5.0}, {"seed", 1}, {"stop_when_separated", false}}},
              {"t_end", 400.0}, {"n_steps", 4000}, {"rows", {{0.0, 1.5, -2.0}}}, {"wall_s", 12.5}};
  r.x0.assign(sys.particles().x.begin(), sys.particles().x.end());
  r.at_contact = sys.particle_books();
  return r;
}

TEST(LegacyCheckpoint, OldCollisionCheckpointContinuesBitForBit) {
  tsupport::ScopedThreads one(1);
  for (const uint32_t version : {1u, 2u}) {
    System straight = tsupport::bcca_collision(6, 5.0, 0.1);
    straight.run(1000);
    ASSERT_GT(straight.contacts().size(), 0u);
    const OldRun r = old_run(straight);
    const std::string path = temp_path("old.bin");
    write_file(path, old_checkpoint(straight, r, version));
    ASSERT_TRUE(is_legacy_collision_checkpoint(path));
    const double created_mid = straight.created_energy();
    straight.run(1000);
    ASSERT_NE(straight.created_energy(), created_mid) << "no contact made after the checkpoint";

    std::vector<Vec3> x0;
    std::vector<ChannelEnergy> at_contact, at_mc;
    Checkpoint ck = read_legacy_collision_checkpoint(path, [&](const RecordReader& rd) {
      const std::size_t n = rd.rows("x");
      rd.read("x0", "<f8", n, 3, x0);
      rd.read("at_contact", "<f8", n, 5, at_contact);
      rd.read("at_mc", "<f8", 0, 5, at_mc);
    });
    EXPECT_EQ(ck.driver, "collide");
    EXPECT_EQ(ck.identity, r.header["identity"]);
    nlohmann::json run = r.header;
    run.erase("identity");
    EXPECT_EQ(ck.run, run);
    EXPECT_TRUE(tsupport::same_bits(x0, r.x0));
    EXPECT_TRUE(tsupport::same_bits(at_contact, r.at_contact));
    EXPECT_EQ(ck.sys.step_count(), 1000);
    ck.sys.run(1000);
    tsupport::expect_same_state(straight, ck.sys);
    std::filesystem::remove(path);
  }
}

TEST(LegacyCheckpoint, DamagedOldCheckpointsAreRefused) {
  tsupport::ScopedThreads one(1);
  System sys = tsupport::bcca_collision(6, 5.0, 0.1);
  sys.run(200);
  const std::string good = old_checkpoint(sys, old_run(sys));
  const std::string path = temp_path("damaged.bin");
  const std::size_t state_at = good.find("DUSTSTAT");
  ASSERT_NE(state_at, std::string::npos);
  const std::size_t params_at = state_at + 12, box_at = params_at + 96 + 8, x_count_at = box_at + 24 + 8 + 8 + 40 + 8;
  uint64_t n = 0;
  std::memcpy(&n, good.data() + x_count_at, 8);
  ASSERT_EQ(n, sys.particles().size()) << "the test's offsets do not match the layout";
  auto refused = [&](const std::string& bytes, const std::string& why) {
    write_file(path, bytes);
    EXPECT_THROW(read_legacy_collision_checkpoint(path), InputError) << why;
  };
  for (const std::size_t cut : {std::size_t{10}, state_at + 5, x_count_at + 4, good.size() / 2, good.size() - 1})
    refused(good.substr(0, cut), "truncated at " + std::to_string(cut));
  refused(good + "x", "a trailing byte");
  std::string b = good;
  b[state_at + 8] = 3;  // state version 3
  refused(b, "unknown state version");
  b = good;
  b[params_at + 88] = 7;  // slip_books_work is not a bool
  refused(b, "bool byte 7");
  b = good;
  const uint64_t huge = uint64_t{1} << 40;
  std::memcpy(b.data() + x_count_at, &huge, 8);
  refused(b, "a count of 2^40 monomers");
  b = good;
  const double nan = std::nan("");
  std::memcpy(b.data() + x_count_at + 8, &nan, 8);
  refused(b, "NaN in a position (today's checks)");
  b = good;
  const double neg = -1;
  std::memcpy(b.data() + params_at + 96, &neg, 8);
  refused(b, "dt = -1 (today's checks)");
  System bad = sys;
  bad.contacts().pair[0][1] = static_cast<int32_t>(sys.particles().size());
  refused(old_checkpoint(bad, old_run(sys)), "a contact with a monomer that does not exist (today's checks)");
  OldRun no_identity = old_run(sys);
  no_identity.header.erase("identity");
  refused(old_checkpoint(sys, no_identity), "no identity");
  std::filesystem::remove(path);
  EXPECT_FALSE(is_legacy_collision_checkpoint(path));
}

TEST(LegacyCheckpoint, FindCheckpointLeavesAnOldOneAlone) {
  // The checkpoint reader of compress and relax (which never wrote this layout; collide reads it
  // before it gets here, collide/collision_run.cpp): refused, not taken for damage and
  // overwritten by a run that starts over.
  tsupport::ScopedThreads one(1);
  System sys = tsupport::bcca_collision(6, 5.0, 0.1);
  const std::string path = temp_path("checkpoint.bin");
  const std::string bytes = old_checkpoint(sys, old_run(sys));
  write_file(path, bytes);
  EXPECT_THROW(find_checkpoint(path, "collide", nlohmann::json::object()), InputError);
  std::ifstream in(path, std::ios::binary);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()), bytes);
  std::filesystem::remove(path);
}

}  // namespace
