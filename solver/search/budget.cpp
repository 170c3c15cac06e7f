#include "solver/search/budget.hpp"

#include <cmath>
#include <stdexcept>

namespace rdopt::solver {

const char* to_string(Method method) { return method == Method::kHybrid ? "hybrid" : "blackbox"; }

std::optional<Method> method_from_string(std::string_view text) {
  if (text == "hybrid") return Method::kHybrid;
  if (text == "blackbox") return Method::kBlackBox;
  return std::nullopt;
}

void Budget::validate() const {
  if (seconds && !(*seconds > 0)) throw std::invalid_argument("budget: seconds must be > 0");
  if (count < 0) throw std::invalid_argument("budget: count must not be negative");
  if (!seconds && count == 0) throw std::invalid_argument("budget: a search needs a time or a work limit");
}

Budget default_budget(Method method) {
  return method == Method::kHybrid ? Budget{.seconds = 60.0} : Budget{.count = 70000};
}

Budget budget_or_default(Method method, const Budget& given) {
  return given.seconds || given.count != 0 ? given : default_budget(method);
}

}  // namespace rdopt::solver
