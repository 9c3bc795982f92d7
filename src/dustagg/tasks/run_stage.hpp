#pragma once
// One library entry point per stage: `dustagg bcca|compress|sphere|collide` parse their options
// into the request and call these, and so does a study's task (`dustagg study task --id`), so the
// two cannot drift apart. Each reads its inputs, runs, writes its outputs atomically and prints what
// the command prints (a progress line and timings on stderr, a summary line on stdout). Bad inputs
// throw InputError. The long stages poll `stop`: set, they write a checkpoint and return
// Interrupted, and the same request run again resumes from it.
#include <atomic>

#include "dustagg/engine/stepper.hpp"

#include "dustagg/tasks/requests.hpp"

namespace dustagg {

void run_bcca(const BccaRequest& req);
// `backend` steps the state (engine/stepper.hpp; empty: the CPU engine): the caller makes it from
// the request's device (backend/make_stepper.hpp stepper_factory), which this layer does not link.
RunStatus run_compress(const CompressRequest& req, const std::atomic<bool>& stop, const StepperFactory& backend = {});
RunStatus run_sphere(const SphereRequest& req, const std::atomic<bool>& stop, const StepperFactory& backend = {});
// Reads the bodies, refuses cells and a finished run (unless `force`), then run_collision.
RunStatus run_collide(const CollideRequest& req, const std::atomic<bool>& stop, const StepperFactory& backend = {});

// The entry point of the request's stage.
RunStatus run_stage(const StageRequest& req, const std::atomic<bool>& stop, const StepperFactory& backend = {});

}  // namespace dustagg
