// dustagg._core: the library's collision (collide/collision_run) called from Python in-process
// (and the study's statistics, stats_bindings.cpp),
// the same function `dustagg collide` calls, so the same inputs and seed give the same run.
// The run goes on a worker thread while this thread watches for Ctrl-C: an interrupt
// checkpoints the run (rerun the same call to resume) and raises KeyboardInterrupt.
#include <omp.h>
#include <pybind11/pybind11.h>

#include <atomic>
#include <chrono>
#include <exception>
#include <string>
#include <thread>

#include "dustagg/collide/collision_run.hpp"
#include "dustagg/engine/thread_budget.hpp"
#include "dustagg/io/aggregate_file.hpp"
#include "dustagg/io/input_error.hpp"
#include "dustagg/io/manifest.hpp"
#include "dustagg/tasks/console.hpp"
#include "dustagg/version.hpp"
#include "stats_bindings.hpp"

namespace py = pybind11;

namespace {

dustagg::CollisionInputs load_inputs(const std::string& a, const std::string& b) {
  dustagg::CollisionInputs in;
  in.path_a = a;
  in.path_b = b.empty() ? a : b;
  in.a = dustagg::read_aggregate_file(in.path_a);
  in.b = b.empty() ? in.a : dustagg::read_aggregate_file(in.path_b);
  for (const auto* f : {&in.a, &in.b})
    if (f->agg.box.periodic || f->agg.size() == 0)
      throw py::value_error((f == &in.a ? in.path_a : in.path_b) + ": a collision needs an open aggregate with monomers (cut a sphere first)");
  return in;
}

// Returns true when the run finished, false when it was interrupted (checkpoint written).
bool collide(const std::string& a, const std::string& b, const std::string& out, const dustagg::CollisionConfig& cfg,
             const std::string& command) {
  const dustagg::CollisionInputs in = load_inputs(a, b);
  // The summary records how the run was asked for, as the CLI records its command line.
  std::string cmd = command;
  char* argv[] = {cmd.data()};
  dustagg::set_command_line(1, argv);
  std::atomic<bool> stop{false}, done{false};
  dustagg::RunStatus status = dustagg::RunStatus::Finished;
  std::exception_ptr failure;
  std::thread worker([&] {
    try {
      status = dustagg::run_collision_on_console(cfg, in, out, stop);
    } catch (...) {
      failure = std::current_exception();
    }
    done = true;
  });
  bool interrupted = false;
  {
    py::gil_scoped_release release;
    while (!done) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      py::gil_scoped_acquire hold;
      if (!interrupted && PyErr_CheckSignals() != 0) {
        interrupted = true;
        stop = true;
      }
    }
  }
  worker.join();
  if (failure) std::rethrow_exception(failure);
  if (interrupted) throw py::error_already_set();
  return status == dustagg::RunStatus::Finished;
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "dustagg's C++ library in-process (the collision driver); see dustagg.core for the Python side";
  py::register_exception<dustagg::InputError>(m, "InputError", PyExc_ValueError);
  m.def("set_threads", [](int n) { dustagg::apply_thread_budget(n); }, py::arg("threads"), "OpenMP threads of later runs");
  m.attr("version") = std::string(dustagg::kVersion);
  m.attr("git_revision") = std::string(dustagg::kGitRevision);
  m.attr("COLLIDE_SNAPSHOTS") = dustagg::kCollideSnapshots;  // collide's default, which dustagg.core.collide keeps
  py::class_<dustagg::CollisionConfig>(m, "CollisionConfig", "the options of `dustagg collide` (collide/collision_run.hpp)")
      .def(py::init<>())
      .def_readwrite("v_imp_m_s", &dustagg::CollisionConfig::v_imp_m_s)
      .def_readwrite("seed", &dustagg::CollisionConfig::seed)
      .def_readwrite("dt", &dustagg::CollisionConfig::dt)
      .def_readwrite("end_coefficient", &dustagg::CollisionConfig::end_coefficient)
      .def_readwrite("footnote_factor", &dustagg::CollisionConfig::footnote_factor)
      .def_readwrite("impact_parameter_r1", &dustagg::CollisionConfig::impact_parameter_r1)
      .def_readwrite("gap_r1", &dustagg::CollisionConfig::gap_r1)
      .def_readwrite("radius_r1", &dustagg::CollisionConfig::radius_r1)
      .def_readwrite("sample_every", &dustagg::CollisionConfig::sample_every)
      .def_readwrite("snapshot_every", &dustagg::CollisionConfig::snapshot_every)
      .def_readwrite("snapshots", &dustagg::CollisionConfig::snapshots)
      .def_readwrite("checkpoint_every_s", &dustagg::CollisionConfig::checkpoint_every_s)
      .def_property(
          "early_end", [](const dustagg::CollisionConfig& c) { return std::string(dustagg::to_string(c.early_end)); },
          [](dustagg::CollisionConfig& c, const std::string& v) { c.early_end = dustagg::early_end_from_string(v); },
          "settled-outcome early ends: off, on or shadow (docs/collisions.md)")
      .def_readwrite("progress", &dustagg::CollisionConfig::progress);
  m.def("collide", &collide, py::arg("a"), py::arg("b"), py::arg("output"), py::arg("config"), py::arg("command"),
        "Runs (or resumes) one collision into the directory output; True when finished.");
  dustagg::bind_stats(m);
}
