#include "dustagg/tasks/run_stage.hpp"

namespace dustagg {

RunStatus run_stage(const StageRequest& req, const std::atomic<bool>& stop, const StepperFactory& backend) {
  struct Run {
    const std::atomic<bool>& stop;
    const StepperFactory& backend;
    RunStatus operator()(const BccaRequest& r) const { run_bcca(r); return RunStatus::Finished; }
    RunStatus operator()(const CompressRequest& r) const { return run_compress(r, stop, backend); }
    RunStatus operator()(const SphereRequest& r) const { return run_sphere(r, stop, backend); }
    RunStatus operator()(const CollideRequest& r) const { return run_collide(r, stop, backend); }
  };
  return std::visit(Run{stop, backend}, req);
}

}  // namespace dustagg
