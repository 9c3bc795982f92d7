#include "dustagg/cli/python_run.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include "dustagg/io/input_error.hpp"
#include "dustagg/study/runner.hpp"

namespace dustagg::cli {

namespace {
const char* const kPython = "/usr/bin/python3";
}

std::string python_dir() {
  if (const char* p = std::getenv("DUSTAGG_PYTHON_DIR")) return p;
  return DUSTAGG_PYTHON_DIR;
}

int run_python(const std::vector<std::string>& args) {
  // Debian's python3 with its python3-* packages: a user's virtualenv python may lack them.
  if (!std::filesystem::exists(kPython))
    throw InputError(kPython, "not found: install python3-matplotlib (apt-get install python3-matplotlib)");
  std::string path = python_dir();
  if (const char* old = std::getenv("PYTHONPATH"); old && *old) path += std::string(":") + old;
  const std::string self = self_executable();
  const pid_t pid = fork();
  if (pid < 0) throw InputError("python3", "cannot start a process");
  if (pid == 0) {
    setenv("PYTHONPATH", path.c_str(), 1);
    setenv("DUSTAGG_BIN", self.c_str(), 1);
    setenv("MPLBACKEND", "Agg", 1);
    std::vector<char*> argv{const_cast<char*>(kPython)};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(kPython, argv.data());
    _exit(127);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
}

}  // namespace dustagg::cli
