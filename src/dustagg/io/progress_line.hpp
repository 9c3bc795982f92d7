#pragma once
// The one progress line of the long commands (collide, compress, sphere, relax, bcca): a status
// line on stderr, rewritten in place on a terminal (at most once a second), a new line every 30 s
// otherwise (log files), and the duration format its ETAs use.
#include <chrono>
#include <string>

namespace dustagg {

class ProgressLine {
 public:
  explicit ProgressLine(std::string name);
  void update(const std::string& text, bool force = false);
  // Whether update would write now: a caller whose text is costly to make asks first.
  bool due() const;
  void finish();
  double elapsed_s() const;

 private:
  std::string name_;
  bool tty_;
  bool dirty_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

// hh:mm:ss, or NdHHhMMm beyond a day; "?" when not known.
std::string format_duration(double seconds);

}  // namespace dustagg
