// A checkpoint belongs to a run by its identity (io/checkpoint_file.hpp same_run): the inputs
// count by their checksums, not by the path spelling, so a study directory that was moved (or a
// command given another relative path) continues; any other difference is another run.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "dustagg/io/checkpoint_file.hpp"

using dustagg::same_run;
using nlohmann::json;

TEST(SameRun, InputPathsDoNotCountTheirChecksumsDo) {
  const json collide = {{"v_imp_m_s", 3.17},
                        {"input_a", {{"path", "out/c/prep/s.agg"}, {"fnv64", "73da"}}},
                        {"input_b", {{"path", "out/c/prep/s.agg"}, {"fnv64", "73da"}}}};
  json moved = collide;
  moved["input_a"]["path"] = "/work/c/prep/s.agg";
  moved["input_b"]["path"] = "/work/c/prep/s.agg";
  EXPECT_TRUE(same_run(collide, moved));
  json other_file = moved;
  other_file["input_b"]["fnv64"] = "0000";
  EXPECT_FALSE(same_run(collide, other_file));
  json other_speed = moved;
  other_speed["v_imp_m_s"] = 3.18;
  EXPECT_FALSE(same_run(collide, other_speed));

  const json compress = {{"input", "a/b.agg"}, {"input_xxh64", "ab12"}, {"targets", {0.3, 0.5}}};
  json elsewhere = compress;
  elsewhere["input"] = "../x/b.agg";
  EXPECT_TRUE(same_run(compress, elsewhere));
  elsewhere["input_xxh64"] = "ab13";
  EXPECT_FALSE(same_run(compress, elsewhere));
  // A path without a checksum beside it is an option like any other.
  EXPECT_FALSE(same_run(json{{"output", "a"}}, json{{"output", "b"}}));
}
