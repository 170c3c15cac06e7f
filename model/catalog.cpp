#include "rdopt/model/catalog.hpp"

#include <cctype>
#include <sstream>
#include <stdexcept>

namespace rdopt::model {

namespace {

std::string quote(std::string_view token) {
  std::ostringstream os;
  if (token.size() == 1 && std::isprint(static_cast<unsigned char>(token[0])) == 0) {
    os << "byte 0x" << std::hex << static_cast<int>(static_cast<unsigned char>(token[0]));
  } else {
    os << "'" << token << "'";
  }
  return os.str();
}

bool is_separator(char c) { return c == ' ' || c == ',' || c == '\t'; }

}  // namespace

Catalog::Catalog(std::vector<ModuleSpec> modules, std::string source)
    : modules_(std::move(modules)), source_(std::move(source)) {
  if (modules_.empty()) throw std::invalid_argument("a catalog needs at least one module");
  if (size() > kMaxModules) throw std::invalid_argument("a catalog holds at most 256 modules");
  for (std::size_t i = 0; i < modules_.size(); ++i) {
    modules_[i].validate();
    for (std::size_t k = 0; k < i; ++k) {
      if (modules_[k].name == modules_[i].name) {
        throw std::invalid_argument("module '" + modules_[i].name + "' is defined twice");
      }
    }
    if (modules_[i].name.size() != 1) single_letters_ = false;
  }
}

Structure Catalog::types() const {
  Structure out;
  for (int i = 0; i < size(); ++i) out.push_back(static_cast<ModuleType>(i));
  return out;
}

std::optional<ModuleType> Catalog::find(std::string_view name) const {
  for (int i = 0; i < size(); ++i) {
    if (modules_[static_cast<std::size_t>(i)].name == name) return static_cast<ModuleType>(i);
  }
  return std::nullopt;
}

std::string Catalog::names() const {
  std::string out;
  for (const auto& m : modules_) out += (out.empty() ? "" : " ") + m.name;
  return out;
}

Structure Catalog::parse(std::string_view text) const {
  Structure types;
  std::size_t i = 0;
  while (i < text.size()) {
    if (is_separator(text[i])) {
      ++i;
      continue;
    }
    std::size_t end = i;
    while (end < text.size() && !is_separator(text[end])) ++end;
    if (single_letters_) end = i + 1;  // "PFOFOF": one name per character
    const std::string_view token = text.substr(i, end - i);
    const auto type = find(token);
    if (!type) {
      throw std::invalid_argument("unknown module type " + quote(token) + " (module " +
                                  std::to_string(types.size() + 1) + " of \"" + std::string(text) +
                                  "\"; expected one of " + names() + ")");
    }
    types.push_back(*type);
    i = end;
  }
  if (types.empty()) throw std::invalid_argument("empty module list \"" + std::string(text) + "\"");
  return types;
}

std::string Catalog::format(const Structure& types) const {
  std::string out;
  for (std::size_t i = 0; i < types.size(); ++i) {
    if (i > 0) out += ' ';
    out += index(types[i]) < size() ? (*this)[types[i]].name : "?" + std::to_string(index(types[i]));
  }
  return out;
}

int Catalog::joint_count(const Structure& types) const {
  int n = 0;
  for (ModuleType t : types) n += dof(t);
  return n;
}

double Catalog::joint_cost(const Structure& types) const {
  double c = 0.0;
  for (ModuleType t : types) c += (*this)[t].joint_cost * dof(t);
  return c;
}

}  // namespace rdopt::model
