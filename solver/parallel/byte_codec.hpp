// Binary records: what jobs and replies travel as between the worker
// processes and what run stores keep (native byte order: the processes are
// forks of one program, and a store is read back by the same build).
//
// A struct's record is its field list, `fields(visitor, object)`, a free
// function beside the struct (found by argument-dependent lookup) naming
// every field once:
//
//   template <class V, class T> requires same_as<remove_const_t<T>, Foo>
//   void fields(V& v, T& foo) { v(foo.a, foo.b, foo.c); }
//
// Encoder (writing) and Decoder (reading) visit the same list, so they cannot
// disagree; FieldCount and member_count let a test check that a list names
// every member. Built in: bool, integers, enums, double, std::string,
// std::optional, std::chrono durations and steady_clock time points,
// std::vector, std::pair and Eigen::VectorXd.
#pragma once

#include <Eigen/Core>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace rdopt::solver {

/// Appends and reads little binary records.
class ByteWriter {
 public:
  void i64(long long v) { raw(&v, sizeof v); }
  void f64(double v) { raw(&v, sizeof v); }
  void str(const std::string& s) {
    i64(static_cast<long long>(s.size()));
    out_ += s;
  }
  void f64s(const double* v, std::size_t n) {
    i64(static_cast<long long>(n));
    raw(v, n * sizeof(double));
  }
  std::string& bytes() { return out_; }

 private:
  void raw(const void* p, std::size_t n) {
    if (n > 0) out_.append(static_cast<const char*>(p), n);  // an empty vector's data() may be null
  }
  std::string out_;
};

class ByteReader {
 public:
  explicit ByteReader(const std::string& in) : in_(in) {}
  long long i64() { return get<long long>(); }
  double f64() { return get<double>(); }
  std::string str();
  std::vector<double> f64s();
  /// A count of items of at least `item_bytes` each that the rest can hold
  /// (a corrupt count throws instead of allocating).
  std::size_t count(std::size_t item_bytes);
  bool at_end() const { return pos_ >= in_.size(); }

 private:
  template <typename T>
  T get();
  const std::string& in_;
  std::size_t pos_ = 0;
};

namespace codec_detail {
template <class T>
struct is_optional : std::false_type {};
template <class T>
struct is_optional<std::optional<T>> : std::true_type {};
template <class T>
struct is_vector : std::false_type {};
template <class T, class A>
struct is_vector<std::vector<T, A>> : std::true_type {};
template <class T>
struct is_pair : std::false_type {};
template <class A, class B>
struct is_pair<std::pair<A, B>> : std::true_type {};
template <class T>
struct is_duration : std::false_type {};
template <class R, class P>
struct is_duration<std::chrono::duration<R, P>> : std::true_type {};
using TimePoint = std::chrono::steady_clock::time_point;
}  // namespace codec_detail

class Encoder {
 public:
  template <class... Ts>
  Encoder& operator()(const Ts&... xs) {
    (write(xs), ...);
    return *this;
  }
  std::string& bytes() { return w_.bytes(); }

 private:
  template <class T>
  void write(const T& x) {
    using namespace codec_detail;
    if constexpr (std::is_same_v<T, bool>) {
      w_.i64(x ? 1 : 0);
    } else if constexpr (std::is_enum_v<T> || std::is_integral_v<T>) {
      w_.i64(static_cast<long long>(x));
    } else if constexpr (std::is_same_v<T, double>) {
      w_.f64(x);
    } else if constexpr (std::is_same_v<T, std::string>) {
      w_.str(x);
    } else if constexpr (std::is_same_v<T, Eigen::VectorXd>) {
      w_.f64s(x.data(), static_cast<std::size_t>(x.size()));
    } else if constexpr (is_optional<T>::value) {
      write(x.has_value());
      if (x) write(*x);
    } else if constexpr (is_duration<T>::value) {
      write(x.count());
    } else if constexpr (std::is_same_v<T, TimePoint>) {
      write(x.time_since_epoch());
    } else if constexpr (is_vector<T>::value) {
      w_.i64(static_cast<long long>(x.size()));
      for (const auto& e : x) write(e);
    } else if constexpr (is_pair<T>::value) {
      write(x.first);
      write(x.second);
    } else {
      fields(*this, x);
    }
  }
  ByteWriter w_;
};

class Decoder {
 public:
  explicit Decoder(const std::string& in) : r_(in) {}
  template <class... Ts>
  Decoder& operator()(Ts&... xs) {
    (read(xs), ...);
    return *this;
  }
  bool at_end() const { return r_.at_end(); }

 private:
  template <class T>
  void read(T& x) {
    using namespace codec_detail;
    if constexpr (std::is_same_v<T, bool>) {
      x = r_.i64() != 0;
    } else if constexpr (std::is_enum_v<T> || std::is_integral_v<T>) {
      x = static_cast<T>(r_.i64());
    } else if constexpr (std::is_same_v<T, double>) {
      x = r_.f64();
    } else if constexpr (std::is_same_v<T, std::string>) {
      x = r_.str();
    } else if constexpr (std::is_same_v<T, Eigen::VectorXd>) {
      const std::vector<double> v = r_.f64s();
      x = Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
    } else if constexpr (is_optional<T>::value) {
      bool present = false;
      read(present);
      x.reset();
      if (present) read(x.emplace());
    } else if constexpr (is_duration<T>::value) {
      typename T::rep count{};
      read(count);
      x = T(count);
    } else if constexpr (std::is_same_v<T, TimePoint>) {
      TimePoint::duration d{};
      read(d);
      x = TimePoint(d);
    } else if constexpr (is_vector<T>::value) {
      x.assign(r_.count(sizeof(long long)), {});
      for (auto& e : x) read(e);
    } else if constexpr (is_pair<T>::value) {
      read(x.first);
      read(x.second);
    } else {
      fields(*this, x);
    }
  }
  ByteReader r_;
};

/// Counts the fields a field list names.
struct FieldCount {
  std::size_t n = 0;
  template <class... Ts>
  FieldCount& operator()(const Ts&...) {
    n += sizeof...(Ts);
    return *this;
  }
};

namespace codec_detail {
struct AnyField {
  template <class T>
  operator T() const;
};
}  // namespace codec_detail

/// The number of members of an aggregate T (the longest brace list that
/// initialises it), for checking a field list against its struct.
template <class T, class... A>
constexpr std::size_t member_count() {
  if constexpr (requires { T{A{}..., codec_detail::AnyField{}}; }) {
    return member_count<T, A..., codec_detail::AnyField>();
  } else {
    return sizeof...(A);
  }
}

/// x's record.
template <class T>
std::string encode_record(const T& x) {
  Encoder e;
  e(x);
  return std::move(e.bytes());
}
/// The record `bytes` read back; throws std::runtime_error if it is
/// truncated or longer than T's record.
template <class T>
T decode_record(const std::string& bytes) {
  T x{};
  Decoder d(bytes);
  d(x);
  if (!d.at_end()) throw std::runtime_error("decode_record: trailing bytes");
  return x;
}

}  // namespace rdopt::solver
