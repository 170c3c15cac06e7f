// Internal to the joint NLP (joint_nlp.hpp): Ipopt's view of it, a TNLP over
// B independent blocks [L; q_1; ...; q_T]. Ipopt's headers stay in the .cpp.
#pragma once

#include <vector>

#include "rdopt/model/chain.hpp"
#include "rdopt/solver/inner/joint_nlp.hpp"

namespace Ipopt {
class IpoptApplication;
}

namespace rdopt::solver {

/// The box of joint j in the NLP: revolute types as the module's, S in
/// [0, L_max] (with the coupling constraint q <= L).
model::Interval joint_box(const model::Chain& chain, const std::vector<model::Interval>& length_bounds, int j);
/// Joint j's limits when its module has `length` (a range proportional to L: at that L).
model::Interval joint_limits_at(const model::Chain& chain, const std::vector<model::Interval>& length_bounds, int j,
                                double length);

/// Solves the (feasible) starts with the options the application holds.
std::vector<JointSolution> optimize_joint_tnlp(Ipopt::IpoptApplication& app, const JointProblem& problem,
                                               const std::vector<JointStart>& feasible_starts,
                                               const JointNlpOptions& options);

}  // namespace rdopt::solver
