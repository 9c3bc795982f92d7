#include "dustagg/tasks/run_stage.hpp"

namespace dustagg {

RunStatus run_stage(const StageRequest& req, const std::atomic<bool>& stop) {
  struct Run {
    const std::atomic<bool>& stop;
    RunStatus operator()(const BccaRequest& r) const { run_bcca(r); return RunStatus::Finished; }
    RunStatus operator()(const CompressRequest& r) const { return run_compress(r, stop); }
    RunStatus operator()(const SphereRequest& r) const { return run_sphere(r, stop); }
    RunStatus operator()(const CollideRequest& r) const { return run_collide(r, stop); }
  };
  return std::visit(Run{stop}, req);
}

}  // namespace dustagg
