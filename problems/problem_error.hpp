// The error of a bad problem or catalog file.
#pragma once

#include <stdexcept>

namespace rdopt::problems {

/// A bad problem or catalog file. what() is "file:line: what is wrong".
class ProblemError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace rdopt::problems
