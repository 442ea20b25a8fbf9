// The model's residual systems, in the form of interval/jacobian.hpp: static constexpr int M, N
// and a templated operator()(const std::array<T, N>& x, std::array<T, M>& f). Their Jacobians
// come from the dual type (evaluate_with_jacobian); they hold a pointer to a CdprModel that must
// outlive them. Templated on the number of cables n (the tests instantiate 6 and 8).
//
//   IkSystem<n>          x = q (3n), f = IK residuals (2n + 6) at the fixed position C.
//                        Square for n = 6.
//   IkFixedSystem<n, k>  the IK at C with the unstrained lengths of k cables fixed (runtime list
//                        `fixed`, increasing, values `L0`): x = q without those k L0 entries (N = 3n - k),
//                        f = the 2n + 6 IK residuals. Square for k = n - 6: the paper's way to a
//                        particular IK solution and its moves with a pair of fixed L0 (n = 8).
//                        expand(x) -> q (3n), reduce(q) -> x.
//   IkSliceFamily<n, k>  the same IK with the position's x and y as two more unknowns, last
//                        (N = 3n - k + 2, M = 2n + 6, k = n - 6): the family of a paving cell.
//   BorderSystem<n, k>   k leading constraints (Limit: tension / length / altitude of cable j)
//                        with F = k - (n - 6) free pose coordinates:
//                        x = (q, free coordinates), N = 3n + F, M = 2n + 6 + k;
//                        f = (IK residuals, the k limit residuals in the order given).
//                        F = 0: the pose is fixed; F = 1: `free_axis` (0: x, 1: y) is free and the
//                        other coordinate fixed at C; F = 2: x then y are free.
//                        n = 6: k = 1 is the paper's arc system S_j^k (19 x 19), k = 2 the
//                        end-point system (20 x 20); n = 8, k = 3: a border point (25 x 25).
//   SingularSystem<n>    x = (q, v, free coordinate): IK(q, X) = 0, J_q(q, X) v = 0, c . v = 1,
//                        N = M = 6n + 1 for n = 6 (37 x 37). J_q v is computed inside operator()
//                        by evaluating the IK residuals with Dual<T, 1> seeded along v, so that the
//                        outer Jacobian through Dual<T, N> (nested duals) still works.
//   FoldEndSystem<n>     x = (q, v, x, y): the singular-point equations with one constraint `lim`
//                        at its bound, x and y free (38 x 38 for n = 6): where a singular curve
//                        leaves the workspace, i.e. where the arc of `lim` touches the fold.
//                        Solved by Newton (tracer) and proven by Krawczyk (verify), so it has no
//                        hessian_row_bounds.
// Pose coordinates of a BorderSystem / SingularSystem that are not free are read from C.
//
// Each system also has hessian_row_bounds(X, d, out): out_r >= sum_jk d_j d_k |d2 f_r / dx_j dx_k|
// over the box X, from per-cable nested duals (robots/hessian_bound.hpp); the Kantorovich test
// uses it for gamma instead of nested duals over all N unknowns.
#pragma once

#include <array>
#include <cassert>
#include <stdexcept>

#include "catena/interval/dual.hpp"
#include "catena/robots/hessian_bound.hpp"
#include "catena/robots/model.hpp"

namespace catena {

template <int n>
struct IkSystem {
  static constexpr int N = 3 * n;
  static constexpr int M = 2 * n + 6;

  const CdprModel* model = nullptr;
  Eigen::Vector3d C = Eigen::Vector3d::Zero();

  IkSystem() = default;
  IkSystem(const CdprModel& m, const Eigen::Vector3d& c) : model(&m), C(c) {
    if (m.n() != n) throw std::invalid_argument("IkSystem: the model's cable count differs");
  }

  template <class T>
  void operator()(const std::array<T, N>& x, std::array<T, M>& f) const {
    model->ik_residuals(x.data(), T(C.x()), T(C.y()), T(C.z()), f.data());
  }

  void hessian_row_bounds(const std::array<Interval, N>& X, const std::array<double, N>& d,
                          std::array<double, M>& out) const {
    ik_hessian_rows(*model, [&](int i) {
      return cable_hessian_rows(*model, i, {X[3 * i], X[3 * i + 1], X[3 * i + 2], Interval(C.x()),
                                            Interval(C.y()), Interval(C.z())},
                                {d[3 * i], d[3 * i + 1], d[3 * i + 2], 0.0, 0.0, 0.0});
    }, out.data());
  }
};

template <int n, int k>
struct IkFixedSystem {
  static_assert(k >= 0 && k <= n, "IkFixedSystem: 0 <= k <= n fixed lengths");
  static constexpr int N = 3 * n - k;
  static constexpr int M = 2 * n + 6;

  const CdprModel* model = nullptr;
  Eigen::Vector3d C = Eigen::Vector3d::Zero();
  std::array<int, k> fixed{};    // 0-based cables, strictly increasing
  std::array<double, k> L0{};    // their unstrained lengths [m]

  IkFixedSystem() = default;
  IkFixedSystem(const CdprModel& m, const Eigen::Vector3d& c, const std::array<int, k>& cables,
                const std::array<double, k>& lengths)
      : model(&m), C(c), fixed(cables), L0(lengths) {
    if (m.n() != n) throw std::invalid_argument("IkFixedSystem: the model's cable count differs");
    for (int j = 0; j < k; ++j)
      if (cables[j] < 0 || cables[j] >= n || (j > 0 && cables[j] <= cables[j - 1]))
        throw std::invalid_argument("IkFixedSystem: fixed cables must be increasing, in [0, n)");
  }

  // Index in q (3n) of unknown u of x (N), and the reverse (-1 for a fixed entry).
  int q_index(int u) const {
    int qi = u;
    for (int j = 0; j < k; ++j)
      if (qi >= 3 * fixed[j] + 2) ++qi;
    return qi;
  }
  template <class T>
  std::array<T, 3 * n> expand(const std::array<T, N>& x) const {
    std::array<T, 3 * n> q;
    for (int i = 0, u = 0, j = 0; i < 3 * n; ++i) {
      if (j < k && i == 3 * fixed[j] + 2) {
        q[i] = T(L0[j++]);
      } else {
        q[i] = x[u++];
      }
    }
    return q;
  }
  template <class T>
  std::array<T, N> reduce(const std::array<T, 3 * n>& q) const {
    std::array<T, N> x;
    for (int i = 0, u = 0, j = 0; i < 3 * n; ++i) {
      if (j < k && i == 3 * fixed[j] + 2) {
        ++j;
      } else {
        x[u++] = q[i];
      }
    }
    return x;
  }

  template <class T>
  void operator()(const std::array<T, N>& x, std::array<T, M>& f) const {
    const std::array<T, 3 * n> q = expand(x);
    model->ik_residuals(q.data(), T(C.x()), T(C.y()), T(C.z()), f.data());
  }

  void hessian_row_bounds(const std::array<Interval, N>& X, const std::array<double, N>& d,
                          std::array<double, M>& out) const {
    const std::array<Interval, 3 * n> q = expand(X);
    std::array<double, 3 * n> w{};  // 0 for the fixed lengths
    for (int u = 0; u < N; ++u) w[q_index(u)] = d[u];
    ik_hessian_rows(*model, [&](int i) {
      return cable_hessian_rows(*model, i, {q[3 * i], q[3 * i + 1], q[3 * i + 2], Interval(C.x()),
                                            Interval(C.y()), Interval(C.z())},
                                {w[3 * i], w[3 * i + 1], w[3 * i + 2], 0.0, 0.0, 0.0});
    }, out.data());
  }
};

// The IK over a slice: x = (u, x, y), u the unknowns of IkFixedSystem<n, k> (q without the k
// fixed lengths), then the position's x and y (z from C): N = 3n - k + 2, M = 2n + 6. The
// family of a paving cell (solvers/parametric_krawczyk.hpp: the parameters are the last two).
template <int n, int k>
struct IkSliceFamily {
  static constexpr int N = 3 * n - k + 2;
  static constexpr int M = 2 * n + 6;
  static_assert(N == M + 2, "IkSliceFamily: k = n - 6 fixed lengths make the IK square in u");

  IkFixedSystem<n, k> ik;

  IkSliceFamily() = default;
  IkSliceFamily(const CdprModel& m, double z, const std::array<int, k>& cables, const std::array<double, k>& lengths)
      : ik(m, Eigen::Vector3d(0.0, 0.0, z), cables, lengths) {}

  template <class T>
  void operator()(const std::array<T, N>& x, std::array<T, M>& f) const {
    std::array<T, N - 2> u;
    for (int i = 0; i < N - 2; ++i) u[i] = x[i];
    const std::array<T, 3 * n> q = ik.expand(u);
    ik.model->ik_residuals(q.data(), x[N - 2], x[N - 1], T(ik.C.z()), f.data());
  }

  void hessian_row_bounds(const std::array<Interval, N>& X, const std::array<double, N>& d,
                          std::array<double, M>& out) const {
    std::array<Interval, N - 2> U;
    for (int i = 0; i < N - 2; ++i) U[i] = X[i];
    const std::array<Interval, 3 * n> q = ik.expand(U);
    std::array<double, 3 * n> w{};  // 0 for the fixed lengths
    for (int u = 0; u < N - 2; ++u) w[ik.q_index(u)] = d[u];
    const Interval z(ik.C.z());
    ik_hessian_rows(*ik.model, [&](int i) {
      return cable_hessian_rows(*ik.model, i, {q[3 * i], q[3 * i + 1], q[3 * i + 2], X[N - 2], X[N - 1], z},
                                {w[3 * i], w[3 * i + 1], w[3 * i + 2], d[N - 2], d[N - 1], 0.0});
    }, out.data());
  }
};

template <int n, int k>
struct BorderSystem {
  static constexpr int F = k - (n - 6);  // free pose coordinates
  static_assert(F >= 0 && F <= 2, "BorderSystem: k - (n - 6) must be 0, 1 or 2");
  static constexpr int N = 3 * n + F;
  static constexpr int M = 2 * n + 6 + k;

  const CdprModel* model = nullptr;
  std::array<Limit, k> limits{};
  Eigen::Vector3d C = Eigen::Vector3d::Zero();  // the fixed coordinates (z always)
  int free_axis = 0;                            // F = 1: 0 -> x free, 1 -> y free

  BorderSystem() = default;
  BorderSystem(const CdprModel& m, const std::array<Limit, k>& lim, const Eigen::Vector3d& c,
               int axis = 0)
      : model(&m), limits(lim), C(c), free_axis(axis) {
    if (m.n() != n) throw std::invalid_argument("BorderSystem: the model's cable count differs");
    if (axis != 0 && axis != 1) throw std::invalid_argument("BorderSystem: free_axis is 0 or 1");
  }

  // The platform position encoded by x (free coordinates after q).
  template <class T>
  std::array<T, 3> position(const std::array<T, N>& x) const {
    std::array<T, 3> p = {T(C.x()), T(C.y()), T(C.z())};
    if constexpr (F == 1) p[free_axis] = x[3 * n];
    if constexpr (F == 2) {
      p[0] = x[3 * n];
      p[1] = x[3 * n + 1];
    }
    return p;
  }

  template <class T>
  void operator()(const std::array<T, N>& x, std::array<T, M>& f) const {
    const std::array<T, 3> p = position(x);
    model->ik_residuals(x.data(), p[0], p[1], p[2], f.data());
    for (int j = 0; j < k; ++j) f[2 * n + 6 + j] = model->limit_residual(limits[j], x.data());
  }

  void hessian_row_bounds(const std::array<Interval, N>& X, const std::array<double, N>& d,
                          std::array<double, M>& out) const {
    const std::array<Interval, 3> p = position(X);
    std::array<double, 3> wp = {0.0, 0.0, 0.0};
    if constexpr (F == 1) wp[free_axis] = d[3 * n];
    if constexpr (F == 2) wp = {d[3 * n], d[3 * n + 1], 0.0};
    ik_hessian_rows(*model, [&](int i) {
      return cable_hessian_rows(*model, i, {X[3 * i], X[3 * i + 1], X[3 * i + 2], p[0], p[1], p[2]},
                                {d[3 * i], d[3 * i + 1], d[3 * i + 2], wp[0], wp[1], wp[2]});
    }, out.data());
    for (int j = 0; j < k; ++j) {
      const int c = limits[j].cable;
      out[2 * n + 6 + j] = limit_hessian_row(*model, limits[j], {X[3 * c], X[3 * c + 1], X[3 * c + 2]},
                                             {d[3 * c], d[3 * c + 1], d[3 * c + 2]});
    }
  }
};

// The equations of a singular point, shared by SingularSystem and verify/'s singular curves:
// f[0, K) = IK(q, X), f[K, 2K) = J_q(q, X) v, f[2K] = c . v - 1, with K = 2n + 6 = 3n rows.
// J_q v is the derivative of the IK residuals along v: one evaluation with Dual<T, 1> seeded by v,
// so the outer Jacobian (Dual<T, N> over this) still comes from the dual type.
template <int n, class T>
void singular_residuals(const CdprModel& model, const T* q, const T* v, const T& x, const T& y,
                        const T& z, const double* c, T* f) {
  static_assert(n == 6, "the singular-point system is square for 6 cables only");
  constexpr int Q = 3 * n, K = 2 * n + 6;
  using D = Dual<T, 1>;
  std::array<D, Q> qd;
  for (int i = 0; i < Q; ++i) {
    qd[i] = D(q[i]);
    qd[i].v[0] = v[i];
  }
  std::array<D, K> fd;
  model.ik_residuals(qd.data(), D(x), D(y), D(z), fd.data());
  for (int i = 0; i < K; ++i) {
    f[i] = fd[i].a;
    f[K + i] = fd[i].v[0];
  }
  T cv = T(-1.0);
  for (int i = 0; i < Q; ++i) cv = cv + c[i] * v[i];
  f[2 * K] = cv;
}

template <int n>
struct SingularSystem {
  static_assert(n == 6, "SingularSystem: the IK must be square (n = 6)");
  static constexpr int Q = 3 * n;
  static constexpr int N = 2 * Q + 1;
  static constexpr int M = (2 * n + 6) + Q + 1;

  const CdprModel* model = nullptr;
  Eigen::Vector3d C = Eigen::Vector3d::Zero();
  int free_axis = 0;    // 0 -> x free, 1 -> y free
  std::array<double, Q> c{};  // normalisation c . v = 1 (e.g. v at the previous point)

  SingularSystem() = default;
  SingularSystem(const CdprModel& m, const Eigen::Vector3d& pos, int axis,
                 const std::array<double, Q>& normal)
      : model(&m), C(pos), free_axis(axis), c(normal) {
    if (m.n() != n) throw std::invalid_argument("SingularSystem: the model's cable count differs");
    if (axis != 0 && axis != 1) throw std::invalid_argument("SingularSystem: free_axis is 0 or 1");
  }

  template <class T>
  std::array<T, 3> position(const std::array<T, N>& x) const {
    std::array<T, 3> p = {T(C.x()), T(C.y()), T(C.z())};
    p[free_axis] = x[2 * Q];
    return p;
  }

  template <class T>
  void operator()(const std::array<T, N>& x, std::array<T, M>& f) const {
    const std::array<T, 3> p = position(x);
    singular_residuals<n>(*model, x.data(), x.data() + Q, p[0], p[1], p[2], c.data(), f.data());
  }

  // Rows [0, K): the IK; [K, 2K): J_q v; the last row (c . v = 1) is linear.
  void hessian_row_bounds(const std::array<Interval, N>& X, const std::array<double, N>& d,
                          std::array<double, M>& out) const {
    constexpr int K = 2 * n + 6;
    const std::array<Interval, 3> p = position(X);
    std::array<double, 3> wp = {0.0, 0.0, 0.0};
    wp[free_axis] = d[2 * Q];
    std::array<std::array<double, 16>, n> rows;
    for (int i = 0; i < n; ++i)
      rows[i] = singular_hessian_rows(
          *model, i,
          {X[3 * i], X[3 * i + 1], X[3 * i + 2], X[Q + 3 * i], X[Q + 3 * i + 1], X[Q + 3 * i + 2], p[0],
           p[1], p[2]},
          {d[3 * i], d[3 * i + 1], d[3 * i + 2], d[Q + 3 * i], d[Q + 3 * i + 1], d[Q + 3 * i + 2], wp[0],
           wp[1], wp[2]});
    for (int half = 0; half < 2; ++half)
      ik_hessian_rows(*model, [&](int i) {
        std::array<double, 8> t;
        for (int r = 0; r < 8; ++r) t[r] = rows[i][8 * half + r];
        return t;
      }, out.data() + K * half);
    out[2 * K] = 0.0;
  }
};

template <int n>
struct FoldEndSystem {
  static constexpr int Q = 3 * n;
  static constexpr int N = 2 * Q + 2;
  static constexpr int M = (2 * n + 6) + Q + 2;
  static constexpr int X = 2 * Q, Y = 2 * Q + 1;

  const CdprModel* model = nullptr;
  Limit lim{};
  double z = 0.0;
  std::array<double, Q> c{};  // normalisation c . v = 1

  template <class T>
  void operator()(const std::array<T, N>& x, std::array<T, M>& f) const {
    singular_residuals<n>(*model, x.data(), x.data() + Q, x[X], x[Y], T(z), c.data(), f.data());
    f[M - 1] = model->limit_residual(lim, x.data());
  }
};

}  // namespace catena
