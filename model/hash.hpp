// Hashes of bytes that are the same with every compiler and standard library
// (std::hash is not). 64-bit FNV-1a (Fowler, Noll, Vo): seeds derived from
// text, the content hash of a problem's files, the checksum of stored
// evaluations. SHA-256 (FIPS 180-4): where a collision must not happen, as
// the key of a stored evaluation, which stands for the whole job.
#pragma once

#include <array>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace rdopt::model {

class Fnv1a {
 public:
  constexpr Fnv1a& update(std::string_view bytes) {
    for (const char c : bytes) {
      h_ ^= static_cast<unsigned char>(c);
      h_ *= 0x100000001b3ULL;
    }
    return *this;
  }
  constexpr std::uint64_t value() const { return h_; }
  /// 16 lower-case hex digits.
  std::string hex() const { return to_hex(h_); }

  static std::string to_hex(std::uint64_t h) {
    char out[17];
    std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(h));
    return out;
  }

 private:
  std::uint64_t h_ = 0xcbf29ce484222325ULL;
};

constexpr std::uint64_t fnv1a(std::string_view bytes) { return Fnv1a().update(bytes).value(); }

/// The 32-byte SHA-256 digest of `bytes`.
std::array<unsigned char, 32> sha256(std::string_view bytes);

}  // namespace rdopt::model
