#pragma once
// The system python3 running one of python/'s scripts or the dustagg package (report, render).
#include <string>
#include <vector>

namespace dustagg::cli {

// python/ of the source tree ($DUSTAGG_PYTHON_DIR overrides): report.py and the dustagg package.
std::string python_dir();

// Runs /usr/bin/python3 ARGS (no shell) with python_dir() first on PYTHONPATH and this program
// as $DUSTAGG_BIN; returns its exit status. Throws InputError when python3 is missing.
int run_python(const std::vector<std::string>& args);

}  // namespace dustagg::cli
