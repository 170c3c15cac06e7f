// A module catalog: the module types a problem's designs are built from
// (data: problems/modules/paper.yaml is the paper's six). Immutable once built;
// chains and problems share it.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rdopt/model/module.hpp"

namespace rdopt::model {

/// A module type: an index into a Catalog.
enum class ModuleType : std::uint8_t {};
constexpr int index(ModuleType t) { return static_cast<int>(t); }

/// Module types root to tip.
using Structure = std::vector<ModuleType>;

class Catalog {
 public:
  /// The largest catalog (ModuleType is a byte).
  static constexpr int kMaxModules = 256;

  /// Validates every module (ModuleSpec::validate) and that names are unique;
  /// throws std::invalid_argument. `source` names the catalog in messages.
  Catalog(std::vector<ModuleSpec> modules, std::string source);

  int size() const { return static_cast<int>(modules_.size()); }
  const ModuleSpec& operator[](ModuleType t) const { return modules_.at(static_cast<std::size_t>(index(t))); }
  const std::vector<ModuleSpec>& modules() const { return modules_; }
  const std::string& source() const { return source_; }
  /// Every type, in catalog order.
  Structure types() const;
  std::optional<ModuleType> find(std::string_view name) const;
  /// "R P Y O S F".
  std::string names() const;
  /// True if every name is one character (structures may then run together: "PFOFOF").
  bool single_letter_names() const { return single_letters_; }

  /// Parses "P F O F O F" (names separated by blanks or commas; one-letter
  /// names may run together). Throws std::invalid_argument naming the offender.
  Structure parse(std::string_view text) const;
  /// "P F O F O F".
  std::string format(const Structure& types) const;

  int dof(ModuleType t) const { return (*this)[t].dof(); }
  /// Joint variables of a structure.
  int joint_count(const Structure& types) const;
  /// Sum of joint costs (the paper's: the joint count).
  double joint_cost(const Structure& types) const;

 private:
  std::vector<ModuleSpec> modules_;
  std::string source_;
  bool single_letters_ = true;
};

using CatalogPtr = std::shared_ptr<const Catalog>;

}  // namespace rdopt::model
