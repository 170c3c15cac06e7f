#include "rdopt/solver/run/run_folder.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <sstream>

#include "rdopt/model/format.hpp"
#include "rdopt/model/urdf.hpp"
#include "rdopt/problems/text_file.hpp"
#include "rdopt/solver/front/front_file.hpp"

namespace rdopt::solver {

namespace fs = std::filesystem;

void write_file_atomic(const std::filesystem::path& path, const std::string& text, Durability durability) {
  const std::filesystem::path tmp = path.string() + ".tmp-" + std::to_string(static_cast<long long>(::getpid()));
  FILE* f = std::fopen(tmp.c_str(), "wb");
  if (f == nullptr) {
    throw RunFolderError("cannot write " + path.string() + ": " + std::strerror(errno));
  }
  const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size() && std::fflush(f) == 0 &&
                  (durability == Durability::kUnsynced || ::fsync(fileno(f)) == 0);
  const int err = errno;
  if (std::fclose(f) != 0 || !ok) {
    std::filesystem::remove(tmp);
    throw RunFolderError("cannot write " + path.string() + ": " + std::strerror(ok ? errno : err));
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp);
    throw RunFolderError("cannot write " + path.string() + ": " + ec.message());
  }
}

namespace {

std::string read_text(const fs::path& p) {
  try {
    return problems::read_result_file(p, problems::kMaxResultBytes);
  } catch (const problems::FileError& e) {
    throw RunFolderError(e.what());
  }
}

}  // namespace

void prepare_run_folder(const fs::path& dir) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
    throw RunFolderError("--out " + dir.string() + " exists and is not a folder");
  }
  for (const char* f : {"front.json", kTargetsFile, "trials.csv", "history.csv", "structures.csv", "run.sqlite"}) {
    if (fs::exists(dir / f, ec)) {
      throw RunFolderError("--out " + dir.string() + " already holds a run (" + f + "); choose another folder");
    }
  }
  fs::create_directories(dir, ec);
  if (ec) throw RunFolderError("--out " + dir.string() + ": cannot create the folder: " + ec.message());
  if (::access(dir.c_str(), W_OK | X_OK) != 0) {
    throw RunFolderError("--out " + dir.string() + ": the folder is not writable");
  }
}

std::string trials_csv(const model::Catalog& catalog, const std::vector<TrialRecord>& trials) {
  std::string s = "trial,generation,modules";
  const std::size_t n = trials.empty() ? 0 : trials.front().design.lengths.size();
  for (std::size_t i = 1; i <= n; ++i) s += ",L" + std::to_string(i);
  s += ",e_task,e_design,elapsed_s,cached\n";
  for (const auto& t : trials) {
    s += std::to_string(t.number) + "," + std::to_string(t.generation) + "," + catalog.format(t.design.types);
    for (double l : t.design.lengths) s += "," + model::format_number(l);
    s += "," + model::format_number(t.e_task) + "," + model::format_number(t.e_design) + "," +
         model::fixed(t.elapsed_s, 6) + "," + (t.cached ? "1" : "0") + "\n";
  }
  return s;
}

namespace {
// history.csv's columns, as written and read back (a resumed run merges its history).
constexpr const char* kHistoryHeader = "elapsed_s,trials,evaluations,hypervolume\n";
}  // namespace

std::string history_csv(const std::vector<HistoryPoint>& history) {
  std::string s = kHistoryHeader;
  for (const auto& h : history) {
    s += model::fixed(h.elapsed_s, 6) + "," + std::to_string(h.trials) + "," + std::to_string(h.evaluations) + "," +
         model::format_number(h.hypervolume) + "\n";
  }
  return s;
}

std::string structures_csv(const std::vector<StructureRecord>& structures) {
  std::string s =
      "structure,generation,genome,canonical,dof,points,best_e_task,min_e_design,contribution,nlp_solves,"
      "solve_ms,elapsed_s,timed_out\n";
  for (const auto& r : structures) {
    s += std::to_string(r.number) + "," + std::to_string(r.generation) + "," + r.genome + "," + r.canonical + "," +
         std::to_string(r.dof) + "," + std::to_string(r.points) + "," + model::format_number(r.best_e_task) + "," +
         model::format_number(r.min_e_design) + "," + model::format_number(r.contribution) + "," +
         std::to_string(r.nlp_solves) + "," + model::fixed(r.solve_s * 1e3, 2) + "," + model::fixed(r.elapsed_s, 3) +
         "," + (r.timed_out ? "1" : "0") + "\n";
  }
  return s;
}

void write_run_files(const fs::path& dir, const RunResult& front, const SearchResult& search) {
  write_file_atomic(dir / "trials.csv", trials_csv(*front.catalog, search.trials));
  write_file_atomic(dir / "history.csv", history_csv(search.history));
  if (!search.structures.empty()) write_file_atomic(dir / "structures.csv", structures_csv(search.structures));
  // A large front's per-target values go beside it in binary (docs/spec.md):
  // as JSON text, 100,000 targets of 25 designs were 305 MB.
  std::size_t values = 0;
  for (const DesignResult& d : front.designs) {
    for (const TargetResult& t : d.targets) values += 1 + static_cast<std::size_t>(t.q.size());
  }
  std::error_code ec;
  if (values > kInlineTargetValues) {
    TargetsFile targets{kTargetsFile, {}};
    const std::string text = to_json(front, &targets);
    write_file_atomic(dir / kTargetsFile, targets.bytes);
    write_file_atomic(dir / "front.json", text);
  } else {
    write_file_atomic(dir / "front.json", to_json(front));
    fs::remove(dir / kTargetsFile, ec);  // an earlier snapshot's
  }
}

std::string written_outputs(const fs::path& dir) {
  std::string list;
  for (const char* name : {"front.json", kTargetsFile, "trials.csv", "history.csv", "structures.csv", "report.html",
                           "front.svg", "front.png", "designs/", "urdf/", "problem/", "run.sqlite"}) {
    std::string entry = name;
    const bool folder = entry.back() == '/';
    if (folder) entry.pop_back();
    std::error_code ec;
    if (folder ? !fs::is_directory(dir / entry, ec) : !fs::is_regular_file(dir / entry, ec)) continue;
    list += (list.empty() ? "" : ",") + std::string(name);
  }
  return dir.string() + "/{" + list + "}";
}

std::vector<HistoryPoint> read_history(const std::filesystem::path& file) {
  std::vector<HistoryPoint> out;
  std::error_code ec;
  if (!fs::exists(file, ec)) return out;
  const std::string text = read_text(file);
  if (text.rfind(kHistoryHeader, 0) != 0) return out;
  std::istringstream in(text.substr(std::string(kHistoryHeader).size()));
  std::string line;
  while (std::getline(in, line)) {
    HistoryPoint h;
    if (std::sscanf(line.c_str(), "%lf,%lld,%lld,%lf", &h.elapsed_s, &h.trials, &h.evaluations, &h.hypervolume) != 4)
      break;
    out.push_back(h);
  }
  return out;
}

std::vector<std::filesystem::path> write_workcell_urdf(const std::filesystem::path& file,
                                                       const model::Workcell& workcell, const std::string& name) {
  std::vector<std::filesystem::path> written{file};
  std::vector<std::string> meshes(workcell.obstacles.size());
  for (std::size_t i = 0; i < workcell.obstacles.size(); ++i) {
    if (workcell.obstacles[i].shape != model::Obstacle::Shape::kMesh) continue;
    meshes[i] = file.stem().string() + "-mesh" + std::to_string(i + 1) + ".stl";
    written.push_back(file.parent_path() / meshes[i]);
    write_file_atomic(written.back(), model::to_stl(workcell.obstacles[i]), Durability::kUnsynced);
  }
  write_file_atomic(file, model::to_workcell_urdf(workcell, name, meshes), Durability::kUnsynced);
  return written;
}

}  // namespace rdopt::solver
