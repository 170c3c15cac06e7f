// Little binary records: what jobs and replies travel as between the worker
// processes and what run stores keep (native byte order: the processes are
// forks of one program, and a store is read back by the same build).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace rdopt::solver {

/// Appends and reads little binary records (native byte order: the pool's
/// processes are forks of one program).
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
  void raw(const void* p, std::size_t n) { out_.append(static_cast<const char*>(p), n); }
  std::string out_;
};

class ByteReader {
 public:
  explicit ByteReader(const std::string& in) : in_(in) {}
  long long i64() { return get<long long>(); }
  double f64() { return get<double>(); }
  std::string str();
  std::vector<double> f64s();
  bool at_end() const { return pos_ >= in_.size(); }

 private:
  template <typename T>
  T get();
  const std::string& in_;
  std::size_t pos_ = 0;
};

}  // namespace rdopt::solver
