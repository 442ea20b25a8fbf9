// Stationary pieces of the workspace border for n > 6 cables (issue 7): the first-order (KKT)
// conditions of the tension margin m(X) = min over the IK variety at X of max_j v_j, with k of the
// constraints active (k = n - 5: the arcs of the paper; k < n - 5: the pieces where the min-max is
// reached with fewer cables at T, "stationary pieces").
//
//   KktFamily<n, k>   v_j = sign[j] * limit_residual(limits[j], q) (<= 0 inside), all at 0.
//                     Unknowns u = (q[3n], x, y, mu[2n + 6], lam[k - 1]);
//                     lambda_1 = 1 - sum(lam), lambda_{j+1} = lam[j] (the multipliers of
//                     min s s.t. v_j(q) <= s, IK(q, X) = 0: they sum to 1).
//                     Residuals f = (IK residuals (2n + 6), v_j (k),
//                                    scale * (sum_j lambda_j grad_q v_j + J_q^T mu) (3n)).
//                     N = 5n + 7 + k unknowns, M = N - 1 equations: a curve in (q, x, y, mu, lam).
//                     `scale` (default 1) multiplies the stationarity rows only (same zeros); the
//                     tracer uses T [N], which makes them O(1) for tension constraints.
//                     For k = n - 5 it is the arc system BorderSystem<n, n - 5> (x, y free)
//                     augmented by the stationarity rows, so an enclosure of its zero encloses
//                     the multipliers lambda: their signs along an arc can be proven.
//   KktFixed<n, k>    the family with one pose coordinate fixed (`axis` 0: x fixed at `value`,
//                     1: y fixed): square, N = M = KktFamily::M; unknowns u without that
//                     coordinate. expand(w) -> u, reduce(u) -> w.
//   KktEvent<n, k>    the family with one more equation, x and y free (square): either one
//                     multiplier lambda_{zero + 1} = 0 (`zero` >= 0: where the piece meets one with
//                     k - 1 cables), or one more constraint at its bound, sign_extra *
//                     limit_residual(extra, q) = 0 (`zero` < 0: where it meets one with k + 1).
//   kkt_lambdas(u)    the k multipliers lambda_j from u, in any scalar.
//   kkt_start(fam, q, x, y)  the double u at (q, x, y) with (mu, lam) from the least-squares
//                     solution of the stationarity rows (3n equations, 2n + 5 + k unknowns:
//                     square for k = n - 5, overdetermined below, exact only on the piece);
//                     `residual` gets the stationarity residual left.
//
// Stationarity is cheap per cable: q_i enters only cable i's terms (CdprModel::cable_terms), so
// grad_{q_i} (mu . IK) is one evaluation of those terms in Dual<T, 3>; with T = Dual<double, N>
// (nested) the Jacobian of the whole family still comes from the dual type, and the family works
// for double, Interval, MpfrInterval and Dual<> alike. The second-order condition (the reduced
// Hessian of the Lagrangian on the tangent of the active set within the variety, (n - 6) - (k - 1)
// dimensional) is the q-block of the Jacobian of the stationarity rows: see kkt_reduced_hessian.
#pragma once

#include <Eigen/Core>
#include <Eigen/QR>
#include <array>
#include <cmath>

#include "catena/interval/dual.hpp"
#include "catena/interval/jacobian.hpp"
#include "catena/robots/model.hpp"

namespace catena {

template <int n, int k, class T>
std::array<T, k> kkt_lambdas_of(const T* lam) {
  std::array<T, k> l;
  T first = T(1.0);
  for (int j = 1; j < k; ++j) {
    l[j] = lam[j - 1];
    first = first - lam[j - 1];
  }
  l[0] = first;
  return l;
}

// The 2n + 6 IK residuals, the k constraint values and the 3n stationarity rows at (q, x, y, z)
// with multipliers mu (2n + 6) and lambda (k). f points to 2n + 6 + k + 3n scalars.
template <int n, int k, class T>
void kkt_residuals(const CdprModel& model, const std::array<Limit, k>& limits, const std::array<double, k>& sign,
                   double scale, const T* q, const T& x, const T& y, const T& z, const T* mu,
                   const std::array<T, k>& lambda, T* f) {
  constexpr int R = 2 * n + 6;
  model.ik_residuals(q, x, y, z, f);
  for (int j = 0; j < k; ++j) f[R + j] = model.limit_residual(limits[j], q) * sign[j];
  T* st = f + R + k;
  using D = Dual<T, 3>;
  const double s = 1.0 / model.weight();
  for (int i = 0; i < n; ++i) {
    const D Fx = D::variable(q[3 * i], 0), Fz = D::variable(q[3 * i + 1], 1), L0 = D::variable(q[3 * i + 2], 2);
    D t[8];
    model.cable_terms(i, Fx, Fz, L0, D(x), D(y), D(z), t);
    // mu . (cable i's share of the IK residuals): rows 2i, 2i + 1 and the scaled equilibrium rows.
    D l = t[0] * D(mu[2 * i]) + t[1] * D(mu[2 * i + 1]);
    for (int r = 0; r < 6; ++r) l = l + t[2 + r] * D(mu[2 * n + r] * s);
    for (int j = 0; j < k; ++j) {
      if (limits[j].cable != i) continue;
      std::array<D, 3 * n> qd;  // the limit residuals read q by index: only cable i's entries vary
      for (int u = 0; u < 3 * n; ++u) qd[u] = D(q[u]);
      qd[3 * i] = Fx;
      qd[3 * i + 1] = Fz;
      qd[3 * i + 2] = L0;
      l = l + model.limit_residual(limits[j], qd.data()) * D(lambda[j] * sign[j]);
    }
    for (int c = 0; c < 3; ++c) st[3 * i + c] = l.v[c] * scale;
  }
}

template <int n, int k>
struct KktFamily {
  static_assert(k >= 1 && k <= n - 5, "KktFamily: 1 <= k <= n - 5 active constraints");
  static constexpr int Q = 3 * n, R = 2 * n + 6, L = k - 1;
  static constexpr int N = Q + 2 + R + L, M = N - 1;
  static constexpr int X = Q, Y = Q + 1, MU = Q + 2, LAM = Q + 2 + R;

  const CdprModel* model = nullptr;
  std::array<Limit, k> limits{};
  std::array<double, k> sign{};
  double z = 0.0;
  double scale = 1.0;  // of the stationarity rows

  template <class T>
  void operator()(const std::array<T, N>& u, std::array<T, M>& f) const {
    const std::array<T, k> lambda = kkt_lambdas_of<n, k>(u.data() + LAM);
    kkt_residuals<n, k>(*model, limits, sign, scale, u.data(), u[X], u[Y], T(z), u.data() + MU, lambda, f.data());
  }
};

template <int n, int k, class T>
std::array<T, k> kkt_lambdas(const std::array<T, KktFamily<n, k>::N>& u) {
  return kkt_lambdas_of<n, k>(u.data() + KktFamily<n, k>::LAM);
}

template <int n, int k>
struct KktFixed {
  using Family = KktFamily<n, k>;
  static constexpr int N = Family::M, M = Family::M;
  Family fam;
  int axis = 0;        // 0: x fixed, 1: y fixed
  double value = 0.0;  // its value

  int pose_index() const { return axis == 0 ? Family::X : Family::Y; }
  template <class T>
  std::array<T, Family::N> expand(const std::array<T, N>& w) const {
    std::array<T, Family::N> u;
    const int p = pose_index();
    for (int i = 0, j = 0; i < Family::N; ++i) u[i] = i == p ? T(value) : w[j++];
    return u;
  }
  std::array<double, N> reduce(const std::array<double, Family::N>& u) const {
    std::array<double, N> w;
    const int p = pose_index();
    for (int i = 0, j = 0; i < Family::N; ++i)
      if (i != p) w[j++] = u[i];
    return w;
  }
  template <class T>
  void operator()(const std::array<T, N>& w, std::array<T, M>& f) const {
    fam(expand(w), f);
  }
};

template <int n, int k>
struct KktEvent {
  using Family = KktFamily<n, k>;
  static constexpr int N = Family::N, M = Family::N;
  Family fam;
  int zero = -1;          // >= 0: lambda_{zero + 1} = 0
  Limit extra{};          // zero < 0: this constraint at its bound
  double sign_extra = 1.0;

  template <class T>
  void operator()(const std::array<T, N>& u, std::array<T, M>& f) const {
    std::array<T, Family::M> g;
    fam(u, g);
    for (int r = 0; r < Family::M; ++r) f[r] = g[r];
    if (zero >= 0)
      f[M - 1] = kkt_lambdas<n, k>(u)[zero];
    else
      f[M - 1] = fam.model->limit_residual(extra, u.data()) * sign_extra;
  }
};

// u at (q, x, y) with the least-squares multipliers (see the header comment).
template <int n, int k>
std::array<double, KktFamily<n, k>::N> kkt_start(const KktFamily<n, k>& fam, const double* q, double x, double y,
                                                 double* residual = nullptr) {
  using F = KktFamily<n, k>;
  std::array<double, F::N> u{};
  for (int i = 0; i < F::Q; ++i) u[i] = q[i];
  u[F::X] = x;
  u[F::Y] = y;
  // The stationarity rows are linear in (mu, lam): column c is the change of the rows when that
  // multiplier goes from 0 to 1, and the constant part is the rows at mu = 0, lam = 0.
  std::array<double, F::M> f0, f1;
  fam(u, f0);
  constexpr int C = F::R + F::L, S = F::R + k;
  Eigen::Matrix<double, F::Q, C> A;
  Eigen::Matrix<double, F::Q, 1> b;
  for (int r = 0; r < F::Q; ++r) b(r) = -f0[S + r];
  for (int c = 0; c < C; ++c) {
    std::array<double, F::N> e = u;
    e[F::MU + c] = 1.0;
    fam(e, f1);
    for (int r = 0; r < F::Q; ++r) A(r, c) = f1[S + r] - f0[S + r];
  }
  const Eigen::Matrix<double, C, 1> m = A.colPivHouseholderQr().solve(b);
  for (int c = 0; c < C; ++c) u[F::MU + c] = m(c);
  if (residual) *residual = (A * m - b).template lpNorm<Eigen::Infinity>();
  return u;
}

// The second-order condition at a point u of the family: Z spans the directions dq with
// J_q dq = 0 (the variety at fixed pose) and grad v_j . dq = grad v_1 . dq (the active set stays
// level), (n - 6) - (k - 1) of them; the reduced Hessian Z^T H Z of the Lagrangian
// (sum lambda_j v_j + mu . IK, its q-block from the Jacobian of the stationarity rows, divided by
// scale). Returns its smallest eigenvalue (in the units of Z orthonormal in q), NaN when the
// tangent does not have the expected dimension. Floating point only.
template <int n, int k>
double kkt_reduced_hessian_min(const KktFamily<n, k>& fam, const std::array<double, KktFamily<n, k>::N>& u) {
  using F = KktFamily<n, k>;
  constexpr int Q = F::Q, R = F::R, D = n - 5 - k;
  static_assert(D == 1 || D == 2, "a tangent of dimension 1 or 2 (k < n - 5, n <= 8)");
  Eigen::Matrix<double, F::M, 1> f;
  Eigen::Matrix<double, F::M, F::N> J;
  evaluate_with_jacobian(fam, u, f, J);
  // Constraints on dq: R IK rows, k - 1 level rows.
  Eigen::Matrix<double, R + k - 1, Q> A;
  A.template topRows<R>() = J.template block<R, Q>(0, 0);
  for (int j = 1; j < k; ++j) A.row(R + j - 1) = J.block(R + j, 0, 1, Q) - J.block(R, 0, 1, Q);
  Eigen::ColPivHouseholderQR<Eigen::Matrix<double, Q, R + k - 1>> qr(A.transpose());
  if (qr.rank() != R + k - 1) return NAN;
  const Eigen::Matrix<double, Q, Q> Qm = qr.householderQ();
  const Eigen::Matrix<double, Q, D> Z = Qm.template rightCols<D>();
  Eigen::Matrix<double, Q, Q> H = J.template block<Q, Q>(R + k, 0) / fam.scale;
  H = 0.5 * (H + H.transpose()).eval();
  const Eigen::Matrix<double, D, D> Hr = Z.transpose() * H * Z;
  if constexpr (D == 1) {
    return Hr(0, 0);
  } else {
    const double tr = Hr.trace(), det = Hr.determinant();
    return 0.5 * tr - std::sqrt(std::max(0.25 * tr * tr - det, 0.0));
  }
}

}  // namespace catena
