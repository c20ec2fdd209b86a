// Forward-mode automatic differentiation with a fixed number of partials. The fitter evaluates
// the residual of one point with Dual<N> to get the residual and its gradient with respect to the
// N free parameters in one pass; tests check the gradients against central differences.
#pragma once

#include <cmath>

#include <Eigen/Core>

namespace sfc::superquadric::detail {

template <int N>
struct Dual {
  using Gradient = Eigen::Matrix<double, N, 1>;
  double v = 0;
  Gradient g = Gradient::Zero();

  Dual() = default;
  Dual(double value) : v(value) {}  // NOLINT: constants mix freely with duals
  Dual(double value, const Gradient& gradient) : v(value), g(gradient) {}
  static Dual variable(double value, int index) {
    Dual d(value);
    d.g[index] = 1;
    return d;
  }

  Dual& operator+=(const Dual& o) { v += o.v; g += o.g; return *this; }
  Dual& operator-=(const Dual& o) { v -= o.v; g -= o.g; return *this; }
  Dual& operator*=(const Dual& o) { g = g * o.v + o.g * v; v *= o.v; return *this; }
  Dual& operator/=(const Dual& o) { const double inv = 1 / o.v; g = (g - o.g * (v * inv)) * inv; v *= inv; return *this; }
};

template <int N> Dual<N> operator+(Dual<N> a, const Dual<N>& b) { return a += b; }
template <int N> Dual<N> operator-(Dual<N> a, const Dual<N>& b) { return a -= b; }
template <int N> Dual<N> operator*(Dual<N> a, const Dual<N>& b) { return a *= b; }
template <int N> Dual<N> operator/(Dual<N> a, const Dual<N>& b) { return a /= b; }
template <int N> Dual<N> operator+(Dual<N> a, double b) { a.v += b; return a; }
template <int N> Dual<N> operator+(double b, Dual<N> a) { a.v += b; return a; }
template <int N> Dual<N> operator-(Dual<N> a, double b) { a.v -= b; return a; }
template <int N> Dual<N> operator-(double b, const Dual<N>& a) { return Dual<N>(b - a.v, -a.g); }
template <int N> Dual<N> operator*(Dual<N> a, double b) { a.v *= b; a.g *= b; return a; }
template <int N> Dual<N> operator*(double b, Dual<N> a) { a.v *= b; a.g *= b; return a; }
template <int N> Dual<N> operator/(Dual<N> a, double b) { a.v /= b; a.g /= b; return a; }
template <int N> Dual<N> operator/(double b, const Dual<N>& a) { const double q = b / a.v; return Dual<N>(q, a.g * (-q / a.v)); }
template <int N> Dual<N> operator-(const Dual<N>& a) { return Dual<N>(-a.v, -a.g); }

template <int N> bool operator<(const Dual<N>& a, const Dual<N>& b) { return a.v < b.v; }
template <int N> bool operator>(const Dual<N>& a, const Dual<N>& b) { return a.v > b.v; }

template <int N> Dual<N> sqrt(const Dual<N>& a) { const double s = std::sqrt(a.v); return Dual<N>(s, a.g * (0.5 / s)); }
template <int N> Dual<N> exp(const Dual<N>& a) { const double e = std::exp(a.v); return Dual<N>(e, a.g * e); }
template <int N> Dual<N> log(const Dual<N>& a) { return Dual<N>(std::log(a.v), a.g / a.v); }
template <int N> Dual<N> log1p(const Dual<N>& a) { return Dual<N>(std::log1p(a.v), a.g / (1 + a.v)); }
template <int N> Dual<N> sin(const Dual<N>& a) { return Dual<N>(std::sin(a.v), a.g * std::cos(a.v)); }
template <int N> Dual<N> cos(const Dual<N>& a) { return Dual<N>(std::cos(a.v), a.g * -std::sin(a.v)); }
template <int N> Dual<N> abs(const Dual<N>& a) { return a.v < 0 ? -a : a; }
template <int N> Dual<N> atan2(const Dual<N>& y, const Dual<N>& x) {
  const double r2 = x.v * x.v + y.v * y.v;
  return Dual<N>(std::atan2(y.v, x.v), (y.g * x.v - x.g * y.v) / r2);
}

inline double value(double x) { return x; }
template <int N> double value(const Dual<N>& x) { return x.v; }

}  // namespace sfc::superquadric::detail
