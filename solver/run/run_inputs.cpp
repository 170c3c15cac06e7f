#include "rdopt/solver/run/run_inputs.hpp"

#include <map>
#include <nlohmann/json.hpp>

#include "rdopt/solver/run/run_folder.hpp"
#include "rdopt/model/hash.hpp"
#include "rdopt/problems/text_file.hpp"

namespace rdopt::solver {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* kManifest = "files.json";

// Where a file's copy goes inside DIR/problem/: at the name the problem file
// gives it, so that the copy loads as the original does, unless that name
// leaves the folder (absolute, or with ".."); then under its role.
std::string copy_name(const problems::InputFile& f, std::size_t index) {
  if (f.role == "problem") return fs::path(f.named).filename().string();
  const fs::path named = fs::path(f.named).lexically_normal();
  bool inside = named.is_relative() && !named.empty();
  for (const auto& part : named) inside = inside && part != "..";
  if (inside) return named.string();
  return f.role + "-" + std::to_string(index) + "/" + named.filename().string();
}

std::string read_or_fail(const fs::path& file) {
  try {
    return problems::read_regular_file(file, problems::kMaxProblemBytes);
  } catch (const problems::FileError& e) {
    throw RunFolderError(e.what());
  }
}

}  // namespace

fs::path kept_problem_folder(const fs::path& run_dir) { return run_dir / "problem"; }

void keep_problem_files(const fs::path& run_dir, const problems::Problem& problem) {
  const fs::path folder = kept_problem_folder(run_dir);
  json files = json::array();
  for (std::size_t i = 0; i < problem.files.size(); ++i) {
    const problems::InputFile& f = problem.files[i];
    const std::string text = read_or_fail(f.path);
    if (model::fnv1a(text) != f.hash) {
      throw RunFolderError(f.path +
                           " changed while the run started (its content is not what was loaded); start it again");
    }
    const std::string name = copy_name(f, i);
    std::error_code ec;
    fs::create_directories((folder / name).parent_path(), ec);
    if (ec)
      throw RunFolderError((folder / name).parent_path().string() + ": cannot create the folder: " + ec.message());
    write_file_atomic(folder / name, text);
    files.push_back({{"role", f.role},
                     {"named", f.named},
                     {"copy", name},
                     {"original", fs::absolute(f.path).string()},
                     {"bytes", f.bytes},
                     {"fnv1a", model::Fnv1a::to_hex(f.hash)}});
  }
  const json manifest = {{"problem", problem.name}, {"content_hash", problem.content_hash}, {"files", files}};
  write_file_atomic(folder / kManifest, manifest.dump(1) + "\n");
}

std::optional<problems::Problem> load_kept_problem(const fs::path& run_dir) {
  const fs::path folder = kept_problem_folder(run_dir), manifest_file = folder / kManifest;
  std::error_code ec;
  if (!fs::exists(manifest_file, ec)) return std::nullopt;
  const auto damaged = [&](const std::string& why) {
    return RunFolderError(manifest_file.string() + ": the run's copy of its problem is damaged: " + why);
  };
  json manifest;
  try {
    manifest = json::parse(read_or_fail(manifest_file));
    if (!manifest.at("files").is_array() || manifest.at("files").empty()) throw damaged("no files");
  } catch (const json::exception& e) {
    throw damaged(e.what());
  }
  std::map<std::string, fs::path> copy_of;  // role + '\n' + named -> the copy
  std::map<std::string, std::uint64_t> hash_of;
  std::string problem_copy, original;  // the copy of the problem file, and where the original was
  try {
    for (const json& f : manifest["files"]) {
      const std::string key = f.at("role").get<std::string>() + "\n" + f.at("named").get<std::string>();
      const fs::path copy = fs::path(f.at("copy").get<std::string>()).lexically_normal();
      if (copy.is_absolute() || copy.empty() || *copy.begin() == "..") throw damaged("a copy outside the folder");
      copy_of[key] = folder / copy;
      hash_of[key] = std::stoull(f.at("fnv1a").get<std::string>(), nullptr, 16);
      if (f.at("role") == "problem") problem_copy = (folder / copy).string(), original = f.at("original");
    }
  } catch (const json::exception& e) {
    throw damaged(e.what());
  } catch (const std::logic_error& e) {
    throw damaged("a bad hash");
  }
  if (problem_copy.empty()) throw damaged("no problem file");
  const problems::InputReader read = [&](const problems::InputFile& f) {
    const auto it = copy_of.find(f.role + "\n" + f.named);
    if (it == copy_of.end()) throw damaged("it holds no " + f.role + " '" + f.named + "'");
    std::string text = read_or_fail(it->second);
    if (model::fnv1a(text) != hash_of.at(it->first)) {
      throw damaged(it->second.string() + " is not the file the run was solved on (its hash differs)");
    }
    return text;
  };
  // Parsed as the original file (its name in messages and results, its
  // reference front found from the original's folder), read from the copy.
  problems::Problem p;
  try {
    p = problems::parse_problem(read({"problem", fs::path(problem_copy).filename().string(), problem_copy}), original,
                                read);
  } catch (const problems::ProblemError& e) {
    throw damaged(e.what());
  }
  if (p.content_hash != manifest.value("content_hash", "")) throw damaged("the content hash differs");
  return p;
}

std::string changed_original(const fs::path& run_dir) {
  const fs::path manifest_file = kept_problem_folder(run_dir) / kManifest;
  try {
    const json manifest = json::parse(read_or_fail(manifest_file));
    for (const json& f : manifest.at("files")) {
      const fs::path original = f.at("original").get<std::string>();
      std::error_code ec;
      if (!fs::exists(original, ec)) continue;
      std::string text;
      try {
        text = problems::read_regular_file(original, problems::kMaxProblemBytes);
      } catch (const problems::FileError&) {
        return original.string();
      }
      if (model::Fnv1a::to_hex(model::fnv1a(text)) != f.at("fnv1a").get<std::string>()) return original.string();
    }
  } catch (const json::exception& e) {
    throw RunFolderError(manifest_file.string() + ": the run's copy of its problem is damaged: " + e.what());
  }
  return "";
}

std::string problem_mismatch(const problems::Problem& given, const std::string& where, const std::string& run_hash) {
  return given.source + " is not the problem " + where + " was solved on (its content hash is " + given.content_hash +
         ", the run's " + run_hash + "): it was edited since, or is another problem";
}

}  // namespace rdopt::solver
