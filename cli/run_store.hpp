// A run's durable state: an SQLite database in the run folder (WAL mode, one
// transaction per batch), so an interrupted run - even by kill -9 - loses at
// most the batch in flight and can be resumed.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>

struct sqlite3;

namespace rdopt::cli {

class RunStore {
 public:
  /// Opens (creating if needed) DIR/run.sqlite. Throws UserError.
  explicit RunStore(const std::filesystem::path& dir);
  ~RunStore();
  RunStore(const RunStore&) = delete;
  RunStore& operator=(const RunStore&) = delete;

  static bool exists(const std::filesystem::path& dir);

  std::optional<std::string> meta(const std::string& key) const;
  /// Key/value rows written and committed in one transaction.
  void put(const std::string& table, const std::map<std::string, std::string>& rows);
  /// Every row of a table ("meta" or "records").
  std::map<std::string, std::string> all(const std::string& table) const;

 private:
  void exec(const std::string& sql) const;
  std::filesystem::path path_;
  sqlite3* db_ = nullptr;
};

}  // namespace rdopt::cli
