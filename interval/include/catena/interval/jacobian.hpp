// Values and Jacobians of templated systems, through the dual type.
//
// A system is a type with `static constexpr int M` equations, `N` unknowns and a templated
//   template <class T> void operator()(const std::array<T, N>& x, std::array<T, M>& f) const;
// written once with the model's equations. Evaluating it with Dual<T, N> gives f and J = df/dx
// in any scalar T (double, Interval, MpfrInterval), and with nested duals their derivatives.
#pragma once

#include <Eigen/Core>
#include <array>

#include "catena/interval/dual.hpp"
#include "catena/interval/eigen.hpp"

namespace catena {

template <class S>
concept System = requires {
  { S::M } -> std::convertible_to<int>;
  { S::N } -> std::convertible_to<int>;
};

template <class S, class T>
using SysVector = std::array<T, S::N>;

template <class S, class T>
std::array<T, S::M> evaluate(const S& sys, const std::array<T, S::N>& x) {
  std::array<T, S::M> f;
  sys(x, f);
  return f;
}

// f(x) and J(x) in scalar T.
template <class S, class T>
void evaluate_with_jacobian(const S& sys, const std::array<T, S::N>& x, Eigen::Matrix<T, S::M, 1>& f,
                            Eigen::Matrix<T, S::M, S::N>& J) {
  using D = Dual<T, S::N>;
  std::array<D, S::N> xd;
  for (int k = 0; k < S::N; ++k) xd[k] = D::variable(x[k], k);
  std::array<D, S::M> fd;
  sys(xd, fd);
  for (int i = 0; i < S::M; ++i) {
    f(i) = fd[i].a;
    for (int k = 0; k < S::N; ++k) J(i, k) = fd[i].v[k];
  }
}

template <class T, int N>
std::array<T, N> to_array(const Eigen::Matrix<T, N, 1>& v) {
  std::array<T, N> a;
  for (int k = 0; k < N; ++k) a[k] = v(k);
  return a;
}
template <class T, std::size_t N>
Eigen::Matrix<T, int(N), 1> to_vector(const std::array<T, N>& a) {
  Eigen::Matrix<T, int(N), 1> v;
  for (int k = 0; k < int(N); ++k) v(k) = a[k];
  return v;
}

}  // namespace catena
