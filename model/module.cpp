#include "model/module.hpp"

#include <numbers>
#include <stdexcept>

namespace rdopt::model {

namespace {
constexpr double kPi = std::numbers::pi;
}

char letter(ModuleType type) {
  switch (type) {
    case ModuleType::kRoll: return 'R';
    case ModuleType::kPitch: return 'P';
    case ModuleType::kYaw: return 'Y';
    case ModuleType::kTwoAxis: return 'O';
    case ModuleType::kSlide: return 'S';
    case ModuleType::kFixed: return 'F';
  }
  throw std::logic_error("letter: invalid ModuleType");
}

std::optional<ModuleType> module_type_from_letter(char c) {
  switch (c) {
    case 'R': return ModuleType::kRoll;
    case 'P': return ModuleType::kPitch;
    case 'Y': return ModuleType::kYaw;
    case 'O': return ModuleType::kTwoAxis;
    case 'S': return ModuleType::kSlide;
    case 'F': return ModuleType::kFixed;
    default: return std::nullopt;
  }
}

std::string_view name(ModuleType type) {
  switch (type) {
    case ModuleType::kRoll: return "roll";
    case ModuleType::kPitch: return "pitch";
    case ModuleType::kYaw: return "yaw";
    case ModuleType::kTwoAxis: return "two-axis";
    case ModuleType::kSlide: return "prismatic";
    case ModuleType::kFixed: return "fixed";
  }
  throw std::logic_error("name: invalid ModuleType");
}

int dof(ModuleType type) {
  switch (type) {
    case ModuleType::kTwoAxis: return 2;
    case ModuleType::kFixed: return 0;
    default: return 1;
  }
}

Interval length_bounds(ModuleType type) {
  switch (type) {
    case ModuleType::kYaw:
    case ModuleType::kFixed: return {0.01, 0.5};
    default: return {0.1, 0.5};
  }
}

Interval joint_bounds(ModuleType type, double length) {
  switch (type) {
    case ModuleType::kRoll:
    case ModuleType::kPitch:
    case ModuleType::kTwoAxis: return {-0.75 * kPi, 0.75 * kPi};
    case ModuleType::kYaw: return {-2.0 * kPi, 2.0 * kPi};
    case ModuleType::kSlide: return {0.0, length};
    case ModuleType::kFixed: return {0.0, 0.0};
  }
  throw std::logic_error("joint_bounds: invalid ModuleType");
}

bool is_revolute(ModuleType type) {
  return type != ModuleType::kSlide && type != ModuleType::kFixed;
}

}  // namespace rdopt::model
