// The six joint modules of Kawaharazuka et al. (IROS 2024), as fixed by SPEC.md.
//
// Every module has a length L (its total length in the initial pose) and a
// transform from its proximal to its distal frame; T(d) is a translation by
// s*d along the current local z, s = +1 or -1 from the chain axis.
//
//   R roll      T(L/2) Rx(q) T(L/2)          q in [-3pi/4, 3pi/4], L in [0.1, 0.5]
//   P pitch     T(L/2) Ry(q) T(L/2)          q in [-3pi/4, 3pi/4], L in [0.1, 0.5]
//   Y yaw       T(L/2) Rz(q) T(L/2)          q in [-2pi, 2pi],     L in [0.01, 0.5]
//   O two-axis  T(L/2) Rx(q1) Ry(q2) T(L/2)  both [-3pi/4, 3pi/4], L in [0.1, 0.5]
//   S prismatic T(L + q)                     q in [0, L],          L in [0.1, 0.5]
//   F fixed     T(L)                         no joint,             L in [0.01, 0.5]
#pragma once

#include <array>
#include <optional>
#include <string_view>

namespace rdopt::model {

enum class ModuleType { kRoll, kPitch, kYaw, kTwoAxis, kSlide, kFixed };

inline constexpr std::array<ModuleType, 6> kAllModuleTypes = {
    ModuleType::kRoll,    ModuleType::kPitch, ModuleType::kYaw,
    ModuleType::kTwoAxis, ModuleType::kSlide, ModuleType::kFixed};

/// Closed interval [lower, upper].
struct Interval {
  double lower;
  double upper;
  constexpr bool contains(double x) const { return x >= lower && x <= upper; }
};

/// The letter of a module type: one of R P Y O S F.
char letter(ModuleType type);
/// The module type of a letter (upper case only); empty if it is none of R P Y O S F.
std::optional<ModuleType> module_type_from_letter(char c);
/// A human name ("roll", "pitch", ...).
std::string_view name(ModuleType type);

/// Number of joint variables of the module (O: 2, F: 0, others 1).
int dof(ModuleType type);
/// Admissible length L of the module, metres.
Interval length_bounds(ModuleType type);
/// Range of a revolute joint variable, radians (R, P, Y, O). For S the range is
/// [0, L] and depends on the length: use joint_bounds(type, L).
Interval joint_bounds(ModuleType type, double length);
/// True for the joint types whose variable is an angle (R, P, Y, O).
bool is_revolute(ModuleType type);

}  // namespace rdopt::model
