// The designs a front is shown by, as the paper picks them.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "rdopt/solver/types/result.hpp"

namespace rdopt::solver {

/// The representative designs of a front, as the paper picks them: one per
/// family (DOF count, has a prismatic joint), the one with the best E_task,
/// among the designs inside the reference box. Indices into run.designs,
/// ordered by E_design descending (label (A) first).
std::vector<std::size_t> representatives(const RunResult& run);

/// "A", "B", ..., "Z", "AA", ...
std::string representative_label(std::size_t k);

}  // namespace rdopt::solver
