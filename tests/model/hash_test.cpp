// The hashes against published vectors and, for SHA-256, against coreutils'
// sha256sum on every length around the padding's block boundaries.
#include "rdopt/model/hash.hpp"

#include <cstdio>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

namespace rdopt::model {
namespace {

std::string hex(const std::array<unsigned char, 32>& d) {
  std::string s;
  char b[3];
  for (unsigned char c : d) std::snprintf(b, sizeof b, "%02x", c), s += b;
  return s;
}

// FIPS 180-4's examples (NIST's "SHA256.pdf" and "SHA2_Additional.pdf").
TEST(Sha256, GivesTheStandardsExampleDigests) {
  EXPECT_EQ(hex(sha256("abc")), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(hex(sha256("")), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(hex(sha256("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq")),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(hex(sha256(std::string(1000000, 'a'))), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256, AgreesWithSha256sumAtEveryLengthAroundABlock) {
  const std::string file = ::testing::TempDir() + "/rdopt_sha256_input";
  for (std::size_t n : {1, 54, 55, 56, 57, 63, 64, 65, 119, 120, 127, 128, 129, 1000}) {
    std::string bytes;
    for (std::size_t i = 0; i < n; ++i) bytes += static_cast<char>((i * 131 + n) % 256);
    std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
    FILE* p = ::popen(("sha256sum " + file).c_str(), "r");
    ASSERT_NE(p, nullptr);
    char out[65] = {};
    ASSERT_EQ(std::fread(out, 1, 64, p), 64u);
    ::pclose(p);
    EXPECT_EQ(hex(sha256(bytes)), std::string(out)) << n << " bytes";
  }
}

// The FNV-1a authors' test values for 64-bit FNV-1a.
TEST(Fnv1a, GivesThePublishedValues) {
  EXPECT_EQ(fnv1a(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(fnv1a("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(fnv1a("foobar"), 0x85944171f73967e8ULL);
}

}  // namespace
}  // namespace rdopt::model
