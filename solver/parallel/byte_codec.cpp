#include "rdopt/solver/parallel/byte_codec.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace rdopt::solver {

std::string ByteReader::str() {
  const std::size_t n = count(1);
  std::string s = in_.substr(pos_, n);
  pos_ += n;
  return s;
}

std::vector<double> ByteReader::f64s() {
  const std::size_t n = count(sizeof(double));
  std::vector<double> v(n);
  if (n > 0) std::memcpy(v.data(), in_.data() + pos_, n * sizeof(double));  // v.data() may be null for n = 0
  pos_ += n * sizeof(double);
  return v;
}

std::size_t ByteReader::count(std::size_t item_bytes) {
  const long long n = i64();
  if (n < 0 || static_cast<unsigned long long>(n) > (in_.size() - pos_) / std::max<std::size_t>(item_bytes, 1)) {
    throw std::runtime_error("ByteReader: truncated record");
  }
  return static_cast<std::size_t>(n);
}

template <typename T>
T ByteReader::get() {
  if (pos_ + sizeof(T) > in_.size()) throw std::runtime_error("ByteReader: truncated record");
  T v;
  std::memcpy(&v, in_.data() + pos_, sizeof(T));
  pos_ += sizeof(T);
  return v;
}

template long long ByteReader::get<long long>();
template double ByteReader::get<double>();

}  // namespace rdopt::solver
