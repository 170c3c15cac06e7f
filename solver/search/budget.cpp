#include "rdopt/solver/search/budget.hpp"

#include <cmath>
#include <stdexcept>

namespace rdopt::solver {

const char* to_string(Method method) { return method == Method::kHybrid ? "hybrid" : "blackbox"; }

std::optional<Method> method_from_string(std::string_view text) {
  if (text == "hybrid") return Method::kHybrid;
  if (text == "blackbox") return Method::kBlackBox;
  return std::nullopt;
}

Budget Budget::normalized() const {
  Budget b = *this;
  if (b.seconds && *b.seconds >= kUnlimitedSeconds) b.seconds.reset();  // also +infinity
  return b;
}

void Budget::validate() const {
  if (seconds && !(*seconds > 0)) throw std::invalid_argument("budget: seconds must be > 0");
  if (count < 0) throw std::invalid_argument("budget: count must not be negative");
  const Budget b = normalized();
  if (!b.seconds && b.count == 0) {
    throw std::invalid_argument("budget: a search needs a time or a work limit (a time of 1e9 s or more is none)");
  }
}

Budget default_budget(Method method) {
  return method == Method::kHybrid ? Budget{.seconds = 60.0} : Budget{.count = 70000};
}

Budget budget_or_default(Method method, const Budget& given) {
  return given.seconds || given.count != 0 ? given.normalized() : default_budget(method);
}

}  // namespace rdopt::solver
