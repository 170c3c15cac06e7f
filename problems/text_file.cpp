#include "rdopt/problems/text_file.hpp"

#include "rdopt/problems/problem_error.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <zlib.h>

#include <cerrno>
#include <cstring>

namespace rdopt::problems {

std::string read_regular_file(const std::filesystem::path& file, std::uintmax_t max_bytes) {
  // Non-blocking: opening a FIFO must not wait for a writer; fstat then tells what it is.
  const int fd = ::open(file.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw FileError(file.string() + ": cannot open: " + std::strerror(errno));
  struct stat st {};
  std::string why;
  if (::fstat(fd, &st) != 0) {
    why = std::string("cannot read: ") + std::strerror(errno);
  } else if (S_ISDIR(st.st_mode)) {
    why = "is a directory, not a file";
  } else if (!S_ISREG(st.st_mode)) {
    why = "is not a regular file (a FIFO, a socket or a device)";
  } else if (static_cast<std::uintmax_t>(st.st_size) > max_bytes) {
    why = "is " + std::to_string(st.st_size) + " bytes, more than the " + std::to_string(max_bytes) + " allowed";
  }
  std::string text;
  if (why.empty()) {
    text.resize(static_cast<std::size_t>(st.st_size));
    std::size_t got = 0;
    while (got < text.size()) {
      const ssize_t n = ::read(fd, text.data() + got, text.size() - got);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) break;
      got += static_cast<std::size_t>(n);
    }
    if (got != text.size()) why = "changed while it was read";
  }
  ::close(fd);
  if (!why.empty()) throw FileError(file.string() + ": " + why);
  return text;
}

std::string read_result_file(const std::filesystem::path& file, std::uintmax_t max_bytes) {
  std::string data = read_regular_file(file, max_bytes);
  if (data.size() < 2 || static_cast<unsigned char>(data[0]) != 0x1f || static_cast<unsigned char>(data[1]) != 0x8b) {
    return data;
  }
  z_stream z{};
  if (inflateInit2(&z, 16 + MAX_WBITS) != Z_OK) throw FileError(file.string() + ": cannot start gzip decoding");
  z.next_in = reinterpret_cast<Bytef*>(data.data());
  z.avail_in = static_cast<uInt>(data.size());
  std::string out;
  int rc = Z_OK;
  char chunk[1 << 16];
  while (rc == Z_OK) {
    z.next_out = reinterpret_cast<Bytef*>(chunk);
    z.avail_out = sizeof chunk;
    rc = inflate(&z, Z_NO_FLUSH);
    out.append(chunk, sizeof chunk - z.avail_out);
    if (out.size() > max_bytes) {
      inflateEnd(&z);
      throw FileError(file.string() + ": holds more than the " + std::to_string(max_bytes) +
                      " bytes allowed once uncompressed");
    }
    if (rc == Z_BUF_ERROR && z.avail_in == 0) break;  // the data ended before the stream did
  }
  const bool whole = rc == Z_STREAM_END && z.avail_in == 0;
  const std::string why = rc == Z_STREAM_END ? "data after the gzip stream" : (z.msg ? z.msg : "truncated");
  inflateEnd(&z);
  if (!whole) throw FileError(file.string() + ": not valid gzip data: " + why);
  return out;
}

std::string read_input_file(const std::filesystem::path& file, const std::string& what) {
  try {
    return read_regular_file(file, kMaxProblemBytes);
  } catch (const FileError& e) {
    throw ProblemError(file.string() + ": " + input_file_problem(file, e, what));
  }
}

std::string input_file_problem(const std::filesystem::path& file, const FileError& e, const std::string& what) {
  const std::string message = e.what();
  std::string reason = message.substr(std::min(message.size(), file.string().size() + 2));
  if (reason.rfind("cannot open: ", 0) == 0) return "cannot open the " + what + " file: " + reason.substr(13);
  if (reason == "is a directory, not a file") return "is a directory, not a " + what + " file";
  return reason;
}

}  // namespace rdopt::problems
