// libFuzzer target: the problem loader. Any input either parses or is refused
// with a ProblemError ("file:line: what is wrong"); anything else is a bug.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "rdopt/problems/problem.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const rdopt::problems::Problem p =
        rdopt::problems::parse_problem(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.yaml");
    (void)p.target_poses();
  } catch (const rdopt::problems::ProblemError&) {
  }
  return 0;
}
