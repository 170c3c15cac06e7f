// The check every options struct's validate() makes: the first field out of
// its range throws std::invalid_argument("OWNER: what is wrong").
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace rdopt::solver {

class Require {
 public:
  /// `owner` names the struct in the message ("HybridOptions").
  explicit Require(std::string_view owner) : owner_(owner) {}

  /// Throws std::invalid_argument("OWNER: what") unless `ok`.
  void operator()(bool ok, std::string_view what) const {
    if (!ok) throw std::invalid_argument(std::string(owner_) + ": " + std::string(what));
  }

 private:
  std::string_view owner_;
};

}  // namespace rdopt::solver
