// Small fixed-size vectors for particle positions and velocities.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>

namespace undex {

/// A D-component vector of doubles with the few operations the solver needs.
template <int D>
struct Vec {
  std::array<double, D> c{};

  constexpr double& operator[](int k) { return c[static_cast<std::size_t>(k)]; }
  constexpr double operator[](int k) const { return c[static_cast<std::size_t>(k)]; }

  constexpr Vec& operator+=(const Vec& o) {
    for (int k = 0; k < D; ++k) (*this)[k] += o[k];
    return *this;
  }
  constexpr Vec& operator-=(const Vec& o) {
    for (int k = 0; k < D; ++k) (*this)[k] -= o[k];
    return *this;
  }
  constexpr Vec& operator*=(double s) {
    for (int k = 0; k < D; ++k) (*this)[k] *= s;
    return *this;
  }
};

template <int D>
constexpr Vec<D> operator+(Vec<D> a, const Vec<D>& b) {
  return a += b;
}
template <int D>
constexpr Vec<D> operator-(Vec<D> a, const Vec<D>& b) {
  return a -= b;
}
template <int D>
constexpr Vec<D> operator*(double s, Vec<D> a) {
  return a *= s;
}
template <int D>
constexpr double dot(const Vec<D>& a, const Vec<D>& b) {
  double s = 0.0;
  for (int k = 0; k < D; ++k) s += a[k] * b[k];
  return s;
}
template <int D>
constexpr double norm2(const Vec<D>& a) {
  return dot(a, a);
}
template <int D>
inline double norm(const Vec<D>& a) {
  return std::sqrt(norm2(a));
}

}  // namespace undex
