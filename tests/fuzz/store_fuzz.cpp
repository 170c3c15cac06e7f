// libFuzzer target: what a run's store gives back - the binary records of jobs
// and replies (the first byte picks the type) and run.sqlite itself (its meta
// rows, read as show and --resume read them). A record either decodes or is
// refused with std::runtime_error; a database file is read or refused as
// damaged, and never crashes the reader.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "cli/run_store.hpp"
#include "rdopt/solver/parallel/byte_codec.hpp"
#include "rdopt/solver/parallel/jobs.hpp"

namespace {
template <typename T>
void decode(const std::string& bytes) {
  try {
    (void)rdopt::solver::decode_record<T>(bytes);
  } catch (const std::runtime_error&) {
  }
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string bytes(reinterpret_cast<const char*>(data) + 1, size - 1);
  switch (data[0] % 5) {
    case 0:
      decode<rdopt::solver::StructureJob>(bytes);
      break;
    case 1:
      decode<rdopt::solver::ScreenJob>(bytes);
      break;
    case 2:
      decode<rdopt::solver::FrontReply>(bytes);
      break;
    case 3:
      decode<rdopt::solver::ScreenReply>(bytes);
      break;
    default: {
      static const std::filesystem::path dir =
          std::filesystem::temp_directory_path() / ("rdopt_store_fuzz_" + std::to_string(::getpid()));
      std::filesystem::create_directories(dir);
      std::ofstream(dir / "run.sqlite", std::ios::binary | std::ios::trunc) << bytes;
      try {
        (void)rdopt::cli::RunStore::read_meta(dir);
      } catch (const rdopt::cli::StoreDamaged&) {  // a row that fails its checksum: refused by name
      }
      (void)rdopt::cli::RunStore::resume_command(dir);
      (void)rdopt::cli::RunStore::running(dir);
    }
  }
  return 0;
}
