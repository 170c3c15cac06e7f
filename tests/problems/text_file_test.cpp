#include "rdopt/problems/text_file.hpp"

#include <gtest/gtest.h>
#include <zlib.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace rdopt::problems {
namespace {

namespace fs = std::filesystem;

// `text` as a gzip stream, by zlib's own deflate (independent of the reader's inflate).
std::string gzipped(const std::string& text) {
  z_stream z{};
  EXPECT_EQ(deflateInit2(&z, 9, Z_DEFLATED, 16 + MAX_WBITS, 8, Z_DEFAULT_STRATEGY), Z_OK);
  std::string out(deflateBound(&z, text.size()) + 32, '\0');
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(text.data()));
  z.avail_in = static_cast<uInt>(text.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = static_cast<uInt>(out.size());
  EXPECT_EQ(deflate(&z, Z_FINISH), Z_STREAM_END);
  out.resize(z.total_out);
  deflateEnd(&z);
  return out;
}

fs::path write(const std::string& name, const std::string& bytes) {
  const fs::path p = fs::temp_directory_path() / ("rdopt-text-file-" + name);
  std::ofstream(p, std::ios::binary) << bytes;
  return p;
}

std::string message(const fs::path& p, std::uintmax_t max) {
  try {
    read_result_file(p, max);
  } catch (const FileError& e) {
    return e.what();
  }
  return "";
}

TEST(ReadResultFile, GzipDataIsReadUncompressedAndPlainTextAsItIs) {
  std::string text;
  for (int i = 0; i < 5000; ++i) text += "{\"e_task\": " + std::to_string(i * 0.001) + "},\n";
  EXPECT_EQ(read_result_file(write("plain.json", text), 1 << 20), text);
  const std::string gz = gzipped(text);
  ASSERT_LT(gz.size(), text.size() / 3);
  // By its magic bytes, whatever its name.
  EXPECT_EQ(read_result_file(write("front.json.gz", gz), 1 << 20), text);
  EXPECT_EQ(read_result_file(write("front-no-suffix", gz), 1 << 20), text);
}

TEST(ReadResultFile, DamagedOrOversizedGzipIsRefusedWithOneLine) {
  std::string text;  // varied, so that a flipped byte changes what it decodes to
  for (int i = 0; i < 20000; ++i) text += std::to_string(i * 7919 % 10007) + ",";
  const std::string gz = gzipped(text);
  EXPECT_NE(message(write("cut.gz", gz.substr(0, gz.size() / 2)), 1 << 20).find("not valid gzip data"),
            std::string::npos);
  std::string flipped = gz;
  flipped[gz.size() / 2] ^= 0x55;
  EXPECT_NE(message(write("flipped.gz", flipped), 1 << 20).find("not valid gzip data"), std::string::npos);
  EXPECT_NE(message(write("trailing.gz", gz + "junk"), 1 << 20).find("data after the gzip stream"), std::string::npos);
  // A small file that inflates past the limit (a "zip bomb") stops at it.
  ASSERT_GT(text.size(), 50000u);
  EXPECT_NE(message(write("bomb.gz", gz), 50000).find("once uncompressed"), std::string::npos);
}

}  // namespace
}  // namespace rdopt::problems
