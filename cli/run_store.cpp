#include "cli/run_store.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <sstream>

#include <sqlite3.h>

#include "cli/common.hpp"

namespace rdopt::cli {

namespace fs = std::filesystem;

std::string RunStore::resume_command(const fs::path& dir) {
  const auto meta = read_meta(dir);
  if (!meta) return "";
  const auto get = [&](const char* k) -> std::string {
    const auto it = meta->find(k);
    return it == meta->end() ? "" : it->second;
  };
  if (get("complete") == "1") return "";
  if (get("kind") == "solve") return command_line({"rdopt", "solve", "--resume", dir.string()});
  if (get("kind") == "enumerate") {  // its settings are "fast seed 1", "thorough seed 7 part 3/8", ...
    std::istringstream settings(get("settings"));
    std::string inner, word, value;
    std::vector<std::string> words = {"rdopt", "enumerate", "--problem", get("problem_file")};
    settings >> inner;
    if (inner == "fast") words.push_back("--fast");
    while (settings >> word >> value) {
      if (word == "seed" && value != "1") words.insert(words.end(), {"--seed", value});
      if (word == "part") words.insert(words.end(), {"--part", value});
    }
    words.insert(words.end(), {"--out", dir.string(), "--resume"});
    return command_line(words);
  }
  return "";
}

RunStore::RunStore(const fs::path& dir) : path_(dir / "run.sqlite") {
  for (const fs::path& f : {path_, dir / "run.lock"}) {
    std::error_code ec;
    if (fs::exists(f, ec) && !fs::is_regular_file(f, ec)) throw UserError(f.string() + ": is not a regular file");
  }
  lock(dir);
  if (sqlite3_open(path_.c_str(), &db_) != SQLITE_OK) {
    const std::string msg = db_ ? sqlite3_errmsg(db_) : "out of memory";
    release();
    throw UserError(path_.string() + ": cannot open the run database: " + msg);
  }
  try {
    sqlite3_busy_timeout(db_, 5000);
    exec("PRAGMA journal_mode=WAL");
    exec("PRAGMA synchronous=NORMAL");
    exec("CREATE TABLE IF NOT EXISTS meta(key TEXT PRIMARY KEY, value TEXT NOT NULL)");
    // WITHOUT ROWID: the key is the primary index, not a copy of it beside the rows.
    exec("CREATE TABLE IF NOT EXISTS evaluations(key BLOB PRIMARY KEY, value BLOB NOT NULL) WITHOUT ROWID");
  } catch (...) {
    release();  // the destructor does not run when a constructor throws
    throw;
  }
}

RunStore::~RunStore() { release(); }

void RunStore::release() {
  sqlite3_close(db_);
  db_ = nullptr;
  if (lock_fd_ >= 0) ::close(lock_fd_);  // releases the lock
  lock_fd_ = -1;
}

namespace {
// A column's text or bytes; "" for NULL (a tampered store may hold one).
std::string column_text(sqlite3_stmt* st, int col) {
  const unsigned char* t = sqlite3_column_text(st, col);
  return t == nullptr ? std::string() : std::string(reinterpret_cast<const char*>(t));
}
std::string column_blob(sqlite3_stmt* st, int col) {
  const void* b = sqlite3_column_blob(st, col);
  const int n = sqlite3_column_bytes(st, col);
  return b == nullptr || n <= 0 ? std::string() : std::string(static_cast<const char*>(b), static_cast<std::size_t>(n));
}

std::string read_pid(int fd) {
  char buf[32] = {};
  const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
  std::string pid(buf, n > 0 ? static_cast<std::size_t>(n) : 0);
  while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
  return pid.empty() ? "unknown" : pid;
}
}  // namespace

void RunStore::lock(const fs::path& dir) {
  const fs::path file = dir / "run.lock";
  lock_fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock_fd_ < 0) throw UserError(file.string() + ": cannot open the run's lock: " + std::strerror(errno));
  if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    const std::string pid = read_pid(lock_fd_);
    ::close(lock_fd_);
    lock_fd_ = -1;
    throw in_use(dir, pid);
  }
  // Without the number the lock still holds; a refused second run then says "process unknown".
  const std::string pid = std::to_string(static_cast<long long>(::getpid())) + "\n";
  [[maybe_unused]] const bool recorded =
      ::ftruncate(lock_fd_, 0) == 0 && ::pwrite(lock_fd_, pid.data(), pid.size(), 0) == static_cast<ssize_t>(pid.size());
}

UserError RunStore::in_use(const fs::path& dir, const std::string& pid) {
  return UserError(dir.string() + " is in use by a running rdopt (process " + pid +
                   "); wait for it to end, or stop it (kill -INT " + pid + ")");
}

std::optional<std::string> RunStore::running(const fs::path& dir) {
  const int fd = ::open((dir / "run.lock").c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return std::nullopt;
  std::optional<std::string> pid;
  if (::flock(fd, LOCK_SH | LOCK_NB) != 0 && errno == EWOULDBLOCK) pid = read_pid(fd);
  ::close(fd);
  return pid;
}

bool RunStore::exists(const fs::path& dir) { return fs::exists(dir / "run.sqlite"); }

std::optional<std::map<std::string, std::string>> RunStore::read_meta(const fs::path& dir) {
  const fs::path path = dir / "run.sqlite";
  if (!fs::is_regular_file(path)) return std::nullopt;
  sqlite3* db = nullptr;
  std::optional<std::map<std::string, std::string>> out;
  if (sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK) {
    sqlite3_stmt* st = nullptr;
    if (sqlite3_prepare_v2(db, "SELECT key, value FROM meta", -1, &st, nullptr) == SQLITE_OK) {
      out.emplace();
      int rc = 0;
      while ((rc = sqlite3_step(st)) == SQLITE_ROW) {
        (*out)[column_text(st, 0)] = column_text(st, 1);
      }
      if (rc != SQLITE_DONE) out.reset();
    }
    sqlite3_finalize(st);
  }
  sqlite3_close(db);
  return out;
}

void RunStore::exec(const std::string& sql) const {
  char* err = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &err) != SQLITE_OK) {
    const std::string msg = err ? err : "unknown error";
    sqlite3_free(err);
    throw UserError(path_.string() + ": " + msg);
  }
}

std::optional<std::string> RunStore::meta(const std::string& key) const {
  sqlite3_stmt* st = nullptr;
  sqlite3_prepare_v2(db_, "SELECT value FROM meta WHERE key = ?", -1, &st, nullptr);
  sqlite3_bind_text(st, 1, key.c_str(), -1, SQLITE_TRANSIENT);
  std::optional<std::string> v;
  if (sqlite3_step(st) == SQLITE_ROW) v = column_text(st, 0);
  sqlite3_finalize(st);
  return v;
}

// INSERT OR REPLACE of (key, value) rows inside the caller's transaction, bound
// as blobs (binary evaluation keys) or as text; a failure rolls it back.
template <typename Rows>
void RunStore::insert_rows(const std::string& table, const Rows& rows, bool blob) {
  sqlite3_stmt* st = nullptr;
  const std::string sql = "INSERT OR REPLACE INTO " + table + "(key, value) VALUES (?, ?)";
  sqlite3_prepare_v2(db_, sql.c_str(), -1, &st, nullptr);
  for (const auto& [k, v] : rows) {
    if (blob) {
      sqlite3_bind_blob(st, 1, k.data(), static_cast<int>(k.size()), SQLITE_TRANSIENT);
      sqlite3_bind_blob(st, 2, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
    } else {
      sqlite3_bind_text(st, 1, k.c_str(), -1, SQLITE_TRANSIENT);
      sqlite3_bind_text(st, 2, v.c_str(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
    }
    if (sqlite3_step(st) != SQLITE_DONE) {
      const std::string msg = sqlite3_errmsg(db_);
      sqlite3_finalize(st);
      exec("ROLLBACK");
      throw UserError(path_.string() + ": " + msg);
    }
    sqlite3_reset(st);
  }
  sqlite3_finalize(st);
}

void RunStore::put_meta(const std::map<std::string, std::string>& rows) {
  exec("BEGIN IMMEDIATE");
  insert_rows("meta", rows, false);
  exec("COMMIT");
}

std::optional<std::string> RunStore::find_evaluation(const std::string& key) const {
  sqlite3_stmt* st = nullptr;
  sqlite3_prepare_v2(db_, "SELECT value FROM evaluations WHERE key = ?", -1, &st, nullptr);
  sqlite3_bind_blob(st, 1, key.data(), static_cast<int>(key.size()), SQLITE_TRANSIENT);
  std::optional<std::string> v;
  if (sqlite3_step(st) == SQLITE_ROW) {
    v = column_blob(st, 0);
  }
  sqlite3_finalize(st);
  return v;
}

void RunStore::store_evaluations(const std::vector<std::pair<std::string, std::string>>& batch,
                                 const std::map<std::string, std::string>& meta) {
  exec("BEGIN IMMEDIATE");
  insert_rows("evaluations", batch, true);
  insert_rows("meta", meta, false);
  exec("COMMIT");
}

std::size_t RunStore::count_evaluations() const {
  sqlite3_stmt* st = nullptr;
  sqlite3_prepare_v2(db_, "SELECT COUNT(*) FROM evaluations", -1, &st, nullptr);
  std::size_t n = 0;
  if (sqlite3_step(st) == SQLITE_ROW) n = static_cast<std::size_t>(sqlite3_column_int64(st, 0));
  sqlite3_finalize(st);
  return n;
}

void SqliteEvaluationStore::store(const std::vector<std::pair<std::string, std::string>>& batch) {
  store_.store_evaluations(batch, {{"elapsed_s", fixed(elapsed(), 3)}});
}

void write_outputs_then_mark_complete(RunStore& store, const fs::path& dir, bool complete,
                                      const std::string& resume_command, const std::function<void()>& write) {
  store.put_meta({{"complete", "0"}});
  try {
    write();
  } catch (const UserError& e) {
    throw UserError(std::string(e.what()) + "; the run in " + dir.string() + " is kept resumable (" + resume_command +
                    " writes its files again)");
  }
  if (complete) store.put_meta({{"complete", "1"}});
}

}  // namespace rdopt::cli
