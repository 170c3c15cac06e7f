#include "fixtures/paper_space.hpp"
#include "rdopt/solver/search/planning.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "fixtures/problems.hpp"
#include "rdopt/solver/search/known_structures.hpp"

namespace rdopt::solver {
namespace {
using namespace rdopt::testing;

// Polishing picks each front structure's most accurate point once, and only
// where it misses targets.
TEST(PlanPolish, OneJobPerStructureThatMissesTargetsAtItsMostAccuratePoint) {
  const problems::Problem& arm = testing::shipped_problem("arm");
  const std::vector<CanonicalStructure> ids = {
      rdopt::testing::paper_space().canonicalize(rdopt::testing::parse_structure("P F O F O F")),
      rdopt::testing::paper_space().canonicalize(rdopt::testing::parse_structure("P R F F O F"))};
  auto point = [](const char* modules, double length, double e_task, double e_design) {
    DesignResult r;
    r.design = rdopt::testing::make_design(modules, std::vector<double>(6, length));
    r.targets.resize(7);
    r.e_task = e_task;
    r.e_design = e_design;
    return r;
  };
  StructureArchive archive{{1e-6, 0.0}};
  archive.offer({0.0, 5.5}, {point("P F O F O F", 0.1, 0.0, 5.5), 0});  // reaches every target
  archive.offer({0.30, 4.50}, {point("P R F F O F", 0.12, 0.30, 4.50), 1});
  archive.offer({0.20, 4.60}, {point("P R F F O F", 0.1, 0.20, 4.60), 1});  // its most accurate
  std::set<std::size_t> polished;
  const StructureSolveOptions inner{.reweight_rounds = 5};
  const std::vector<StructureJob> jobs = plan_polish(archive, arm, ids, polished, 8, 1e-6, inner, 1);
  ASSERT_EQ(jobs.size(), 1u);
  EXPECT_EQ(jobs[0].canonical, ids[1].key());
  ASSERT_EQ(jobs[0].length_sums.size(), 1u);
  EXPECT_TRUE(std::isinf(jobs[0].length_sums[0]));
  ASSERT_EQ(jobs[0].warm.size(), 1u);
  EXPECT_EQ(jobs[0].warm[0].lengths, std::vector<double>(6, 0.1));  // the point at E_task 0.20, not 0.30
  EXPECT_EQ(jobs[0].options.reweight_rounds, 5);
  EXPECT_EQ(polished, (std::set<std::size_t>{0, 1}));
  EXPECT_TRUE(plan_polish(archive, arm, ids, polished, 8, 1e-6, inner, 1).empty());  // once each
  // The job survives the worker codec, unlimited length included.
  const StructureJob back = decode_structure_job(encode(jobs[0]));
  EXPECT_TRUE(std::isinf(back.length_sums.at(0)));
  EXPECT_EQ(back.options.reweight_rounds, 5);
}

// Gap filling: a narrow gap next to a structure whose own curve is unsampled
// further back gets a point halfway back; a length already tried halves the
// step (bisection).
TEST(PlanGapFills, StepsBackAlongTheLongerNeighboursUnsampledCurveAndBisects) {
  const problems::Problem& arm = testing::shipped_problem("arm");
  const std::vector<CanonicalStructure> ids = {
      rdopt::testing::paper_space().canonicalize(rdopt::testing::parse_structure("F P P S F F")),
      rdopt::testing::paper_space().canonicalize(rdopt::testing::parse_structure("P S F F F P"))};
  auto point = [](const char* modules, std::vector<double> L, double e_task) {
    DesignResult r;
    r.design = rdopt::testing::make_design(modules, L);
    r.targets.resize(7);
    r.e_task = e_task;
    r.e_design = 3.0 + model::total_length(r.design);
    return r;
  };
  const DesignResult a = point("F P P S F F", {0.0294, 0.1, 0.1, 0.2, 0.03, 0.03}, 0.6332);    // 0.4894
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

// Segment probes: the stretch between two of a structure's own points whose
// corner (the shorter's E_design, the longer's E_task) the front does not
// dominate is re-solved at its middle, for structures with no point on the
// front, largest claimed area first; tried middles, narrow stretches and
// dominated corners are not probed.
// Four structures' fronts: A makes the front, (E_task, E_design) (0.9, 4.0)
// and (0.1, 5.0) - its own corner (0.1, 4.0) is gap filling's; B and D lie
// behind it, but their corners (0.2, 4.1) and (0.15, 4.05) do not; C's corner
// (1.0, 4.5) is behind the front point (0.9, 4.0).
void add_four_structures(KnownStructures& known) {
  auto front_of = [](const char* modules, std::vector<std::pair<double, double>> task_and_length) {
    StructureFront f;
    f.structure = rdopt::testing::paper_space().canonicalize(rdopt::testing::parse_structure(modules));
    for (const auto& [task, length] : task_and_length) {
      DesignResult r;
      r.design = rdopt::testing::make_design(modules, std::vector<double>(6, length / 6));
      r.targets.resize(7);
      r.e_task = task;
      r.e_design = 3.0 + length;  // as for 3 joint variables
      f.points.push_back(r);
    }
    return f;
  };
  SearchResult out;
  known.add_structure("A", front_of("P R F F O F", {{0.9, 1.0}, {0.1, 2.0}}), 0, 0, out);
  known.add_structure("B", front_of("R R Y F F F", {{1.0, 1.1}, {0.2, 2.1}}), 0, 0, out);
  known.add_structure("D", front_of("P R Y F F F", {{0.95, 1.05}, {0.15, 2.05}}), 0, 0, out);
  known.add_structure("C", front_of("R P R F F F", {{1.5, 1.5}, {1.0, 2.5}}), 0, 0, out);
}

TEST(PlanSegmentProbes, ProbesTheStretchesBehindTheFrontWhoseCornerItDoesNotDominate) {
  const problems::Problem& arm = testing::shipped_problem("arm");
  KnownStructures known(arm.catalog, {1e-6, 0.0});
  add_four_structures(known);
  ASSERT_EQ(known.size(), 4u);
  ASSERT_EQ(known.archive().size(), 2u);

  // The areas, by hand (reference point (6, 8)): D's corner adds
  // (5.0 - 4.05) x (0.9 - 0.15) = 0.7125, B's (5.0 - 4.1) x (0.9 - 0.2) = 0.63.
  std::map<std::size_t, std::set<long long>> tried;
  const StructureSolveOptions inner{.reweight_rounds = 3};
  const std::vector<StructureJob> one = plan_segment_probes(known.archive(), arm, known, tried, 1, 1e-3, inner, 1);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].canonical, known[2].structure.key());
  ASSERT_EQ(one[0].length_sums.size(), 1u);
  EXPECT_NEAR(one[0].length_sums[0], 1.55, 1e-12);
  ASSERT_EQ(one[0].warm.size(), 1u);
  EXPECT_EQ(one[0].warm[0].lengths, std::vector<double>(6, 2.05 / 6));  // from the longer point
  EXPECT_EQ(one[0].options.reweight_rounds, 3);

  const std::vector<StructureJob> more = plan_segment_probes(known.archive(), arm, known, tried, 4, 1e-3, inner, 1);
  ASSERT_EQ(more.size(), 1u) << "D's middle is tried, A is on the front, C's corner is dominated";
  EXPECT_EQ(more[0].canonical, known[1].structure.key());
  EXPECT_NEAR(more[0].length_sums.at(0), 1.6, 1e-12);
  EXPECT_TRUE(plan_segment_probes(known.archive(), arm, known, tried, 4, 1e-3, inner, 1).empty());

  std::map<std::size_t, std::set<long long>> fresh;
  EXPECT_TRUE(plan_segment_probes(known.archive(), arm, known, fresh, 4, 1.01, inner, 1).empty()) << "too narrow";
  EXPECT_EQ(plan_segment_probes(known.archive(), arm, known, fresh, 4, 0.99, inner, 1).size(), 2u);
}

bool same_job(const StructureJob& a, const StructureJob& b) { return encode(a) == encode(b); }

// A densifying round is the three planners' jobs in order - gap fills, segment
// probes, polishes - the polishes apart; no probes when it asks for none.
TEST(PlanDensifyRound, IsTheGapFillsProbesAndPolishesInOrder) {
  const problems::Problem& arm = testing::shipped_problem("arm");
  KnownStructures known(arm.catalog, {1e-6, 0.0});
  add_four_structures(known);
  const StructureSolveOptions fill{.reweight_rounds = 2}, polish{.reweight_rounds = 6};
  const std::vector<CanonicalStructure> ids = known.structures();
  for (const std::size_t probes : {std::size_t{0}, std::size_t{4}}) {
    SCOPED_TRACE(probes);
    FillMemory by_hand, memory;
    std::vector<StructureJob> expected =
        plan_gap_fills(known.archive(), arm, ids, by_hand.tried, 3, fill, 7, known.own_length_costs());
    const std::vector<StructureJob> probed =
        probes ? plan_segment_probes(known.archive(), arm, known, by_hand.tried, probes, 1e-3, fill, 7)
               : std::vector<StructureJob>{};
    const std::vector<StructureJob> polished =
        plan_polish(known.archive(), arm, ids, by_hand.polished, 5, known.archive().tolerance()[0], polish, 7);
    expected.insert(expected.end(), probed.begin(), probed.end());
    expected.insert(expected.end(), polished.begin(), polished.end());
    const DensifyRound round = plan_densify_round(
        known, arm, memory, {.fill_jobs = 3, .probe_jobs = probes, .probe_min_width = 1e-3, .polish_jobs = 5}, fill,
        polish, 7);
    const std::vector<StructureJob> jobs = round.jobs();
    ASSERT_EQ(jobs.size(), expected.size());
    EXPECT_GT(polished.size(), 0u);
    EXPECT_EQ(probes > 0, !probed.empty());
    EXPECT_EQ(round.polishes.size(), polished.size());
    for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_TRUE(same_job(jobs[i], expected[i])) << i;
    EXPECT_EQ(memory.tried, by_hand.tried);
    EXPECT_EQ(memory.polished, by_hand.polished);
  }
}
}  // namespace
}  // namespace rdopt::solver
