#include "solver/hybrid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <set>

#include "model/kinematics.hpp"
#include "solver/joint_nlp.hpp"
#include "solver/structure_job.hpp"
#include "solver/verify.hpp"
#include "test_problems.hpp"

namespace rdopt::solver {
namespace {

// A problem whose targets are FK of design D at random joint values: D's
// structure reaches them all with D's total length (an upper bound on the
// shortest one).
problems::Problem catalog_problem(const model::Chain& D, int targets, std::uint64_t seed) {
  problems::Problem p;
  p.name = "catalog";
  p.X_WB = D.X_WB();
  p.axis = D.axis();
  p.num_modules = D.num_modules();
  Rng rng(seed);
  for (int t = 0; t < targets; ++t) {
    p.targets.push_back({std::to_string(t + 1), model::end_effector_pose(D, rng.uniform(D.q_lower(), D.q_upper()))});
  }
  return p;
}

struct CatalogDesign {
  const char* modules;
  std::vector<double> lengths;
  model::ChainAxis axis;
};

TEST(InnerSolve, ReachesFkGeneratedTargetsWithAtMostTheGeneratingLength) {
  const std::vector<CatalogDesign> catalog = {
      {"P F O F O F", {0.12, 0.05, 0.2, 0.1, 0.15, 0.05}, model::ChainAxis::kMinusZ},
      {"Y P S P F P", {0.1, 0.2, 0.2, 0.2, 0.05, 0.1}, model::ChainAxis::kPlusZ},
      {"O F F O F O", {0.2, 0.1, 0.1, 0.2, 0.1, 0.12}, model::ChainAxis::kMinusZ},
      {"R P Y O S F", {0.1, 0.2, 0.1, 0.2, 0.2, 0.05}, model::ChainAxis::kMinusZ},
  };
  for (const CatalogDesign& c : catalog) {
    SCOPED_TRACE(c.modules);
    const model::Chain D(model::make_design(c.modules, c.lengths), Eigen::Isometry3d::Identity(), c.axis);
    const problems::Problem p = catalog_problem(D, 5, 11);
    const StructureFront f = solve_structure(p, canonicalize(D.types()), {.seed = 2});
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

TEST(InnerSolve, TheFrontIsMonotoneAndWithinTheStructuresLengthRange) {
  const problems::Problem arm = problems::load_problem(std::string(RDOPT_SOURCE_DIR) + "/problems/arm.yaml");
  const StructureFront f = solve_structure(arm, canonicalize(model::parse_structure("O S P F Y F")), {.seed = 1});
  ASSERT_GE(f.points.size(), 6u);
  for (std::size_t i = 1; i < f.points.size(); ++i) {
    EXPECT_GT(f.points[i].e_design, f.points[i - 1].e_design);
    EXPECT_LT(f.points[i].e_task, f.points[i - 1].e_task);  // non-dominated among themselves
  }
  EXPECT_NEAR(model::total_length(f.points.front().design), 0.1 + 0.1 + 0.1 + 0.01 + 0.01 + 0.01, 1e-9);
  const StructureFront one = solve_structure_at_length(arm, canonicalize(model::parse_structure("O S P F Y F")), 0.45);
  ASSERT_FALSE(one.points.empty());
  for (const auto& r : one.points) EXPECT_LE(model::total_length(r.design), 0.45 + 1e-12);
  // An active budget (Ipopt alone overshot this one by 4e-8): never above it.
  const StructureFront tight = solve_structure_at_length(arm, canonicalize(model::parse_structure("F P S F F P")), 0.441);
  ASSERT_FALSE(tight.points.empty());
  for (const auto& r : tight.points) {
    EXPECT_LE(model::total_length(r.design), 0.441 + 1e-12);
    EXPECT_GT(model::total_length(r.design), 0.441 - 1e-6);  // the budget binds
  }
  // Below the shortest total length (0.1 + 0.1 + 0.1 + 3 x 0.01 = 0.33) there is no design: refused, as NaN is.
  const CanonicalStructure osp = canonicalize(model::parse_structure("O S P F Y F"));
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
TEST(InnerSolve, PastItsDeadlineEveryPoseGetsOneLocalSolve) {
  const problems::Problem arm = problems::load_problem(std::string(RDOPT_SOURCE_DIR) + "/problems/arm.yaml");
  const CanonicalStructure s = canonicalize(model::parse_structure("P R P R P P"));
  ASSERT_EQ(model::format_structure(s.types), "P R P R P P");
  ASSERT_EQ(s.reduced_bounds.size(), 6u);
  InnerOptions o{.seed = 1};
  o.time_budget = std::chrono::duration<double>(0.0);
  const StructureFront f = solve_structure(arm, s, o);
  EXPECT_TRUE(f.timed_out);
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
TEST(InnerSolve, ReweightingTheUnconstrainedEndApproachesTheSumOfNorms) {
  const model::Chain D(model::make_design("P F O F O F", {0.12, 0.05, 0.2, 0.1, 0.15, 0.05}),
                       Eigen::Isometry3d::Identity(), model::ChainAxis::kMinusZ);
  problems::Problem p = catalog_problem(D, 5, 11);
  Eigen::Isometry3d outlier = p.targets[0].X_WT;
  outlier.translation() += Eigen::Vector3d(0.35, -0.2, 0.1);
  p.targets.push_back({"outlier", outlier});
  const double at_D = evaluate_design(p, D.design(), {.max_starts = 30}).e_task;
  const CanonicalStructure s = canonicalize(D.types());
  auto top_end = [&](int rounds) {
    InnerOptions o{.sweep_points = 2, .refine_points = 0, .reweight_rounds = 0, .top_reweight_rounds = rounds, .seed = 2};
    double best = 1e9;
    for (const DesignResult& r : solve_structure(p, s, o).points) best = std::min(best, r.e_task);
    return best;
  };
  const double ls = top_end(0), irls = top_end(8);
  EXPECT_LE(irls, 1.01 * at_D) << "least squares " << ls << ", D's design " << at_D;
  EXPECT_LT(irls, ls - 0.01) << "reweighting changed nothing: least squares " << ls << ", D's design " << at_D;
}

// Polishing picks each front structure's most accurate point once, and only
// where it misses targets.
TEST(PlanPolish, OneJobPerStructureThatMissesTargetsAtItsMostAccuratePoint) {
  const problems::Problem arm = problems::load_problem(std::string(RDOPT_SOURCE_DIR) + "/problems/arm.yaml");
  const std::vector<CanonicalStructure> ids = {canonicalize(model::parse_structure("P F O F O F")),
                                               canonicalize(model::parse_structure("P R F F O F"))};
  auto point = [](const char* modules, double length, double e_task, double e_design) {
    DesignResult r;
    r.design = model::make_design(modules, std::vector<double>(6, length));
    r.targets.resize(7);
    r.e_task = e_task;
    r.e_design = e_design;
    return r;
  };
  StructureArchive archive{{1e-6, 0.0}};
  archive.offer({0.0, 5.5}, {point("P F O F O F", 0.1, 0.0, 5.5), 0});    // reaches every target
  archive.offer({0.30, 4.50}, {point("P R F F O F", 0.12, 0.30, 4.50), 1});
  archive.offer({0.20, 4.60}, {point("P R F F O F", 0.1, 0.20, 4.60), 1});  // its most accurate
  std::set<std::size_t> polished;
  const InnerOptions inner{.reweight_rounds = 5};
  const std::vector<StructureJob> jobs = plan_polish(archive, arm, ids, polished, 8, 1e-6, inner, 1);
  ASSERT_EQ(jobs.size(), 1u);
  EXPECT_EQ(jobs[0].canonical, ids[1].key());
  ASSERT_EQ(jobs[0].length_sums.size(), 1u);
  EXPECT_TRUE(std::isinf(jobs[0].length_sums[0]));
  ASSERT_EQ(jobs[0].warm.size(), 1u);
  EXPECT_EQ(jobs[0].warm[0].lengths, std::vector<double>(6, 0.1));  // the point at E_task 0.20, not 0.30
  EXPECT_EQ(jobs[0].inner.reweight_rounds, 5);
  EXPECT_EQ(polished, (std::set<std::size_t>{0, 1}));
  EXPECT_TRUE(plan_polish(archive, arm, ids, polished, 8, 1e-6, inner, 1).empty());  // once each
  // The job survives the worker codec, unlimited length included.
  const StructureJob back = decode_job(encode(jobs[0]));
  EXPECT_TRUE(std::isinf(back.length_sums.at(0)));
  EXPECT_EQ(back.inner.reweight_rounds, 5);
}

// Gap filling: a narrow gap next to a structure whose own curve is unsampled
// further back gets a point halfway back; a length already tried halves the
// step (bisection).
TEST(PlanGapFills, StepsBackAlongTheLongerNeighboursUnsampledCurveAndBisects) {
  const problems::Problem arm = problems::load_problem(std::string(RDOPT_SOURCE_DIR) + "/problems/arm.yaml");
  const std::vector<CanonicalStructure> ids = {canonicalize(model::parse_structure("F P P S F F")),
                                               canonicalize(model::parse_structure("P S F F F P"))};
  auto point = [](const char* modules, std::vector<double> L, double e_task) {
    DesignResult r;
    r.design = model::make_design(modules, L);
    r.targets.resize(7);
    r.e_task = e_task;
    r.e_design = 3.0 + model::total_length(r.design);
    return r;
  };
  const DesignResult a = point("F P P S F F", {0.0294, 0.1, 0.1, 0.2, 0.03, 0.03}, 0.6332);  // 0.4894
  const DesignResult b = point("P S F F F P", {0.1, 0.25955, 0.01, 0.01, 0.01, 0.1}, 0.5155);  // 0.48955
  StructureArchive archive{{1e-6, 0.0}};
  archive.offer({a.e_task, a.e_design}, {a, 0});
  archive.offer({b.e_task, b.e_design}, {b, 1});
  const double Lb = model::total_length(b.design);
  {
    std::map<std::size_t, std::set<long long>> tried;  // without own lengths: the gap is too narrow to step into
    for (const StructureJob& j : plan_gap_fills(archive, arm, ids, tried, 4, {}, 1)) {
      EXPECT_NE(j.canonical, ids[1].key()) << j.length_sums.at(0) << " " << Lb << " " << archive.entries().size();
    }
  }
  std::map<std::size_t, std::set<long long>> tried;
  const std::vector<std::vector<double>> own = {{0.4894}, {0.40, Lb}};
  auto job_for_b = [&]() -> std::optional<double> {
    for (const StructureJob& j : plan_gap_fills(archive, arm, ids, tried, 4, {}, 1, own)) {
      if (j.canonical == ids[1].key()) return j.length_sums.at(0);
    }
    return std::nullopt;
  };
  const auto first = job_for_b();
  ASSERT_TRUE(first.has_value());
  EXPECT_NEAR(*first, Lb - 0.5 * (Lb - 0.40), 1e-12);
  const auto second = job_for_b();  // the same gap again: half the step
  ASSERT_TRUE(second.has_value());
  EXPECT_NEAR(*second, Lb - 0.25 * (Lb - 0.40), 1e-12);
}

TEST(JointNlp, ABatchSolvesEachInstanceAsAloneWould) {
  const model::Chain D(model::make_design("P F O F O F", {0.12, 0.05, 0.2, 0.1, 0.15, 0.05}),
                       Eigen::Isometry3d::Identity(), model::ChainAxis::kMinusZ);
  const problems::Problem p = catalog_problem(D, 4, 5);
  const CanonicalStructure s = canonicalize(D.types());
  model::Design rd{s.reduced, {}};
  for (auto t : s.reduced) rd.lengths.push_back(model::length_bounds(t).lower);
  const model::Chain chain(rd, p.X_WB, p.axis);
  const auto targets = p.target_poses();
  const JointProblem jp{&chain, targets, s.reduced_bounds};
  // Start from D's lengths and the joint values near the truth: the NLP must reach zero.
  const TaskSolution ik = solve_task(D, targets, {.seed = 1});
  const std::vector<double> L = reduce_lengths(s, D.lengths());
  JointNlpOptions o;
  const JointSolution alone = solve_joint_nlp(jp, L, ik.q, o);
  EXPECT_LT(alone.objective, 1e-12);
  const std::vector<JointSolution> both =
      solve_joint_nlp_batch(jp, {JointStart{L, ik.q, o.length_budget, {}}, JointStart{L, ik.q, 0.5, {}}}, o);
  ASSERT_EQ(both.size(), 2u);
  double sum = 0;
  for (double l : both[1].lengths) sum += l;
  EXPECT_LE(sum, 0.5 + 1e-6);  // the budget holds
  for (std::size_t m = 0; m < L.size(); ++m) EXPECT_NEAR(both[0].lengths[m], alone.lengths[m], 1e-3);
}

// A large target set (300 FK targets, a batch of 4 instances: 6,024
// variables): each instance, started from the generating joint values with
// its lengths 1-4 % off, goes back to zero error. (From 5 % off the batch
// found a local minimum: ~8e-6 per instance, every target a little off.)
TEST(JointNlp, LargeTargetSetsConvergeInABatch) {
  const model::Chain D(model::make_design("P F O F O F", {0.12, 0.05, 0.2, 0.1, 0.15, 0.05}),
                       Eigen::Isometry3d::Identity(), model::ChainAxis::kMinusZ);
  Rng rng(7);
  std::vector<Eigen::VectorXd> q_true;
  std::vector<Eigen::Isometry3d> targets;
  for (int t = 0; t < 300; ++t) {
    q_true.push_back(rng.uniform(D.q_lower(), D.q_upper()));
    targets.push_back(model::end_effector_pose(D, q_true.back()));
  }
  const CanonicalStructure s = canonicalize(D.types());
  model::Design rd{s.reduced, {}};
  for (auto t : s.reduced) rd.lengths.push_back(model::length_bounds(t).lower);
  const model::Chain chain(rd, D.X_WB(), D.axis());
  const JointProblem jp{&chain, targets, s.reduced_bounds};
  const std::vector<double> L = reduce_lengths(s, D.lengths());
  std::vector<JointStart> starts;
  for (int k = 0; k < 4; ++k) {
    std::vector<double> Lk = L;
    for (std::size_t m = 0; m < Lk.size(); ++m) Lk[m] *= 1.0 + 0.01 * (k + 1) * ((m % 2 == 0) ? 1 : -1);
    starts.push_back(JointStart{Lk, q_true, std::numeric_limits<double>::infinity(), {}});
  }
  const std::vector<JointSolution> out = solve_joint_nlp_batch(jp, starts, JointNlpOptions{});
  ASSERT_EQ(out.size(), 4u);
  for (const JointSolution& sol : out) {
    // A batch reports no per-instance objective: FK at each solution must
    // reach every target (position and orientation).
    model::Design sd{s.reduced, sol.lengths};
    const model::Chain at(sd, D.X_WB(), D.axis());
    double worst = 0;
    for (std::size_t t = 0; t < targets.size(); ++t) {
      const Eigen::Isometry3d X = model::end_effector_pose(at, sol.q[t]);
      worst = std::max({worst, (X.translation() - targets[t].translation()).norm(),
                        Eigen::AngleAxisd(X.linear().transpose() * targets[t].linear()).angle()});
    }
    EXPECT_LT(worst, 1e-6) << to_string(sol.status) << " after " << sol.iterations << " iterations";
  }
}

// Screening under a deadline: a worker screens no structure once the deadline
// has passed and the reply holds the ones screened (none here); without one,
// every structure, each design FK-recomputed; the store key ignores the
// deadline.
TEST(ScreenJob, ADeadlineStopsScreeningAndIsNotPartOfTheKey) {
  const problems::Problem arm = problems::load_problem(std::string(RDOPT_SOURCE_DIR) + "/problems/arm.yaml");
  ScreenJob job;
  for (const char* m : {"P F O F O F", "F P S F F P", "R F P F Y F"}) {
    const CanonicalStructure c = canonicalize(model::parse_structure(m));
    job.canonical.push_back(c.key());
    job.lengths.push_back({std::vector<double>(6, 0.1), std::vector<double>(6, 0.15)});
  }
  const auto all = decode_screen(run_structure_job(arm, encode(job)), arm, job);
  ASSERT_EQ(all.size(), 3u);
  for (const auto& per_structure : all) {
    ASSERT_EQ(per_structure.size(), 2u);
    EXPECT_GT(per_structure[0].e_task, 0.0);
  }
  const std::string key = job_key(encode(job));
  job.deadline = std::chrono::steady_clock::now() - std::chrono::seconds(1);
  EXPECT_TRUE(decode_screen(run_structure_job(arm, encode(job)), arm, job).empty());
  EXPECT_EQ(job_key(encode(job)), key);
  job.deadline = std::chrono::steady_clock::now() + std::chrono::hours(1);
  const auto again = decode_screen(run_structure_job(arm, encode(job)), arm, job);
  ASSERT_EQ(again.size(), 3u);
  EXPECT_EQ(again[2][1].e_task, all[2][1].e_task);  // same seed, same IK
}

// A structure job that waited past the run's end gets no time: it stops at
// its first check, timed out, whatever its own budget.
TEST(StructureJob, ARunsDeadlineCapsTheJobsBudget) {
  const problems::Problem arm = problems::load_problem(std::string(RDOPT_SOURCE_DIR) + "/problems/arm.yaml");
  const CanonicalStructure c = canonicalize(model::parse_structure("O S P F Y F"));
  StructureJob job{c.key(), {}, {}, InnerOptions{.seed = 1}};
  job.inner.time_budget = std::chrono::duration<double>(100.0);
  const std::string key = job_key(encode(job));
  const StructureFront free = decode_front(run_structure_job(arm, encode(job)), arm, c);
  EXPECT_FALSE(free.timed_out);
  job.deadline = std::chrono::steady_clock::now() - std::chrono::seconds(1);
  EXPECT_EQ(job_key(encode(job)), key);
  const StructureFront late = decode_front(run_structure_job(arm, encode(job)), arm, c);
  EXPECT_TRUE(late.timed_out);
  EXPECT_LT(late.points.size(), free.points.size());
}

// Two modules: every canonical structure on a brute-force grid of lengths
// (with multi-start IK) gives a front the hybrid must match or beat.
TEST(Hybrid, MatchesExhaustiveEnumerationOnATwoModuleProblem) {
  const problems::Problem p = testing::two_module_problem();
  std::set<std::string> canonical;
  std::vector<Point2> brute;
  for (auto a : model::kAllModuleTypes) {
    for (auto b : model::kAllModuleTypes) {
      const CanonicalStructure s = canonicalize({a, b});
      if (!canonical.insert(s.key()).second) continue;
      const int steps = 10;
      for (int i = 0; i <= steps; ++i) {
        for (int j = 0; j <= steps; ++j) {
          const model::Interval ba = model::length_bounds(s.types[0]), bb = model::length_bounds(s.types[1]);
          const model::Design d{s.types, {ba.lower + (ba.upper - ba.lower) * i / steps * 0.6,
                                          bb.lower + (bb.upper - bb.lower) * j / steps * 0.6}};
          const DesignResult r = evaluate_design(p, d, {.max_starts = 20});
          brute.push_back({r.e_task, r.e_design});
        }
      }
    }
  }
  const double hv_brute = hypervolume(brute, p.reference_point);
  const SearchResult h = run_hybrid(p, {.max_structures = static_cast<long long>(canonical.size()), .workers = 2, .seed = 3});
  EXPECT_EQ(h.structures.size(), canonical.size());
  const double hv_hybrid = h.archive.hypervolume(p.reference_point);
  EXPECT_GE(hv_hybrid, hv_brute - 1e-3) << "hybrid " << hv_hybrid << " brute force " << hv_brute;
  // Every brute-force front point is matched within 0.01 in both objectives.
  ParetoArchive<int> bf;
  for (const Point2& q : brute) bf.offer(q, 0);
  for (const auto& e : bf.entries()) {
    bool matched = false;
    for (const Point2& f : h.archive.points()) matched = matched || (f[0] <= e.point[0] + 0.01 && f[1] <= e.point[1] + 0.01);
    EXPECT_TRUE(matched) << e.point[0] << ", " << e.point[1];
  }
  const VerifyReport rep = verify(h.to_run_result(p, "hybrid", 3), p);
  EXPECT_TRUE(rep.ok()) << (rep.ok() ? "" : rep.problems.front());
}

TEST(Hybrid, SameSeedSameFrontWithOneOrTwoWorkers) {
  const problems::Problem arm = problems::load_problem(std::string(RDOPT_SOURCE_DIR) + "/problems/arm.yaml");
  // 40 structures: past the first generation, so the pre-screen, the
  // screening of bred children, gap filling and polishing all take part.
  auto run = [&](int workers, std::uint64_t seed) {
    const SearchResult h = run_hybrid(arm, {.max_structures = 40, .workers = workers, .seed = seed});
    EXPECT_GT(h.screened, 2000);  // every canonical structure with 2..4 joints (2,418)
    EXPECT_GT(h.polished, 0);
    EXPECT_GT(h.gap_fills, 0);
    RunResult r = h.to_run_result(arm, "hybrid", seed);
    r.wall_time_s = 0;
    return to_json(r);
  };
  const std::string a = run(1, 4);
  EXPECT_EQ(a, run(2, 4));
  EXPECT_NE(a, run(2, 5));
}

TEST(ChooseScreened, HalfGoesToPreScreenedStructuresRoundTheDofLevelsTheRestToBredChildrenByEpsilon) {
  // Candidates 0-3 bred, 4-9 pre-screened (DOF 4, 4, 3, 2, 2, 4).
  const std::vector<double> eps = {0.05, 0.01, 0.30, 0.02, 0.00, 0.03, 0.20, 0.50, 0.40, 0.04};
  const std::vector<int> dof = {5, 6, 5, 5, 4, 4, 3, 2, 2, 4};
  auto chosen = [&](std::size_t count) {
    std::vector<std::size_t> c = choose_screened(eps, dof, 4, count);
    return std::set<std::size_t>(c.begin(), c.end());
  };
  // Count 6: the pool's 3 go one per DOF level (the best 2-DOF one, 8 at 0.40
  // beats 7 at 0.50, even though every bred child has a smaller epsilon), the
  // bred children's 3 by epsilon (1, 3, 0; not 2).
  EXPECT_EQ(chosen(6), (std::set<std::size_t>{4, 6, 8, 1, 3, 0}));
  // Count 8: the pool's 4 are its three level-bests and then the second best
  // at the lowest level (7 before 5: round the levels, not by epsilon).
  EXPECT_EQ(chosen(8), (std::set<std::size_t>{4, 6, 8, 7, 1, 3, 0, 2}));
  // Count 1: the share is at least one, and it is the pool's.
  EXPECT_EQ(chosen(1), (std::set<std::size_t>{8}));
  // Returned in epsilon order.
  const std::vector<std::size_t> order = choose_screened(eps, dof, 4, 6);
  EXPECT_EQ(order, (std::vector<std::size_t>{4, 1, 3, 0, 6, 8}));
  // With no pre-screened structures left the bred children get everything;
  // with too few bred children the pool fills in by epsilon.
  const std::vector<double> bred_only = {0.3, 0.1, 0.2};
  EXPECT_EQ(choose_screened(bred_only, {5, 5, 5}, 3, 2), (std::vector<std::size_t>{1, 2}));
  const std::vector<double> few_bred = {0.3, 0.1, 0.2, 0.0, 0.05};
  EXPECT_EQ(choose_screened(few_bred, {5, 3, 3, 3, 2}, 1, 4), (std::vector<std::size_t>{3, 4, 1, 0}));
}

TEST(MapSolution, CarriesLengthsAndJointsAcrossTypes) {
  using model::parse_structure;
  Eigen::VectorXd q(4);
  q << 0.5, 0.1, -0.2, 0.3;  // P: 0.5, S: 0.1, O: (-0.2, 0.3)
  const WarmStart w = map_solution(parse_structure("P S O F"), {0.2, 0.3, 0.2, 0.05}, {q}, parse_structure("O S P F"));
  ASSERT_EQ(w.q.size(), 1u);
  ASSERT_EQ(w.q[0].size(), 4);
  EXPECT_DOUBLE_EQ(w.q[0][0], 0.0);  // P -> O: the pitch goes to O's second axis
  EXPECT_DOUBLE_EQ(w.q[0][1], 0.5);
  EXPECT_DOUBLE_EQ(w.q[0][2], 0.1);  // S -> S
  EXPECT_DOUBLE_EQ(w.q[0][3], 0.3);  // O -> P: O's pitch
  EXPECT_EQ(w.lengths, (std::vector<double>{0.2, 0.3, 0.2, 0.05}));
}

}  // namespace
}  // namespace rdopt::solver
