#include "dustagg/io/progress_line.hpp"

#include <fmt/core.h>
#include <unistd.h>

#include <cstdio>

namespace dustagg {

ProgressLine::ProgressLine(std::string name)
    : name_(std::move(name)), tty_(::isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()), last_(start_ - std::chrono::hours(1)) {}

double ProgressLine::elapsed_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

bool ProgressLine::due() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - last_).count() >= (tty_ ? 1.0 : 30.0);
}

void ProgressLine::update(const std::string& text, bool force) {
  if (!force && !due()) return;
  last_ = std::chrono::steady_clock::now();
  if (tty_) {
    fmt::print(stderr, "\r{}: {}\x1b[K", name_, text);
    dirty_ = true;
  } else {
    fmt::print(stderr, "{}: {}\n", name_, text);
  }
  std::fflush(stderr);
}

void ProgressLine::finish() {
  if (dirty_) fmt::print(stderr, "\n");
  dirty_ = false;
}

std::string format_duration(double s) {
  if (!(s >= 0) || s > 1e9) return "?";
  const long t = static_cast<long>(s + 0.5);
  if (t >= 86400) return fmt::format("{}d{:02}h{:02}m", t / 86400, t % 86400 / 3600, t % 3600 / 60);
  return fmt::format("{:02}:{:02}:{:02}", t / 3600, t % 3600 / 60, t % 60);
}

}  // namespace dustagg
