// libFuzzer target: the result reader behind verify, show and export. Any
// input either parses (and is then verified against Target-ARM without
// crashing) or is refused with std::invalid_argument.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "rdopt/problems/problem.hpp"
#include "rdopt/solver/types/result.hpp"
#include "rdopt/solver/front/verify.hpp"
#include "rdopt/solver/front/front_file.hpp"

namespace {
const rdopt::problems::Problem& arm() {
  static const rdopt::problems::Problem p = rdopt::problems::load_problem(RDOPT_SOURCE_DIR "/problems/arm.yaml");
  return p;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const rdopt::solver::RunResult run =
        rdopt::solver::run_result_from_json(std::string_view(reinterpret_cast<const char*>(data), size), arm().catalog);
    (void)rdopt::solver::verify(run, arm());
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
