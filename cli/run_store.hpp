// A run's durable state: an SQLite database in the run folder (WAL mode, one
// transaction per batch), so an interrupted run - even by kill -9 - loses at
// most the batch in flight and can be resumed. An evaluation is stored under
// its job's SHA-256, its reply deflated (zlib). Every row carries a checksum
// (64-bit FNV-1a of its key and value) checked whenever it is read, and a
// resume first runs SQLite's quick_check: a store damaged after it was
// written (a disk, a copy) is refused with one line naming it, never taken.
#pragma once

#include <chrono>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cli/common.hpp"
#include "rdopt/solver/parallel/evaluation_store.hpp"

struct sqlite3;
struct sqlite3_stmt;

namespace rdopt::cli {

/// A run.sqlite that fails a check: a row's checksum, SQLite's own, or a
/// store of an older format.
class StoreDamaged : public UserError {
 public:
  using UserError::UserError;
};

class RunStore {
 public:
  /// Opens (creating if needed) DIR/run.sqlite and locks the run folder
  /// (DIR/run.lock, an advisory lock held while this store lives, with the
  /// process id in it): a second process is refused with one line naming
  /// the first. Throws UserError.
  explicit RunStore(const std::filesystem::path& dir);
  ~RunStore();
  RunStore(const RunStore&) = delete;
  RunStore& operator=(const RunStore&) = delete;

  static bool exists(const std::filesystem::path& dir);
  /// The process id of the rdopt whose store holds DIR's lock (a live run), if any.
  static std::optional<std::string> running(const std::filesystem::path& dir);
  /// The one-line refusal for a folder a live run (process PID) holds.
  static UserError in_use(const std::filesystem::path& dir, const std::string& pid);
  /// The meta rows of DIR/run.sqlite, opened read-only (nothing is created or
  /// changed); nullopt if there is no such file. Throws StoreDamaged if a row
  /// fails its checksum or SQLite cannot read them.
  static std::optional<std::map<std::string, std::string>> read_meta(const std::filesystem::path& dir);
  /// Runs SQLite's quick_check on the store; throws StoreDamaged with its
  /// first finding.
  void check_integrity() const;
  /// The command that continues the interrupted run in DIR ("rdopt solve
  /// --resume DIR"); "" if DIR holds no run's store or its run is complete.
  static std::string resume_command(const std::filesystem::path& dir);

  std::optional<std::string> meta(const std::string& key) const;
  /// Meta rows (the run's settings and state) written in one transaction.
  void put_meta(const std::map<std::string, std::string>& rows);

  /// Binary-keyed evaluations (table "evaluations"). Throws StoreDamaged if
  /// the row fails its checksum or SQLite cannot read it.
  std::optional<std::string> find_evaluation(const std::string& key) const;
  /// Stores evaluations and meta rows in one transaction.
  void store_evaluations(const std::vector<std::pair<std::string, std::string>>& batch,
                         const std::map<std::string, std::string>& meta);
  std::size_t count_evaluations() const;
  /// Deletes every stored evaluation (a complete run's replay data), marks
  /// the store "compacted" and gives the space back to the file system.
  void drop_evaluations();

 private:
  void exec(const std::string& sql) const;
  void create_or_check_schema();
  [[noreturn]] void damaged(const std::string& why) const;
  void lock(const std::filesystem::path& dir);
  void release();
  void insert_meta(const std::map<std::string, std::string>& rows);
  void step_or_roll_back(sqlite3_stmt* st);
  std::filesystem::path path_;
  sqlite3* db_ = nullptr;
  int lock_fd_ = -1;
};

/// Writes a run's output files (`write`), and only then marks the run complete
/// (if `complete`): a failed write (a full disk) leaves it resumable, and the
/// error says so with `resume_command`.
void write_outputs_then_mark_complete(RunStore& store, const std::filesystem::path& dir, bool complete,
                                      const std::string& resume_command, const std::function<void()>& write);

/// The solver's EvaluationStore over a RunStore; every batch also records the
/// run's elapsed time (earlier sessions plus this one) in the same transaction.
class SqliteEvaluationStore final : public solver::EvaluationStore {
 public:
  SqliteEvaluationStore(RunStore& store, double elapsed_offset_s)
      : store_(store), offset_(elapsed_offset_s), start_(std::chrono::steady_clock::now()) {}
  std::optional<std::string> find(const std::string& key) override { return store_.find_evaluation(key); }
  void store(const std::vector<std::pair<std::string, std::string>>& batch) override;
  double elapsed() const {
    return offset_ + std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  RunStore& store_;
  double offset_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace rdopt::cli
