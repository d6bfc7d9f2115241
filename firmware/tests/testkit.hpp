// A framework-free test kit: the firmware's test cases are written once against it and run both
// under GoogleTest on the host (gtest_cases.cpp) and semihosted on the emulated Cortex-M7
// (qemu/runner.cpp). No allocation, no exceptions, no printf: a failure is formatted into a fixed
// buffer and handed to the runner's report function.
#pragma once

#include <cstddef>
#include <cstdint>

namespace tiki::fw::test {

// A fixed-size text buffer (truncates silently).
class Text {
 public:
  Text& operator<<(const char* s) {
    while (s != nullptr && *s != '\0' && n_ + 1 < sizeof buf_) buf_[n_++] = *s++;
    buf_[n_] = '\0';
    return *this;
  }
  Text& operator<<(long long v) {
    char tmp[24];
    int k = 0;
    unsigned long long u = v < 0 ? 0ULL - static_cast<unsigned long long>(v)
                                 : static_cast<unsigned long long>(v);
    do {
      tmp[k++] = static_cast<char>('0' + static_cast<int>(u % 10U));
      u /= 10U;
    } while (u != 0 && k < 22);
    if (v < 0) tmp[k++] = '-';
    char out[24];
    for (int i = 0; i < k; ++i) out[i] = tmp[k - 1 - i];
    out[k] = '\0';
    return *this << static_cast<const char*>(out);
  }
  Text& operator<<(double v) {  // 4 decimals
    if (v != v) return *this << "nan";
    if (v > 9e15 || v < -9e15) return *this << (v < 0 ? "-huge" : "huge");
    if (v < 0) {
      *this << "-";
      v = -v;
    }
    const auto scaled = static_cast<long long>(v * 10000.0 + 0.5);
    *this << static_cast<long long>(scaled / 10000) << ".";
    const long long frac = scaled % 10000;
    for (long long d = 1000; d > frac && d > 1; d /= 10) *this << "0";
    return *this << frac;
  }
  const char* c_str() const { return buf_; }

 private:
  char buf_[256] = {};
  std::size_t n_ = 0;
};

class Context {
 public:
  using Report = void (*)(const char* file, int line, const char* message);
  explicit Context(Report report) : report_(report) {}

  bool check(bool ok, const char* expr, const char* file, int line) {
    if (!ok) {
      Text t;
      t << "CHECK(" << expr << ") failed";
      fail(file, line, t);
    }
    return ok;
  }
  bool eq(long long a, long long b, const char* ea, const char* eb, const char* file, int line) {
    if (a != b) {
      Text t;
      t << ea << " == " << eb << " failed: " << a << " vs " << b;
      fail(file, line, t);
    }
    return a == b;
  }
  bool near(double a, double b, double tol, const char* ea, const char* eb, const char* file,
            int line) {
    const double d = a > b ? a - b : b - a;
    const bool ok = d <= tol;  // false for NaN
    if (!ok) {
      Text t;
      t << ea << " ~= " << eb << " failed: " << a << " vs " << b << " (tolerance " << tol << ")";
      fail(file, line, t);
    }
    return ok;
  }
  // A measured value the runner prints (and GoogleTest records as a property).
  void measure(const char* what, double value) const;
  void note(const Text& t) const;
  int failures() const { return failures_; }

 private:
  void fail(const char* file, int line, const Text& t) {
    ++failures_;
    report_(file, line, t.c_str());
  }
  Report report_;
  int failures_ = 0;
};

struct Case {
  const char* suite;
  const char* name;
  void (*run)(Context& ctx);
};

extern const Case kProtocolCases[];
extern const int kProtocolCaseCount;
extern const Case kCoreCases[];
extern const int kCoreCaseCount;

// Provided by each runner: prints "measured: <what> <value>" its own way.
void print_measure(const char* what, double value);
void print_note(const char* text);

inline void Context::measure(const char* what, double value) const { print_measure(what, value); }
inline void Context::note(const Text& t) const { print_note(t.c_str()); }

}  // namespace tiki::fw::test

#define FW_CHECK(cond) ctx.check(static_cast<bool>(cond), #cond, __FILE__, __LINE__)
#define FW_CHECK_EQ(a, b) \
  ctx.eq(static_cast<long long>(a), static_cast<long long>(b), #a, #b, __FILE__, __LINE__)
#define FW_CHECK_NEAR(a, b, tol)                                                               \
  ctx.near(static_cast<double>(a), static_cast<double>(b), static_cast<double>(tol), #a, #b, \
           __FILE__, __LINE__)
// Ends the case when the check fails (what follows would only add noise).
#define FW_REQUIRE(cond) \
  if (!FW_CHECK(cond)) return
