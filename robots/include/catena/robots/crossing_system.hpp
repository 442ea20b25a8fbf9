// The crossing of two border arcs on different IK sheets (the paper's point M): one pose (x, y)
// carrying two IK solutions qa and qb, each with its arc's n - 5 leading constraints at their
// bounds. A square system of 6n + 2 equations (38 for 6 cables, 50 for 8):
//
//   u = (qa, qb, x, y);
//   f = (IK(qa, x, y), the leading constraints of arc a on qa,
//        IK(qb, x, y), the leading constraints of arc b on qb).
//
// Written from the model's ik_residuals and limit_residual, for every scalar: the tracers find
// and certify crossings on it, verify proves them again on it.
#pragma once

#include <array>

#include "catena/interval/interval.hpp"
#include "catena/robots/hessian_bound.hpp"
#include "catena/robots/model.hpp"

namespace catena {

template <int n>
struct CrossingSystem {
  static constexpr int K = n - 5;          // leading constraints of an arc
  static constexpr int Q = 3 * n;          // IK unknowns of one solution
  static constexpr int S = 2 * n + 6 + K;  // rows per solution
  static constexpr int N = 2 * Q + 2;
  static constexpr int M = 2 * S;
  static_assert(M == N, "CrossingSystem: square for every n");
  static constexpr int X = 2 * Q, Y = 2 * Q + 1;

  const CdprModel* model = nullptr;
  std::array<Limit, K> limits_a{}, limits_b{};
  double z = 0.0;

  template <class T>
  void operator()(const std::array<T, N>& u, std::array<T, M>& f) const {
    model->ik_residuals(u.data(), u[X], u[Y], T(z), f.data());
    for (int j = 0; j < K; ++j) f[2 * n + 6 + j] = model->limit_residual(limits_a[j], u.data());
    model->ik_residuals(u.data() + Q, u[X], u[Y], T(z), f.data() + S);
    for (int j = 0; j < K; ++j) f[S + 2 * n + 6 + j] = model->limit_residual(limits_b[j], u.data() + Q);
  }

  // out_r >= sum_jk d_j d_k |d2 f_r / du_j du_k| over U (hessian_bound.hpp): per cable of each
  // solution, with x and y free and z a constant.
  void hessian_row_bounds(const std::array<Interval, N>& U, const std::array<double, N>& d,
                          std::array<double, M>& out) const {
    for (int s = 0; s < 2; ++s) {
      const int o = s * Q;
      ik_hessian_rows(*model, [&](int i) {
        return cable_hessian_rows(*model, i, {U[o + 3 * i], U[o + 3 * i + 1], U[o + 3 * i + 2], U[X], U[Y], Interval(z)},
                                  {d[o + 3 * i], d[o + 3 * i + 1], d[o + 3 * i + 2], d[X], d[Y], 0.0});
      }, out.data() + s * S);
      const std::array<Limit, K>& lim = s == 0 ? limits_a : limits_b;
      for (int j = 0; j < K; ++j) {
        const int c = lim[j].cable;
        out[s * S + 2 * n + 6 + j] = limit_hessian_row(*model, lim[j], {U[o + 3 * c], U[o + 3 * c + 1], U[o + 3 * c + 2]},
                                                       {d[o + 3 * c], d[o + 3 * c + 1], d[o + 3 * c + 2]});
      }
    }
  }
};

}  // namespace catena
