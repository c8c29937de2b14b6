#pragma once
/// \file exact_sign.hpp
/// (private) The exact sign of a polynomial with integer coefficients in input doubles: a
/// floating-point evaluation with a running error bound decides it when it can, exact
/// rational arithmetic (Boost.Multiprecision) otherwise.

#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>

#include <boost/multiprecision/cpp_int.hpp>

namespace isopeel::verify::detail {

// Expression templates off: the expressions below return by value from generic lambdas whose
// return type would otherwise be a template referring to their locals.
using Rational = boost::multiprecision::number<boost::multiprecision::cpp_rational_backend,
                                               boost::multiprecision::et_off>;
using BigInteger = boost::multiprecision::number<boost::multiprecision::cpp_int_backend<>,
                                                 boost::multiprecision::et_off>;

/// A double v with a bound e on its distance to the exact value of the expression it was
/// computed for: |exact − v| ≤ e. Each operation adds the rounding error of its result
/// (≤ u·|result| for round-to-nearest, u = 2⁻⁵³) and, for a product, the underflow losses (≤ η
/// = 2⁻¹⁰⁷⁴ for each of the result and the three error products, bounded by 4η) to the
/// propagated errors (first-order terms and their product, so the bound is not first-order
/// only). The bound's own evaluation rounds at most 9 times (each by a factor ≥ 1 − u), so it
/// is multiplied by 1 + 16u, and (1 − u)⁹(1 + 16u) > 1 keeps it an upper bound (a running
/// error analysis, Higham, Accuracy and Stability of Numerical Algorithms, §3.3). Sums and
/// differences of doubles do not underflow. Any overflow makes v or e non-finite, and the
/// sign undecided.
struct Filtered {
  double v = 0.0;
  double e = 0.0;

  Filtered() = default;
  /// An input double (exact) or a small integer (exact when |x| < 2⁵³).
  explicit Filtered(double x) : v(x) {}
  explicit Filtered(long x) : v(static_cast<double>(x)) {}

  static constexpr double kUnit = std::numeric_limits<double>::epsilon() / 2.0;
  static constexpr double kUnderflow = std::numeric_limits<double>::denorm_min();
  static constexpr double kRoundUp = 1.0 + 16.0 * kUnit;

  friend Filtered operator+(const Filtered& a, const Filtered& b) {
    Filtered r;
    r.v = a.v + b.v;
    r.e = (a.e + b.e + kUnit * std::abs(r.v)) * kRoundUp;
    return r;
  }
  friend Filtered operator-(const Filtered& a, const Filtered& b) {
    Filtered r;
    r.v = a.v - b.v;
    r.e = (a.e + b.e + kUnit * std::abs(r.v)) * kRoundUp;
    return r;
  }
  friend Filtered operator*(const Filtered& a, const Filtered& b) {
    Filtered r;
    r.v = a.v * b.v;
    r.e = (std::abs(a.v) * b.e + std::abs(b.v) * a.e + a.e * b.e + kUnit * std::abs(r.v) +
           4.0 * kUnderflow) *
          kRoundUp;
    return r;
  }
  /// Whether the sign of the exact value is known: |v| > e, both finite.
  [[nodiscard]] bool decided() const {
    return std::isfinite(v) && std::isfinite(e) && std::abs(v) > e;
  }
  [[nodiscard]] int sign() const { return v > 0.0 ? 1 : -1; }
};

/// The exact rational value of a double.
inline Rational to_rational(double x) {
  if (x == 0.0) return Rational(0);
  int exponent = 0;
  const double mantissa = std::frexp(x, &exponent);  // x = mantissa · 2^exponent, |m| ∈ [½, 1)
  constexpr int kDigits = std::numeric_limits<double>::digits;
  const auto integer = static_cast<long long>(std::ldexp(mantissa, kDigits));  // exact
  exponent -= kDigits;
  BigInteger numerator(integer);
  if (exponent >= 0) return Rational(numerator << exponent);
  return Rational(numerator, BigInteger(1) << -exponent);
}

/// Conversions used by the expression templates: T(double) and T(long) for both types.
template <class T>
T lift(double x) {
  if constexpr (std::is_same_v<T, Rational>) {
    return to_rational(x);
  } else {
    return T(x);
  }
}
template <class T>
T lift_integer(long x) {
  if constexpr (std::is_same_v<T, Rational>) {
    return Rational(x);
  } else {
    return T(x);
  }
}

/// How many signs needed the exact evaluation (for tests and the bench; per thread).
inline thread_local std::size_t exact_evaluations = 0;

/// The exact sign (−1, 0, 1) of `expression`, a generic callable `[&](auto type)` that, with
/// T = decltype(type)::type (given as std::type_identity<T>), returns a T computing one polynomial
/// with +, − and × from lift<T> of input doubles and lift_integer<T> of small integers: Filtered
/// first, Rational when the filter cannot decide.
template <class Expression>
int exact_sign(const Expression& expression) {
  // A type tag rather than a template lambda: cppcheck 2.10 cannot parse `[&]<class T>()`.
  const Filtered filtered = expression(std::type_identity<Filtered>{});
  if (filtered.decided()) return filtered.sign();
  ++exact_evaluations;
  const Rational exact = expression(std::type_identity<Rational>{});
  return exact > 0 ? 1 : (exact < 0 ? -1 : 0);
}

}  // namespace isopeel::verify::detail
