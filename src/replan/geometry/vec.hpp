#pragma once
// A point or vector of compile-time dimension D, stored by value (no heap, trivially
// copyable): 2 for the research worlds, 7 for the arm.
#include <array>
#include <cmath>
#include <cstddef>

namespace replan {

template <int D>
struct Vec {
  static_assert(D > 0, "dimension must be positive");
  static constexpr int dim = D;
  std::array<double, D> x{};

  constexpr double& operator[](int i) { return x[static_cast<std::size_t>(i)]; }
  constexpr double operator[](int i) const { return x[static_cast<std::size_t>(i)]; }
  bool operator==(const Vec&) const = default;

  constexpr Vec& operator+=(const Vec& o) {
    for (int i = 0; i < D; ++i) (*this)[i] += o[i];
    return *this;
  }
  constexpr Vec& operator-=(const Vec& o) {
    for (int i = 0; i < D; ++i) (*this)[i] -= o[i];
    return *this;
  }
  constexpr Vec& operator*=(double s) {
    for (int i = 0; i < D; ++i) (*this)[i] *= s;
    return *this;
  }
  friend constexpr Vec operator+(Vec a, const Vec& b) { return a += b; }
  friend constexpr Vec operator-(Vec a, const Vec& b) { return a -= b; }
  friend constexpr Vec operator*(Vec a, double s) { return a *= s; }
  friend constexpr Vec operator*(double s, Vec a) { return a *= s; }
};

using Vec2 = Vec<2>;

template <int D>
constexpr double dot(const Vec<D>& a, const Vec<D>& b) {
  double s = 0.0;
  for (int i = 0; i < D; ++i) s += a[i] * b[i];
  return s;
}
template <int D>
constexpr double squared_norm(const Vec<D>& a) {
  return dot(a, a);
}
template <int D>
double norm(const Vec<D>& a) {
  return std::sqrt(squared_norm(a));
}
template <int D>
constexpr double squared_distance(const Vec<D>& a, const Vec<D>& b) {
  double s = 0.0;
  for (int i = 0; i < D; ++i) {
    const double d = a[i] - b[i];
    s += d * d;
  }
  return s;
}
template <int D>
double distance(const Vec<D>& a, const Vec<D>& b) {
  return std::sqrt(squared_distance(a, b));
}
// The point a fraction t of the way from a to b.
template <int D>
constexpr Vec<D> lerp(const Vec<D>& a, const Vec<D>& b, double t) {
  Vec<D> r;
  for (int i = 0; i < D; ++i) r[i] = a[i] + t * (b[i] - a[i]);
  return r;
}

}  // namespace replan
