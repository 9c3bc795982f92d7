#pragma once
// Bad input: the message names the file and the field, and the CLI turns it into a one-line
// error and a nonzero exit.
#include <stdexcept>
#include <string>

namespace dustagg {

class InputError : public std::runtime_error {
 public:
  InputError(const std::string& where, const std::string& what) : std::runtime_error(where + ": " + what) {}
};

}  // namespace dustagg
