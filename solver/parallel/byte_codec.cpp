#include "solver/parallel/byte_codec.hpp"

#include <cstring>
#include <stdexcept>

namespace rdopt::solver {

std::string ByteReader::str() {
  const auto n = static_cast<std::size_t>(i64());
  if (pos_ + n > in_.size()) throw std::runtime_error("ByteReader: truncated record");
  std::string s = in_.substr(pos_, n);
  pos_ += n;
  return s;
}

std::vector<double> ByteReader::f64s() {
  const auto n = static_cast<std::size_t>(i64());
  if (pos_ + n * sizeof(double) > in_.size()) throw std::runtime_error("ByteReader: truncated record");
  std::vector<double> v(n);
  std::memcpy(v.data(), in_.data() + pos_, n * sizeof(double));
  pos_ += n * sizeof(double);
  return v;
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
