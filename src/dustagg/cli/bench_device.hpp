#pragma once
// `dustagg bench --device gpu`: the bench collision (collide/bench_scenario.hpp) stepped by the
// backend make_stepper gives for the device, timed over whole run() calls (the state is back on
// the host when each returns). Reports the same state_hash as the CPU bench: equal hashes mean
// the backends agree bit for bit.
#include <nlohmann/json.hpp>

#include <cstddef>

#include "dustagg/backend/make_stepper.hpp"

namespace dustagg::cli {

nlohmann::json run_stepper_bench(std::size_t monomers_per_body, long steps, bool spatial_sort, Device device);
void print_stepper_bench(const nlohmann::json& r);

}  // namespace dustagg::cli
