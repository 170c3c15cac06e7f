// The pre-screen of one DOF level, by itself: every canonical structure of
// that many joint variables screened at the pre-screen's three uniform
// length scales (0.8, 1.15, 1.5 times the task's reach), with variants of the
// screen, one CSV line per structure: key, then per scale the screen point's
// E_task and E_design. bench/screen_ranks.py ranks the lines against a
// reference front (docs/hybrid.md, "Why fk-stand5 still misses at 10 s").
//
//   screen_probe PROBLEM DOF [--starts N] [--random-starts] [--lean]
//                [--adapt ITERATIONS [--unconstrained]]
//
//   --starts N        IK starts per pose (the pre-screen's: 2)
//   --random-starts   q = 0 and random starts, not the earlier targets' solutions
//   --lean            joint modules at their shortest, the fixed ones take the rest
//   --adapt K         then K sparse least-squares iterations on lengths and
//                     joints at the screen point's length cost (or unconstrained)
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "rdopt/problems/problem.hpp"
#include "rdopt/solver/structure/structure_space.hpp"
#include "rdopt/solver/inner/ik.hpp"
#include "rdopt/solver/inner/structure_front.hpp"
#include "rdopt/solver/inner/evaluate.hpp"

using namespace rdopt;

namespace {

struct ProbeOptions {
  int starts = 2;
  bool random_starts = false;
  bool lean = false;
  int adapt = 0;
  bool unconstrained = false;
};

std::vector<double> screen_lengths(const problems::Problem& p, const solver::StructureSpace& space,
                                   const solver::CanonicalStructure& s, double scale, bool lean) {
  std::vector<model::Interval> b = space.length_bounds_of(s.types);
  if (lean) {
    for (std::size_t m = 0; m < b.size(); ++m) {
      if ((*p.catalog)[s.types[m]].dof() > 0) b[m].upper = b[m].lower;
    }
  }
  return solver::lengths_scaled_to(b, p.reach(), scale);
}

// The screen point at lengths L: its joint vectors and E_task.
solver::TaskSolution screen(const problems::Problem& p, const model::Design& d, const ProbeOptions& o) {
  solver::IkOptions ik;
  ik.max_starts = o.starts;
  if (!o.random_starts) return solver::solve_task(p.make_chain(d), p.target_poses(), ik);
  solver::IkSolver ik_solver(p.make_chain(d), ik);
  solver::TaskSolution out;
  const auto targets = p.target_poses();
  for (std::size_t t = 0; t < targets.size(); ++t) {
    const solver::IkResult r = ik_solver.solve_pose(targets[t], {}, t);
    out.q.push_back(r.q);
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(
        stderr,
        "usage: screen_probe PROBLEM DOF [--starts N] [--random-starts] [--lean] [--adapt K [--unconstrained]]\n");
    return 2;
  }
  ProbeOptions o;
  for (int i = 3; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--starts") && i + 1 < argc)
      o.starts = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--random-starts"))
      o.random_starts = true;
    else if (!std::strcmp(argv[i], "--lean"))
      o.lean = true;
    else if (!std::strcmp(argv[i], "--adapt") && i + 1 < argc)
      o.adapt = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--unconstrained"))
      o.unconstrained = true;
    else {
      std::fprintf(stderr, "screen_probe: unknown argument %s\n", argv[i]);
      return 2;
    }
  }
  const problems::Problem p = problems::load_problem(argv[1]);
  const int dof = std::atoi(argv[2]);
  const solver::StructureSpace space(p.catalog, p.types);
  const auto t0 = std::chrono::steady_clock::now();
  int n = 0;
  for (const solver::CanonicalStructure& s : space.canonical_structures(p.num_modules, dof)) {
    if (s.dof() != dof) continue;
    std::printf("%s", s.key().c_str());
    for (double scale : {0.8, 1.15, 1.5}) {
      const model::Design d{s.types, screen_lengths(p, space, s, scale, o.lean)};
      const solver::TaskSolution ts = screen(p, d, o);
      solver::DesignResult best = solver::recompute(p, d, ts.q);
      if (o.adapt > 0) {
        solver::StructureSolveOptions so;
        so.nlp = solver::NlpPath::kSparse;
        so.nlp_max_iterations = o.adapt;
        so.reweight_rounds = 0;
        so.ik.max_starts = o.starts;
        const double cost = o.unconstrained ? 1e9 : s.length_cost(solver::reduce_lengths(s, d.lengths));
        for (const auto& r : solver::solve_structure_at_lengths(p, s, {cost}, {{d.lengths, ts.q}}, so).points) {
          if (r.e_task < best.e_task) best = r;
        }
      }
      std::printf(",%.9g,%.9g", best.e_task, best.e_design);
    }
    std::printf("\n");
    ++n;
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::fprintf(stderr, "%d structures of %d joint variables, %.3f ms each (three screen points)\n", n, dof,
               1e3 * s / n);
}
