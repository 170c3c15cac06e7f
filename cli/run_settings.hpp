// A run's settings as its run.sqlite keeps them: one list of (name, field)
// pairs per command (solve_command.cpp, enumerate_command.cpp), visited by a
// writer to store them and by a reader to take them back on --resume, so the
// stored and the restored settings cannot drift apart.
#pragma once

#include <concepts>
#include <map>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include "cli/common.hpp"
#include "rdopt/model/format.hpp"

namespace rdopt::cli {

/// Each visited field as text: its row of the store's meta table.
class SettingsWriter {
 public:
  void operator()(const char* name, const std::string& v) { rows[name] = v; }
  void operator()(const char* name, double v) { rows[name] = model::format_number(v); }
  void operator()(const char* name, bool v) { rows[name] = v ? "1" : "0"; }
  template <std::integral T>
  void operator()(const char* name, T v) {
    rows[name] = std::to_string(v);
  }

  std::map<std::string, std::string> rows;
};

/// Each visited field from the store's rows; a missing or unreadable one ends
/// the resume with one line naming it and the store.
class SettingsReader {
 public:
  SettingsReader(const std::map<std::string, std::string>& rows, std::string dir) : rows_(rows), dir_(std::move(dir)) {}

  void operator()(const char* name, std::string& v) { v = row(name); }
  void operator()(const char* name, double& v) {
    v = parse(name, [](const std::string& s) { return std::stod(s); });
  }
  void operator()(const char* name, bool& v) {
    v = parse(name, [](const std::string& s) {
      if (s != "0" && s != "1") throw std::invalid_argument(s);
      return s == "1";
    });
  }
  template <std::integral T>
  void operator()(const char* name, T& v) {
    v = parse(name, [](const std::string& s) {
      if constexpr (std::is_unsigned_v<T>) {
        if (s.find('-') != std::string::npos) throw std::out_of_range(s);
        const unsigned long long x = std::stoull(s);
        if (static_cast<unsigned long long>(static_cast<T>(x)) != x) throw std::out_of_range(s);
        return static_cast<T>(x);
      } else {
        const long long x = std::stoll(s);
        if (static_cast<long long>(static_cast<T>(x)) != x) throw std::out_of_range(s);
        return static_cast<T>(x);
      }
    });
  }

 private:
  const std::string& row(const char* name) const {
    const auto it = rows_.find(name);
    if (it == rows_.end()) fail(name, "(missing)");
    return it->second;
  }
  template <class Parse>
  std::invoke_result_t<Parse, const std::string&> parse(const char* name, Parse p) const {
    const std::string& text = row(name);
    try {
      return p(text);
    } catch (const std::exception&) {
      fail(name, text);
    }
  }
  [[noreturn]] void fail(const char* name, const std::string& text) const {
    throw UserError("--resume: " + dir_ + "/run.sqlite has a bad setting '" + name + "': '" + text + "'");
  }

  const std::map<std::string, std::string>& rows_;
  std::string dir_;
};

}  // namespace rdopt::cli
