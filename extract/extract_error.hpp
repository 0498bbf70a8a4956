#pragma once
// The one exception type of extract/: its message is written for the user (it names the file, the option
// and the valid choices) and the executables print it and exit non-zero.
#include <stdexcept>
#include <string>

namespace sedsph::extract {

class ExtractError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace sedsph::extract
