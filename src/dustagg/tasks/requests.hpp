#pragma once
// The typed request of each preparation and collision stage: what `dustagg bcca|compress|sphere|
// collide` parses its options into and what a study's planner fills in, so that a study task and
// the command run by hand execute the same library call (tasks/run_stage.hpp) with the same values.
// A request is also shown as JSON (task logs, comparing two studies' tasks) and as the equivalent
// command line, each produced here and nowhere else.
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

#include "dustagg/prepare/compress.hpp"
#include "dustagg/prepare/relax.hpp"
#include "dustagg/prepare/sphere_cut.hpp"
#include "dustagg/collide/collision_run.hpp"
#include "dustagg/physics/material.hpp"

namespace dustagg {

// A material: a built-in preset, or a TOML file (which wins when given).
struct MaterialSource {
  std::string preset = "ice";
  std::string file;
  Material resolve() const;
};

struct BccaRequest {
  MaterialSource material;
  std::size_t monomers = 16384;  // a power of two
  uint64_t seed = 1;
  std::string output;            // .agg
};

struct CompressRequest {
  std::string input;             // an aggregate (or a periodic cell to continue)
  std::vector<double> targets;   // filling factors
  double strain_rate = kDefaultStrainRate, damping = 0.01, dt = 0.1, log_every = 100, hold = 0;
  double checkpoint_min = 30;    // wall minutes between checkpoints (0: none)
  bool no_fast_approach = false;
  bool force = false;            // discard a checkpoint at PREFIX.checkpoint
  std::string output_prefix;     // PREFIX_phi<F>.agg per target, PREFIX.csv
  // Where the steps run (--device): "cpu" or "gpu" (the CUDA backend, written to give the same
  // bits), so not part of what a run is (shown where it is not "cpu").
  std::string device = "cpu";
};

// The --relax-* choices: < 0 takes the default (or --relax-fast's), as if the option were absent.
struct RelaxChoice {
  bool fast = false;
  double stable = -1, min = -1, max = -1, ke = -1, damping = -1;
  RelaxOptions resolve() const;
};

struct SphereRequest {
  std::string cell;              // a periodic cell written by compress
  double radius_r1 = 0;
  uint64_t seed = 1;
  double max_radius_cells = kMaxRadiusInCells;
  RelaxChoice relax;
  bool no_relax = false;
  bool force = false;            // discard a checkpoint at OUTPUT.checkpoint
  std::string output;            // .agg
  // Where the steps run (--device): "cpu" or "gpu" (the CUDA backend); the same bits either way,
  // so not part of what a run is (shown where it is not "cpu").
  std::string device = "cpu";
};

struct CollideRequest {
  std::string a, b;              // body files; b empty: a second copy of a
  std::string output;            // run directory
  CollisionConfig cfg;
  bool force = false;            // overwrite a finished run or another run's checkpoint
  // Where the steps run (--device): "cpu" or "gpu" (the CUDA backend); the same bits either way,
  // so not part of what a run is (shown where it is not "cpu").
  std::string device = "cpu";
};

using StageRequest = std::variant<BccaRequest, CompressRequest, SphereRequest, CollideRequest>;

// Sets the device of a stage that steps a state (compress, sphere, collide; bcca has none).
void set_device(StageRequest& r, const std::string& device);

// {"command": "collide", ...every field...}: what a task log records and what decides whether two
// studies' tasks writing the same file are the same task.
nlohmann::json request_json(const StageRequest& r);
// The equivalent `dustagg` arguments (without the program name), e.g. {"collide", "A", "--velocity",
// "2", ...}: the key values always, the others where they differ from the command's defaults.
std::vector<std::string> request_args(const StageRequest& r);
// Program and arguments as one line a shell reads back (arguments quoted where needed).
std::string shell_command(const std::string& program, const std::vector<std::string>& args);

}  // namespace dustagg
