// Seeded random numbers for every random component of rdopt. splitmix64
// (Steele, Lea, Flood 2014): tiny, fast, and the same stream with every
// compiler and standard library (std::uniform_real_distribution is not).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string_view>

#include "rdopt/model/hash.hpp"

namespace rdopt::solver {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  /// Uniform in [0, 1), 53 random bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Uniform in [0, n).
  std::uint64_t below(std::uint64_t n) { return n == 0 ? 0 : next() % n; }
  /// A point uniform in the box [lower, upper].
  Eigen::VectorXd uniform(const Eigen::VectorXd& lower, const Eigen::VectorXd& upper) {
    Eigen::VectorXd x(lower.size());
    for (Eigen::Index i = 0; i < x.size(); ++i) x[i] = uniform(lower[i], upper[i]);
    return x;
  }

 private:
  std::uint64_t state_;
};

/// Combines two integers into one well-mixed seed.
inline std::uint64_t mix_seed(std::uint64_t a, std::uint64_t b) {
  Rng r(a * 0x9E3779B97F4A7C15ULL + b);
  r.next();
  return r.next() ^ b;
}

/// A hash of a string that is the same with every compiler and standard
/// library (std::hash is not, so seeds derived from it would give other
/// fronts elsewhere): 64-bit FNV-1a (model/hash.hpp).
constexpr std::uint64_t stable_hash(std::string_view text) { return model::fnv1a(text); }

/// The tags that give each random component of a run its own stream:
/// mix_seed(run seed, tag), the tags spelling their names in ASCII.
namespace streams {
inline constexpr std::uint64_t kHybridBreeding = 0x485942;     ///< "HYB": the hybrid's genetic operators
inline constexpr std::uint64_t kScreening = 0x5343;            ///< "SC" + generation: the screening's IK
inline constexpr std::uint64_t kBlackBoxSampler = 0x4e534741;  ///< "NSGA": the black box's NSGA-II
inline constexpr std::uint64_t kBlackBoxIk = 0x494b;           ///< "IK": the black box's per-pose IK
inline constexpr std::uint64_t kPolish = 0x504f4c;             ///< "POL" + structure: a polish solve
inline constexpr std::uint64_t kProbe = 0x50524f;              ///< "PRO" + structure: a segment probe
inline constexpr std::uint64_t kBranches = 0x4252414e4348;     ///< "BRANCH": IK branches of a pose
}  // namespace streams

}  // namespace rdopt::solver
