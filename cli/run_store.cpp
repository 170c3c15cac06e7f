#include "rdopt/model/format.hpp"
#include "cli/run_store.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <new>

#include <sqlite3.h>
#include <zlib.h>

#include "cli/common.hpp"
#include "rdopt/model/hash.hpp"

namespace rdopt::cli {

namespace fs = std::filesystem;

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

std::string RunStore::resume_command(const fs::path& dir) {
  std::optional<std::map<std::string, std::string>> meta;
  try {
    meta = read_meta(dir);
  } catch (const StoreDamaged&) {
    return "";
  }
  if (!meta) return "";
  const auto get = [&](const char* k) -> std::string {
    const auto it = meta->find(k);
    return it == meta->end() ? "" : it->second;
  };
  if (get("complete") == "1") return "";
  if (get("kind") == "solve") return command_line({"rdopt", "solve", "--resume", dir.string()});
  if (get("kind") == "enumerate") {  // its settings (enumerate_command.cpp): fast, seed, part
    std::vector<std::string> words = {"rdopt", "enumerate", "--problem", get("problem_file")};
    if (get("fast") == "1") words.push_back("--fast");
    if (!get("seed").empty() && get("seed") != "1") words.insert(words.end(), {"--seed", get("seed")});
    if (!get("part").empty()) words.insert(words.end(), {"--part", get("part")});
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
    create_or_check_schema();
  } catch (...) {
    release();  // the destructor does not run when a constructor throws
    throw;
  }
}

RunStore::~RunStore() { release(); }

namespace {
// PRAGMA user_version of a store with checksummed rows, evaluations keyed by
// their job's SHA-256 and compressed.
constexpr int kSchemaVersion = 3;

// A row's checksum: FNV-1a of key, a zero byte, value; as SQLite's signed 64-bit integer.
sqlite3_int64 checksum(std::string_view key, std::string_view value) {
  model::Fnv1a h;
  h.update(key).update(std::string_view("\0", 1)).update(value);
  return static_cast<sqlite3_int64>(h.value());
}

int single_int(sqlite3* db, const char* sql) {
  sqlite3_stmt* st = nullptr;
  int v = -1;
  if (sqlite3_prepare_v2(db, sql, -1, &st, nullptr) == SQLITE_OK && sqlite3_step(st) == SQLITE_ROW) {
    v = sqlite3_column_int(st, 0);
  }
  sqlite3_finalize(st);
  return v;
}
}  // namespace

void RunStore::create_or_check_schema() {
  const int tables = single_int(db_, "SELECT COUNT(*) FROM sqlite_master");
  if (tables < 0) damaged(sqlite3_errmsg(db_));
  if (tables == 0) {
    exec("BEGIN IMMEDIATE");
    exec("CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT NOT NULL, fnv1a INTEGER NOT NULL)");
    // WITHOUT ROWID: the key is the primary index, not a copy of it beside the rows.
    exec(
        "CREATE TABLE evaluations(key BLOB PRIMARY KEY, value BLOB NOT NULL, size INTEGER NOT NULL, "
        "fnv1a INTEGER NOT NULL) WITHOUT ROWID");
    exec("PRAGMA user_version=" + std::to_string(kSchemaVersion));
    exec("COMMIT");
  } else if (single_int(db_, "PRAGMA user_version") != kSchemaVersion) {
    damaged(
        "it was written by an older rdopt, in a format this one does not resume (rdopt show still reads the "
        "run's files); start a new run");
  }
}

void RunStore::damaged(const std::string& why) const { throw StoreDamaged(path_.string() + " is damaged: " + why); }

void RunStore::check_integrity() const {
  sqlite3_stmt* st = nullptr;
  std::string first;
  if (sqlite3_prepare_v2(db_, "PRAGMA quick_check(1)", -1, &st, nullptr) == SQLITE_OK &&
      sqlite3_step(st) == SQLITE_ROW) {
    first = column_text(st, 0);
  } else {
    first = sqlite3_errmsg(db_);
  }
  sqlite3_finalize(st);
  if (first != "ok") damaged("SQLite's quick_check says: " + first);
}

void RunStore::release() {
  sqlite3_close(db_);
  db_ = nullptr;
  if (lock_fd_ >= 0) ::close(lock_fd_);  // releases the lock
  lock_fd_ = -1;
}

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
      ::ftruncate(lock_fd_, 0) == 0 &&
      ::pwrite(lock_fd_, pid.data(), pid.size(), 0) == static_cast<ssize_t>(pid.size());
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
  std::string bad;         // the first row that fails its checksum
  std::string unreadable;  // what SQLite says of a file it cannot read
  if (sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    unreadable = db ? sqlite3_errmsg(db) : "out of memory";
  } else {
    // A store from before checksums (before version 2) has no fnv1a column: its rows are read as they are, for show.
    const bool summed = single_int(db, "PRAGMA user_version") >= 2;
    sqlite3_stmt* st = nullptr;
    const char* sql = summed ? "SELECT key, value, fnv1a FROM meta" : "SELECT key, value FROM meta";
    if (sqlite3_prepare_v2(db, sql, -1, &st, nullptr) == SQLITE_OK) {
      out.emplace();
      int rc = 0;
      while ((rc = sqlite3_step(st)) == SQLITE_ROW) {
        const std::string key = column_text(st, 0), value = column_text(st, 1);
        if (summed && sqlite3_column_int64(st, 2) != checksum(key, value) && bad.empty()) bad = key;
        (*out)[key] = value;
      }
      if (rc != SQLITE_DONE) out.reset();
    }
    if (!out) unreadable = sqlite3_errmsg(db);
    sqlite3_finalize(st);
  }
  sqlite3_close(db);
  if (!bad.empty()) throw StoreDamaged(path.string() + " is damaged: its setting '" + bad + "' fails its checksum");
  if (!unreadable.empty())
    throw StoreDamaged(path.string() + " is damaged: SQLite cannot read its settings (" + unreadable + ")");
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
  sqlite3_prepare_v2(db_, "SELECT value, fnv1a FROM meta WHERE key = ?", -1, &st, nullptr);
  sqlite3_bind_text(st, 1, key.c_str(), -1, SQLITE_TRANSIENT);
  std::optional<std::string> v;
  const int rc = sqlite3_step(st);
  if (rc == SQLITE_ROW) {
    v = column_text(st, 0);
    if (sqlite3_column_int64(st, 1) != checksum(key, *v)) {
      sqlite3_finalize(st);
      damaged("its setting '" + key + "' fails its checksum");
    }
  }
  sqlite3_finalize(st);
  if (rc != SQLITE_ROW && rc != SQLITE_DONE) damaged(sqlite3_errmsg(db_));
  return v;
}

// Runs a bound statement of the caller's transaction and resets it; a failure
// finalises it, rolls the transaction back and throws.
void RunStore::step_or_roll_back(sqlite3_stmt* st) {
  if (sqlite3_step(st) == SQLITE_DONE) {
    sqlite3_reset(st);
    return;
  }
  const std::string msg = sqlite3_errmsg(db_);
  sqlite3_finalize(st);
  exec("ROLLBACK");
  throw UserError(path_.string() + ": " + msg);
}

// INSERT OR REPLACE of meta rows inside the caller's transaction; a failure
// rolls it back.
void RunStore::insert_meta(const std::map<std::string, std::string>& rows) {
  sqlite3_stmt* st = nullptr;
  sqlite3_prepare_v2(db_, "INSERT OR REPLACE INTO meta(key, value, fnv1a) VALUES (?, ?, ?)", -1, &st, nullptr);
  for (const auto& [k, v] : rows) {
    sqlite3_bind_text(st, 1, k.c_str(), -1, SQLITE_TRANSIENT);
    sqlite3_bind_text(st, 2, v.c_str(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
    sqlite3_bind_int64(st, 3, checksum(k, v));
    step_or_roll_back(st);
  }
  sqlite3_finalize(st);
}

void RunStore::put_meta(const std::map<std::string, std::string>& rows) {
  exec("BEGIN IMMEDIATE");
  insert_meta(rows);
  exec("COMMIT");
}

namespace {
// An evaluation's key in the table: its job's SHA-256 (a job carries its warm
// starts, kilobytes per target set; the digest is 32 bytes).
std::string digest(const std::string& job) {
  const std::array<unsigned char, 32> d = model::sha256(job);
  return std::string(reinterpret_cast<const char*>(d.data()), d.size());
}

// A reply as stored: zlib's deflate at level 1 (a structure's front points
// halve; a faster level would not save more time than the disk does).
std::string deflated(const std::string& reply) {
  uLongf n = compressBound(static_cast<uLong>(reply.size()));
  std::string out(n, '\0');
  if (compress2(reinterpret_cast<Bytef*>(out.data()), &n, reinterpret_cast<const Bytef*>(reply.data()),
                static_cast<uLong>(reply.size()), 1) != Z_OK) {
    throw std::bad_alloc();  // zlib's only failure with a bound-sized buffer
  }
  out.resize(n);
  return out;
}

// The reply of `size` bytes back; nullopt if the bytes do not inflate to it.
std::optional<std::string> inflated(const std::string& stored, sqlite3_int64 size) {
  if (size < 0 || size > (sqlite3_int64{1} << 34)) return std::nullopt;
  std::string out(static_cast<std::size_t>(size), '\0');
  uLongf n = static_cast<uLongf>(size);
  if (uncompress(reinterpret_cast<Bytef*>(out.data()), &n, reinterpret_cast<const Bytef*>(stored.data()),
                 static_cast<uLong>(stored.size())) != Z_OK ||
      n != static_cast<uLongf>(size)) {
    return std::nullopt;
  }
  return out;
}
}  // namespace

std::optional<std::string> RunStore::find_evaluation(const std::string& key) const {
  const std::string k = digest(key);
  sqlite3_stmt* st = nullptr;
  sqlite3_prepare_v2(db_, "SELECT value, size, fnv1a FROM evaluations WHERE key = ?", -1, &st, nullptr);
  sqlite3_bind_blob(st, 1, k.data(), static_cast<int>(k.size()), SQLITE_TRANSIENT);
  std::optional<std::string> v;
  const int rc = sqlite3_step(st);
  bool summed = false;
  if (rc == SQLITE_ROW) {
    v = inflated(column_blob(st, 0), sqlite3_column_int64(st, 1));
    summed = v && sqlite3_column_int64(st, 2) == checksum(k, *v);
  }
  sqlite3_finalize(st);
  if (rc == SQLITE_ROW && !summed) damaged("a stored evaluation fails its checksum");
  if (rc != SQLITE_ROW && rc != SQLITE_DONE) damaged(sqlite3_errmsg(db_));
  return v;
}

void RunStore::store_evaluations(const std::vector<std::pair<std::string, std::string>>& batch,
                                 const std::map<std::string, std::string>& meta) {
  exec("BEGIN IMMEDIATE");
  sqlite3_stmt* st = nullptr;
  sqlite3_prepare_v2(db_, "INSERT OR REPLACE INTO evaluations(key, value, size, fnv1a) VALUES (?, ?, ?, ?)", -1, &st,
                     nullptr);
  for (const auto& [job, reply] : batch) {
    const std::string k = digest(job), v = deflated(reply);
    sqlite3_bind_blob(st, 1, k.data(), static_cast<int>(k.size()), SQLITE_TRANSIENT);
    sqlite3_bind_blob(st, 2, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
    sqlite3_bind_int64(st, 3, static_cast<sqlite3_int64>(reply.size()));
    sqlite3_bind_int64(st, 4, checksum(k, reply));
    step_or_roll_back(st);
  }
  sqlite3_finalize(st);
  insert_meta(meta);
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

void RunStore::drop_evaluations() {
  exec("BEGIN IMMEDIATE");
  exec("DELETE FROM evaluations");
  insert_meta({{"compacted", "1"}});
  exec("COMMIT");
  exec("VACUUM");
  exec("PRAGMA wal_checkpoint(TRUNCATE)");
}

void SqliteEvaluationStore::store(const std::vector<std::pair<std::string, std::string>>& batch) {
  store_.store_evaluations(batch, {{"elapsed_s", model::fixed(elapsed(), 3)}});
}

void write_outputs_then_mark_complete(RunStore& store, const fs::path& dir, bool complete,
                                      const std::string& resume_command, const std::function<void()>& write) {
  store.put_meta({{"complete", "0"}});
  try {
    write();
  } catch (const std::runtime_error& e) {  // a UserError, or the library's RunFolderError
    throw UserError(std::string(e.what()) + "; the run in " + dir.string() + " is kept resumable (" + resume_command +
                    " writes its files again)");
  }
  if (complete) store.put_meta({{"complete", "1"}});
}

}  // namespace rdopt::cli
