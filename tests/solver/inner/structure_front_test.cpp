#include "fixtures/paper_space.hpp"
#include "rdopt/solver/inner/structure_front.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "fixtures/designs.hpp"
#include "fixtures/problems.hpp"
#include "rdopt/model/kinematics.hpp"
#include "rdopt/solver/inner/evaluate.hpp"

namespace rdopt::solver {
namespace {
using namespace rdopt::testing;

using testing::KnownDesign;
using testing::reachable_problem;

TEST(StructureSolve, ReachesFkGeneratedTargetsWithAtMostTheGeneratingLength) {
  const std::vector<KnownDesign> catalog = {
      {"P F O F O F", {0.12, 0.05, 0.2, 0.1, 0.15, 0.05}, model::ChainAxis::kMinusZ},
      {"Y P S P F P", {0.1, 0.2, 0.2, 0.2, 0.05, 0.1}, model::ChainAxis::kPlusZ},
      {"O F F O F O", {0.2, 0.1, 0.1, 0.2, 0.1, 0.12}, model::ChainAxis::kMinusZ},
      {"R P Y O S F", {0.1, 0.2, 0.1, 0.2, 0.2, 0.05}, model::ChainAxis::kMinusZ},
  };
  for (const KnownDesign& c : catalog) {
    SCOPED_TRACE(c.modules);
    const model::Chain D = rdopt::testing::paper_chain(rdopt::testing::make_design(c.modules, c.lengths),
                                                       Eigen::Isometry3d::Identity(), c.axis);
    const problems::Problem p = reachable_problem(D, 5, 11);
    const StructureFront f =
        solve_structure(p, rdopt::testing::paper_space().canonicalize(D.types()), {}, {}, {.seed = 2});
    double best_length = 1e9;
    for (const DesignResult& r : f.points) {
      if (r.e_task < 1e-6) best_length = std::min(best_length, model::total_length(r.design));
    }
    EXPECT_LE(best_length, model::total_length(D.design()) + 1e-9);
    if (!f.reaches_all) {
      for (const DesignResult& r : f.points) std::printf("  %.6f %.4f\n", r.e_task, model::total_length(r.design));
    }
    EXPECT_TRUE(f.reaches_all);
    // Every reported point is its own design's true error.
    for (const DesignResult& r : f.points) {
      std::vector<Eigen::VectorXd> q;
      for (const auto& t : r.targets) q.push_back(t.q);
      EXPECT_NEAR(recompute(p, r.design, q).e_task, r.e_task, 1e-12);
    }
  }
}

TEST(StructureSolve, TheFrontIsMonotoneAndWithinTheStructuresLengthRange) {
  const problems::Problem& arm = testing::shipped_problem("arm");
  const StructureFront f =
      solve_structure(arm, rdopt::testing::paper_space().canonicalize(rdopt::testing::parse_structure("O S P F Y F")),
                      {}, {}, {.seed = 1});
  ASSERT_GE(f.points.size(), 6u);
  for (std::size_t i = 1; i < f.points.size(); ++i) {
    EXPECT_GT(f.points[i].e_design, f.points[i - 1].e_design);
    EXPECT_LT(f.points[i].e_task, f.points[i - 1].e_task);  // non-dominated among themselves
  }
  EXPECT_NEAR(model::total_length(f.points.front().design), 0.1 + 0.1 + 0.1 + 0.01 + 0.01 + 0.01, 1e-9);
  const StructureFront one = solve_structure_at_length(
      arm, rdopt::testing::paper_space().canonicalize(rdopt::testing::parse_structure("O S P F Y F")), 0.45);
  ASSERT_FALSE(one.points.empty());
  for (const auto& r : one.points) EXPECT_LE(model::total_length(r.design), 0.45 + 1e-12);
  // An active budget (Ipopt alone overshot this one by 4e-8): never above it.
  const StructureFront tight = solve_structure_at_length(
      arm, rdopt::testing::paper_space().canonicalize(rdopt::testing::parse_structure("F P S F F P")), 0.441);
  ASSERT_FALSE(tight.points.empty());
  for (const auto& r : tight.points) {
    EXPECT_LE(model::total_length(r.design), 0.441 + 1e-12);
    EXPECT_GT(model::total_length(r.design), 0.441 - 1e-6);  // the budget binds
  }
  // Below the shortest total length (0.1 + 0.1 + 0.1 + 3 x 0.01 = 0.33) there is no design: refused, as NaN is.
  const CanonicalStructure osp =
      rdopt::testing::paper_space().canonicalize(rdopt::testing::parse_structure("O S P F Y F"));
  EXPECT_THROW(solve_structure_at_length(arm, osp, 0.3299), std::invalid_argument);
  EXPECT_THROW(solve_structure_at_length(arm, osp, -1.0), std::invalid_argument);
  EXPECT_THROW(solve_structure_at_length(arm, osp, std::nan("")), std::invalid_argument);
  const StructureFront shortest = solve_structure_at_length(arm, osp, 0.33);
  ASSERT_EQ(shortest.points.size(), 1u);
  EXPECT_NEAR(model::total_length(shortest.points.front().design), 0.33, 1e-9);
}

// Past its deadline a structure still returns a complete design: its first
// initial state (lengths at 1.15x the farthest target, every module scaled
// alike) with one local IK solve per pose from q = 0, not the multi-start.
// The exact-reach solve is a local optimum: for ARM's F F O S P Y it ends at
// 0.4667 m, where a single-point solve at 0.4657 m reaches every target too.
// With reach_bisections the sweep ends no longer than the shortest length
// (on a 1e-4 m grid below the end without them) at which a single-point
// solve reaches every target.
TEST(StructureSolve, ReachBisectionsEndTheSweepAtTheShortestExactReach) {
  const problems::Problem& arm = rdopt::testing::shipped_problem("arm");
  const CanonicalStructure s =
      rdopt::testing::paper_space().canonicalize(rdopt::testing::parse_structure("F F O S P Y"));
  const double tol = StructureSolveOptions{}.ik.tolerance * static_cast<double>(arm.targets.size());  // the solve's
  const StructureFront plain = solve_structure(arm, s);
  const StructureFront bisected = solve_structure(arm, s, {.reach_bisections = 8});
  ASSERT_LT(plain.points.back().e_task, tol);
  ASSERT_LT(bisected.points.back().e_task, tol);
  const double end = s.length_cost(reduce_lengths(s, plain.points.back().design.lengths));
  double shortest = end;
  for (double L = end - 1e-4; L > end - 3e-3; L -= 1e-4) {
    if (solve_structure_at_length(arm, s, L).points.front().e_task < tol) shortest = L;
  }
  ASSERT_LT(shortest, end - 5e-4) << "the exact-reach end is the shortest already: the test tells nothing";
  EXPECT_LE(s.length_cost(reduce_lengths(s, bisected.points.back().design.lengths)), shortest + 1e-4);
}

TEST(StructureSolve, PastItsDeadlineEveryPoseGetsOneLocalSolve) {
  const problems::Problem& arm = testing::shipped_problem("arm");
  const CanonicalStructure s =
      rdopt::testing::paper_space().canonicalize(rdopt::testing::parse_structure("P R P R P P"));
  ASSERT_EQ(rdopt::testing::format_structure(s.types), "P R P R P P");
  ASSERT_EQ(s.reduced_bounds.size(), 6u);
  const StructureSolveOptions o;
  const StructureFront f =
      solve_structure(arm, s, o, {}, {.seed = 1, .time_budget = std::chrono::duration<double>(0.0)});
  EXPECT_TRUE(f.summary.timed_out);
  ASSERT_EQ(f.points.size(), 1u);

  double reach = 0, lo = 0, span = 0;
  for (const auto& t : arm.targets) reach = std::max(reach, (t.X_WT.translation() - arm.X_WB.translation()).norm());
  for (const auto& b : s.reduced_bounds) lo += b.lower, span += b.upper - b.lower;
  const double a = std::clamp((1.15 * reach - lo) / span, 0.0, 1.0);
  model::Design d{s.types, {}};
  for (const auto& b : s.reduced_bounds) d.lengths.push_back(b.lower + a * (b.upper - b.lower));
  const model::Chain chain = arm.make_chain(d);
  IkSolver one(chain, o.ik), multi(chain, o.ik);
  double single = 0, restarted = 0;
  std::vector<Eigen::VectorXd> found = {Eigen::VectorXd::Zero(chain.num_joints())};
  for (std::size_t t = 0; t < arm.targets.size(); ++t) {
    single += one.solve_local(arm.targets[t].X_WT, Eigen::VectorXd::Zero(chain.num_joints())).error;
    const IkResult r = multi.solve_pose(arm.targets[t].X_WT, found, t);
    restarted += r.error;
    found.push_back(r.q);
  }
  for (std::size_t m = 0; m < d.lengths.size(); ++m) {
    EXPECT_NEAR(f.points[0].design.lengths[m], d.lengths[m], 1e-12);
  }
  EXPECT_NEAR(f.points[0].e_task, single, 1e-9);
  EXPECT_LT(restarted, single - 1e-3);  // the multi-start would have found more: the test tells them apart
}

// FK targets of D plus one target D cannot reach: at D's lengths the sum of
// norms is the outlier's IK error alone (every other target is reached). Least
// squares spreads the outlier's pull over all targets; reweighting (IRLS) must
// get the unconstrained end to D's own design's value (within 1 %: the
// weights 1 / max(||e||, delta) smooth the norm below delta).
TEST(StructureSolve, ReweightingTheUnconstrainedEndApproachesTheSumOfNorms) {
  const model::Chain D(rdopt::testing::paper(),
                       rdopt::testing::make_design("P F O F O F", {0.12, 0.05, 0.2, 0.1, 0.15, 0.05}),
                       Eigen::Isometry3d::Identity(), model::ChainAxis::kMinusZ);
  problems::Problem p = reachable_problem(D, 5, 11);
  Eigen::Isometry3d outlier = p.targets[0].X_WT;
  outlier.translation() += Eigen::Vector3d(0.35, -0.2, 0.1);
  p.targets.push_back(pose_target("outlier", outlier));
  const double at_D = evaluate_design(p, D.design(), {.max_starts = 30}).e_task;
  const CanonicalStructure s = rdopt::testing::paper_space().canonicalize(D.types());
  auto top_end = [&](int rounds) {
    StructureSolveOptions o{
        .sweep_points = 2, .adaptive_points = 0, .reweight_rounds = 0, .top_reweight_rounds = rounds};
    double best = 1e9;
    for (const DesignResult& r : solve_structure(p, s, o, {}, {.seed = 2}).points) best = std::min(best, r.e_task);
    return best;
  };
  const double ls = top_end(0), irls = top_end(8);
  EXPECT_LE(irls, 1.01 * at_D) << "least squares " << ls << ", D's design " << at_D;
  EXPECT_LT(irls, ls - 0.01) << "reweighting changed nothing: least squares " << ls << ", D's design " << at_D;
}

// A module of length in [0.05, 0.4]: a hinge about y, then its length (or
// only the length: a plain link).
model::ModuleSpec hinge_or_link(const std::string& name, bool hinge, double length_cost) {
  using model::Step;
  model::ModuleSpec m;
  m.name = name;
  m.length = {0.05, 0.4};
  m.length_cost = length_cost;
  if (hinge)
    m.steps.push_back(Step{.kind = Step::Kind::kRevolute, .vector = Eigen::Vector3d::UnitY(), .range = {-3.0, 3.0}});
  m.steps.push_back(Step{.kind = Step::Kind::kTranslate, .fraction = 1.0});
  return m;
}

// A pose at distance r from the origin, turned by a about y.
Eigen::Isometry3d turned(double a, double r) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix();
  X.translation() = X.linear() * Eigen::Vector3d(0, 0, r);
  return X;
}

// A hinge H (about y at the root, then its length) and a plain link K: every
// target at distance 0.5 from the hinge is reached exactly when
// L_H + L_K = 0.5, and E_task = sum of (0.5 - L_H - L_K) below that. The true
// front is therefore (3 (0.5 - T), 1 + the cheapest split of total T), the
// split found here by brute force on a 0.1 mm grid; the solved points must lie
// on it, whatever the length costs (a sweep over the total length would miss
// it by up to 0.35 x |c_H - c_K|).
TEST(StructureSolve, LengthCostsPriceTheSweep) {
  for (const auto& [c_h, c_k] : std::vector<std::pair<double, double>>{{3.0, 1.0}, {0.5, 1.0}, {1.0, 0.0}}) {
    SCOPED_TRACE(::testing::Message() << "c_H " << c_h << ", c_K " << c_k);
    const auto catalog = std::make_shared<const model::Catalog>(
        std::vector<model::ModuleSpec>{hinge_or_link("H", true, c_h), hinge_or_link("K", false, c_k)}, "costs");
    problems::Problem p;
    p.catalog = catalog;
    p.types = catalog->types();
    p.num_modules = 2;
    for (double a : {0.3, -0.6, 1.0})
      p.targets.push_back(pose_target(std::to_string(p.targets.size() + 1), turned(a, 0.5)));
    const auto cheapest = [&](double T) {
      double best = 1e9;
      for (int k = 0; k <= 3500; ++k) {
        const double l_h = 0.05 + 1e-4 * k, l_k = T - l_h;
        if (l_k >= 0.05 - 1e-12 && l_k <= 0.4 + 1e-12) best = std::min(best, c_h * l_h + c_k * l_k);
      }
      return best;
    };
    const CanonicalStructure s = StructureSpace(catalog, catalog->types()).parse("H K");
    EXPECT_NEAR(s.min_design_cost(), 1.0 + 0.05 * (c_h + c_k), 1e-12);
    const StructureFront f = solve_structure(p, s, {}, {}, {.seed = 3});
    ASSERT_TRUE(f.reaches_all);
    for (const DesignResult& r : f.points) {
      const double T = model::total_length(r.design);
      EXPECT_NEAR(r.e_design, 1.0 + c_h * r.design.lengths[0] + c_k * r.design.lengths[1], 1e-12);
      EXPECT_NEAR(r.e_task, 3 * std::max(0.0, 0.5 - T), 1e-6) << "T " << T;
    }
    // Every point of the sweep is the cheapest split of its total, and the
    // reach end is found to 1e-4 (with fewer than six joint variables the
    // sweep approaches it; the unconstrained end's split is arbitrary).
    double reach_cost = 1e9;
    for (const DesignResult& r : f.points) {
      const double T = model::total_length(r.design);
      if (r.e_task > 1e-6) {
        EXPECT_LE(r.e_design, 1.0 + cheapest(T) + 1e-4) << "T " << T;
      }
      if (r.e_task <= 1e-4) reach_cost = std::min(reach_cost, r.e_design);
    }
    EXPECT_LE(reach_cost, 1.0 + cheapest(0.5) + 1e-4);
    // One point at a length-cost budget: never above it.
    const double budget = 0.5 * (s.min_length_cost() + cheapest(0.5));
    const StructureFront one = solve_structure_at_length(p, s, budget, {}, {}, {.seed = 3});
    ASSERT_FALSE(one.points.empty());
    for (const DesignResult& r : one.points) EXPECT_LE(r.e_design - 1.0, budget + 1e-12);
  }
}

// Two targets on the H K arm at distances 0.3 and 0.6: at total length T,
// E_task = sum_i w_i max(0, |T - r_i| - tol_i). A tenfold weight on the far one
// puts the best point at T = 0.6, E_task 0.3 (reweighting approaches it: 1e-3
// with delta = 1e-3); a tolerance of 0.2 on both makes E_task 0 for T in
// [0.4, 0.5], the cheapest such design at T = 0.4.
TEST(StructureSolve, TargetWeightsAndTolerancesShapeTheFront) {
  const auto catalog = std::make_shared<const model::Catalog>(
      std::vector<model::ModuleSpec>{hinge_or_link("H", true, 1.0), hinge_or_link("K", false, 1.0)}, "hinge");
  problems::Problem p;
  p.catalog = catalog;
  p.types = catalog->types();
  p.num_modules = 2;
  p.targets = {pose_target("near", turned(0.4, 0.3)), pose_target("far", turned(-0.7, 0.6))};
  const auto e_task = [&](double T) {
    double e = 0;
    for (const problems::Target& t : p.targets) e += t.counted(std::abs(T - t.X_WT.translation().norm()));
    return e;
  };
  const CanonicalStructure s = StructureSpace(catalog, catalog->types()).parse("H K");
  const StructureSolveOptions o{.top_reweight_rounds = 8};
  const SolveRun run{.seed = 1};
  p.targets[1].weight = 10.0;
  double best = 1e9;
  for (const DesignResult& r : solve_structure(p, s, o, {}, run).points) {
    EXPECT_NEAR(r.e_task, e_task(model::total_length(r.design)), 1e-6);
    best = std::min(best, r.e_task);
  }
  EXPECT_NEAR(best, 0.3, 1e-3);
  p.targets[1].weight = 1.0;
  for (auto& t : p.targets) t.tolerance = 0.2;
  double cheapest_zero = 1e9;
  for (const DesignResult& r : solve_structure(p, s, o, {}, run).points) {
    EXPECT_NEAR(r.e_task, e_task(model::total_length(r.design)), 1e-6);
    if (r.e_task == 0.0) cheapest_zero = std::min(cheapest_zero, r.e_design);
  }
  // With fewer than six joint variables the sweep's grid approaches that end
  // (here to 0.00625); nothing may beat it.
  EXPECT_GE(cheapest_zero, 1.4 - 1e-9);
  EXPECT_LE(cheapest_zero, 1.4 + 0.01);
}

}  // namespace
}  // namespace rdopt::solver

namespace rdopt::solver {
namespace {

// bench/large_targets.py's task: ARM's pose (rpy 0, -pi/2, 0) on an n x n x n
// grid over ARM's box, from the root at the origin along -z.
problems::Problem grid_problem(int n) {
  problems::Problem p = testing::shipped_problem("arm");
  p.name = "grid";
  p.X_WB = Eigen::Isometry3d::Identity();
  p.axis = model::ChainAxis::kMinusZ;
  p.targets.clear();
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      for (int k = 0; k < n; ++k) {
        Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
        X.translation() << 0.3 + 0.3 * i / (n - 1), -0.2 + 0.4 * j / (n - 1), -0.3 * k / (n - 1);
        X.linear() = Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
        p.targets.push_back(pose_target("", X));
      }
    }
  }
  return p;
}

// A front's E_task at length cost x, linear between its points (nullopt
// outside them).
std::optional<double> front_at(const StructureFront& f, const CanonicalStructure& s, double x) {
  for (std::size_t i = 0; i + 1 < f.points.size(); ++i) {
    const double x0 = s.length_cost(reduce_lengths(s, f.points[i].design.lengths));
    const double x1 = s.length_cost(reduce_lengths(s, f.points[i + 1].design.lengths));
    if (x0 <= x && x <= x1) {
      const double y0 = f.points[i].e_task, y1 = f.points[i + 1].e_task;
      return x1 == x0 ? y0 : y0 + (y1 - y0) * (x - x0) / (x1 - x0);
    }
  }
  return std::nullopt;
}

// The sparse least squares (Ceres, joints eliminated onto the lengths) and
// Ipopt's batched NLP solve the same sweep: on 27 targets their fronts agree
// point by point (bench/notebook/experiments.md measured 7e-7 relative at 27 and 125).
TEST(StructureSolve, TheSparsePathGivesIpoptsFront) {
  const problems::Problem p = grid_problem(3);
  const CanonicalStructure s = paper_space().canonicalize(paper()->parse("Y P S F F P"));
  const StructureFront ipopt = solve_structure(p, s, {.nlp = NlpPath::kIpopt}, {}, {.seed = 1});
  const StructureFront sparse = solve_structure(p, s, {.nlp = NlpPath::kSparse}, {}, {.seed = 1});
  ASSERT_EQ(sparse.points.size(), ipopt.points.size());
  int compared = 0;
  for (const auto& [a, b] : {std::pair{&sparse, &ipopt}, std::pair{&ipopt, &sparse}}) {
    for (const DesignResult& r : a->points) {
      const std::optional<double> other = front_at(*b, s, s.length_cost(reduce_lengths(s, r.design.lengths)));
      if (!other) continue;
      EXPECT_NEAR(r.e_task, *other, 1e-5 * *other);
      ++compared;
    }
  }
  EXPECT_GE(compared, static_cast<int>(ipopt.points.size()));
}

// The per-pose refinement runs in fixed chunks of targets and the sparse
// solves one per point, on any number of threads: the front is the same to
// the last bit (125 targets: two chunks).
TEST(StructureSolve, TheFrontDoesNotDependOnTheThreads) {
  const problems::Problem p = grid_problem(5);
  const CanonicalStructure s = paper_space().canonicalize(paper()->parse("Y P S F F P"));
  const StructureFront one = solve_structure(p, s, {.nlp = NlpPath::kSparse, .threads = 1}, {}, {.seed = 3});
  const StructureFront two = solve_structure(p, s, {.nlp = NlpPath::kSparse, .threads = 2}, {}, {.seed = 3});
  ASSERT_EQ(one.points.size(), two.points.size());
  for (std::size_t i = 0; i < one.points.size(); ++i) {
    EXPECT_EQ(one.points[i].e_task, two.points[i].e_task);
    EXPECT_EQ(one.points[i].design.lengths, two.points[i].design.lengths);
    for (std::size_t t = 0; t < p.targets.size(); ++t) {
      EXPECT_EQ(one.points[i].targets[t].q, two.points[i].targets[t].q);
    }
  }
}

}  // namespace
}  // namespace rdopt::solver
