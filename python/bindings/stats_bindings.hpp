#pragma once
// dustagg._core's statistics (stats_bindings.cpp), added to the module by core_module.cpp.
#include <pybind11/pybind11.h>

namespace dustagg {
void bind_stats(pybind11::module_& m);
}
