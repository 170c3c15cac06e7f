// Reading the files rdopt is given - problems, fronts, histories - safely: only
// regular files (a FIFO, a device or a directory is refused before anything
// is read from it, so nothing blocks or reads without end), up to a size.
#pragma once

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace rdopt::problems {

/// "file: what is wrong".
class FileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The most a problem file may hold (a million targets need ~80 MB).
inline constexpr std::uintmax_t kMaxProblemBytes = std::uintmax_t{128} << 20;
/// The most a result file may hold (a long black-box run's front.json is ~40 MB).
inline constexpr std::uintmax_t kMaxResultBytes = std::uintmax_t{2} << 30;

/// The whole content of `file`. Throws FileError if it cannot be opened, is
/// not a regular file, or is larger than max_bytes.
std::string read_regular_file(const std::filesystem::path& file, std::uintmax_t max_bytes);

/// A result file's content (a front, a reference front, a history), at most
/// max_bytes: read_regular_file, and gunzipped if it is gzip data (by its
/// magic bytes, whatever its name), its uncompressed size within max_bytes
/// as well. Throws FileError ("file: not valid gzip data: ...").
std::string read_result_file(const std::filesystem::path& file, std::uintmax_t max_bytes);

/// The content of an input file of a problem (`what`: "problem", "catalog",
/// "targets"), at most kMaxProblemBytes. Throws ProblemError ("file: cannot
/// open the catalog file: No such file or directory", "file: is a directory,
/// not a catalog file", ...).
std::string read_input_file(const std::filesystem::path& file, const std::string& what);
/// What read_regular_file's error `e` for `file` says, for an input file of
/// kind `what`, without the file's name ("cannot open the catalog file: No
/// such file or directory").
std::string input_file_problem(const std::filesystem::path& file, const FileError& e, const std::string& what);

}  // namespace rdopt::problems
