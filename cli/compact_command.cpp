// rdopt compact: a complete run's folder made small enough to keep. The
// stored evaluations in run.sqlite are the replay a --resume extends the run
// by; every result file (front.json and its per-target values, the report,
// the pictures, the URDFs, the problem copy) is written from the front, not
// from them, so all of rdopt's readers work the same on a compacted folder.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <system_error>

#include "cli/commands.hpp"
#include "cli/common.hpp"
#include "cli/run_store.hpp"

namespace rdopt::cli {

namespace fs = std::filesystem;

namespace {

// run.sqlite and its write-ahead log, in bytes.
std::uintmax_t store_bytes(const fs::path& dir) {
  std::uintmax_t n = 0;
  for (const char* f : {"run.sqlite", "run.sqlite-wal"}) {
    std::error_code ec;
    const std::uintmax_t s = fs::file_size(dir / f, ec);
    if (!ec) n += s;
  }
  return n;
}

std::string size_text(std::uintmax_t bytes) {
  char s[32];
  if (bytes >= 1000000) {
    std::snprintf(s, sizeof s, "%.1f MB", static_cast<double>(bytes) / 1e6);
  } else {
    std::snprintf(s, sizeof s, "%.0f kB", static_cast<double>(bytes) / 1e3);
  }
  return s;
}

void compact(const std::string& given) {
  const fs::path dir(given);
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw UserError(given + ": no such run folder");
  if (!RunStore::exists(dir)) throw UserError(given + ": holds no run's store (no run.sqlite)");
  if (const auto pid = RunStore::running(dir)) throw RunStore::in_use(dir, *pid);
  const auto meta = RunStore::read_meta(dir);
  if (!meta || !meta->count("kind")) throw UserError((dir / "run.sqlite").string() + ": is not a run's store");
  if (!meta->count("complete") || meta->at("complete") != "1") {
    throw UserError(given + ": the run is not complete, and its stored evaluations are what continues it (" +
                    RunStore::resume_command(dir) + "); compact it once it is complete");
  }
  const fs::path file = dir / "run.sqlite";
  if (meta->count("compacted") && meta->at("compacted") == "1") {
    std::printf("%s is compacted already (%s)\n", file.c_str(), size_text(store_bytes(dir)).c_str());
    return;
  }
  const std::uintmax_t before = store_bytes(dir);
  RunStore store(dir);
  store.check_integrity();
  const std::size_t dropped = store.count_evaluations();
  store.drop_evaluations();
  std::printf(
      "compacted %s: %s -> %s (%zu stored evaluation%s dropped); every result file is kept, and the run can "
      "no longer be extended with --resume\n",
      file.c_str(), size_text(before).c_str(), size_text(store_bytes(dir)).c_str(), dropped, dropped == 1 ? "" : "s");
}

}  // namespace

void add_compact_command(CLI::App& app) {
  auto dir = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "compact",
      "Drop a complete run's replay data (run.sqlite's stored evaluations) to keep its folder small; "
      "every result file stays, and the run can no longer be extended");
  cmd->add_option("dir", *dir, "Run folder of a complete solve or enumerate run")->required();
  cmd->footer("Example:\n  rdopt compact runs/leg-step");
  cmd->callback([dir] { compact(*dir); });
}

}  // namespace rdopt::cli
