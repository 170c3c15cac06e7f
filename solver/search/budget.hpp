// The search methods and how long they run. A budget in work (trials,
// structures) gives the same front on any machine; a wall-clock budget gives
// what the machine gets done in that time.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace rdopt::solver {

enum class Method {
  kHybrid,    ///< genetic search over structures, each solved by the joint NLP
  kBlackBox,  ///< the paper's NSGA-II over types and lengths, designs by per-pose IK
};
const char* to_string(Method method);
/// "hybrid" or "blackbox"; nullopt for anything else.
std::optional<Method> method_from_string(std::string_view text);

/// Wall-clock budgets of this many seconds or more (infinity included) mean
/// no time limit: ~31.7 years, far inside the clock's range.
inline constexpr double kUnlimitedSeconds = 1e9;

struct Budget {
  /// Wall-clock seconds (nullopt, or kUnlimitedSeconds and more: no time limit).
  std::optional<double> seconds = std::nullopt;
  /// Structures solved (hybrid) or trials (black box); 0: no such limit.
  long long count = 0;

  /// The same budget with a time of kUnlimitedSeconds or more as none.
  Budget normalized() const;
  /// A search with neither limit would not end: throws std::invalid_argument
  /// for that, for seconds that are not > 0 (NaN included) and for a negative
  /// count. A time of kUnlimitedSeconds or more is no limit.
  void validate() const;
};

/// The budget of a search given none: the hybrid 60 s, the black box 70,000
/// trials (the paper's). The command line and the Python module take it from here.
Budget default_budget(Method method);
/// `given`, normalized, if it sets anything (a bad value is then refused by
/// validate: `--time inf` alone is no limit at all), else default_budget(method).
Budget budget_or_default(Method method, const Budget& given);

}  // namespace rdopt::solver
