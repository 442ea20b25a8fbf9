// More than 6 cables: the tension margin (Ipopt over the IK variety), its KKT multipliers, the IK
// with n - 6 fixed unstrained lengths and the certified particular solution (redundant.hpp).
#include "catena/robots/redundant.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "catena/robots/ideal.hpp"
#include "catena/robots/ik.hpp"
#include "catena/robots/systems.hpp"
#include "catena/solvers/box.hpp"
#include "catena/solvers/krawczyk.hpp"
#include "catena/solvers/newton.hpp"
#include "minmax.hpp"

namespace catena {

namespace {

// The squared tension of cable i that the margin bounds, in any scalar.
template <class T>
T tension_sq(const CdprModel& m, LimitKind kind, int i, const T& Fx, const T& Fz, const T& L0) {
  if (kind == LimitKind::tension_a) return tension_a_sq(Fx, Fz, L0, m.cable[i].w);
  return tension_b_sq(Fx, Fz);
}

void check_kind(LimitKind kind) {
  if (kind != LimitKind::tension_a && kind != LimitKind::tension_b)
    throw std::invalid_argument("the tension margin bounds tension_b or tension_a");
}

// Variable scales: forces in platform weights, lengths in metres (the NLP works in p = q / d).
double scale_of(const CdprModel& m, int k) { return k % 3 == 2 ? 1.0 : m.weight(); }

// A start for the margin: the ideal min-max cables, or, where no nonnegative ideal tensions
// exist (a pose outside the ideal workspace may be inside the sagging one), straight cables with
// the least-norm ideal tensions clamped to a small positive value.
std::vector<double> margin_start(const CdprModel& m, const Eigen::Vector3d& C) {
  if (ideal_margin(m, C).ok) return ideal_ik(m, C);
  const Eigen::MatrixXd W = ideal_wrench_matrix(m, C);
  Eigen::Matrix<double, 6, 1> rhs;
  rhs << -m.f_ext, -m.m_ext;
  const Eigen::VectorXd t = W.completeOrthogonalDecomposition().solve(rhs);
  return ideal_q(m, C, t.cwiseMax(0.05 * m.weight() / m.n()));
}

template <int n>
TensionMargin margin_n(const CdprModel& m, const Eigen::Vector3d& C, const TensionMarginOptions& opt) {
  constexpr int Q = 3 * n, K = 2 * n + 6;
  TensionMargin out;
  check_kind(opt.tension);
  const double W = m.weight(), W2 = W * W;
  std::vector<double> q0 = opt.q0;
  try {
    if (q0.empty()) q0 = margin_start(m, C);
    if (int(q0.size()) != Q) throw std::invalid_argument("tension_margin: q0 must have 3n entries");
    q0 = solve_ik_from(m, C, q0).q;  // onto the variety (minimum-norm Gauss-Newton)
  } catch (const PoseOutsideWorkspace& e) {
    out.status = e.what();
    return out;
  }
  const IkSystem<n> sys(m, C);
  auto to_q = [&](const double* z) {
    std::array<double, Q> q;
    for (int k = 0; k < Q; ++k) q[k] = z[k] * scale_of(m, k);
    return q;
  };

  detail::MinMaxProblem p;
  p.nz = Q + 1;
  p.ng = K + n;
  p.tolerance = opt.tolerance;
  p.max_iterations = opt.max_iterations;
  p.z_lo.assign(p.nz, -1e19);
  p.z_hi.assign(p.nz, 1e19);
  for (int i = 0; i < n; ++i) {
    p.z_lo[3 * i] = 1e-9;      // Fx > 0: a cable cannot push
    p.z_lo[3 * i + 2] = 1e-6;  // L0 > 0
  }
  p.z_lo[Q] = 0.0;
  p.g_lo.assign(p.ng, 0.0);
  p.g_hi.assign(p.ng, 0.0);
  for (int i = 0; i < n; ++i) p.g_lo[K + i] = -1e19;  // t_i^2 / W^2 - s <= 0
  p.g = [&](const double* z, double* g) {
    const auto f = evaluate(sys, to_q(z));
    for (int k = 0; k < K; ++k) g[k] = f[k];
    const auto q = to_q(z);
    for (int i = 0; i < n; ++i)
      g[K + i] = tension_sq(m, opt.tension, i, q[3 * i], q[3 * i + 1], q[3 * i + 2]) / W2 - z[Q];
  };
  p.jac = [&](const double* z, double* J) {
    Eigen::Matrix<double, K, 1> f;
    Eigen::Matrix<double, K, Q> Jq;
    evaluate_with_jacobian(sys, to_q(z), f, Jq);
    std::fill(J, J + p.ng * p.nz, 0.0);
    for (int k = 0; k < K; ++k)
      for (int j = 0; j < Q; ++j) J[k * p.nz + j] = Jq(k, j) * scale_of(m, j);
    using D = Dual<double, 3>;
    for (int i = 0; i < n; ++i) {
      const D Fx = D::variable(z[3 * i] * W, 0), Fz = D::variable(z[3 * i + 1] * W, 1),
              L0 = D::variable(z[3 * i + 2], 2);
      const D t = tension_sq(m, opt.tension, i, Fx, Fz, L0);
      double* row = J + (K + i) * p.nz;
      for (int c = 0; c < 3; ++c) row[3 * i + c] = t.v[c] * scale_of(m, c) / W2;
      row[Q] = -1.0;
    }
  };
  // Exact Hessian: the cable residuals and tensions couple only the three unknowns of one cable;
  // the equilibrium rows are linear in q (the pose is fixed). Per cable, the 6 entries of the
  // lower triangle of its 3 x 3 block, from nested duals of the model in the scaled unknowns.
  for (int i = 0; i < n; ++i)
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b <= a; ++b) {
        p.hess_rows.push_back(3 * i + a);
        p.hess_cols.push_back(3 * i + b);
      }
  p.hess = [&](const double* z, const double* lambda, double* values) {
    using D1 = Dual<double, 3>;
    using D2 = Dual<D1, 3>;
    int e = 0;
    for (int i = 0; i < n; ++i) {
      std::array<D2, 3> u;
      for (int c = 0; c < 3; ++c) u[c] = D2::variable(D1::variable(z[3 * i + c], c), c);
      const D2 Fx = u[0] * W, Fz = u[1] * W, L0 = u[2];
      const CableEnd<D2> end = m.cable_end(i, Fx, Fz, L0);
      const D2 t = tension_sq(m, opt.tension, i, Fx, Fz, L0);
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b <= a; ++b)
          values[e++] = lambda[2 * i] * end.x.v[a].v[b] + lambda[2 * i + 1] * end.z.v[a].v[b] +
                        lambda[K + i] * t.v[a].v[b] / W2;
    }
  };

  std::vector<double> z0(p.nz);
  double s0 = 0.0;
  for (int k = 0; k < Q; ++k) z0[k] = q0[k] / scale_of(m, k);
  for (int i = 0; i < n; ++i)
    s0 = std::max(s0, tension_sq(m, opt.tension, i, q0[3 * i], q0[3 * i + 1], q0[3 * i + 2]) / W2);
  z0[Q] = s0;
  detail::MinMaxResult r = detail::solve_minmax(p, z0);
  out.iterations = r.iterations;
  if (!r.ok) {
    // Near a slack cable (Fx -> 0) the monotone barrier can stall: retry with adaptive mu.
    p.adaptive_mu = true;
    r = detail::solve_minmax(p, z0);
    out.iterations += r.iterations;
  }
  if (!r.ok) {
    out.status = "Ipopt did not converge (" + r.status + ")";
    return out;
  }
  std::vector<double> q(Q);
  for (int k = 0; k < Q; ++k) q[k] = r.z[k] * scale_of(m, k);
  // Polish onto the variety: Ipopt stops at its tolerance, the IK residuals must be ~1e-12.
  try {
    q = solve_ik_from(m, C, q).q;
  } catch (const PoseOutsideWorkspace& e) {
    out.status = std::string("the min-max point does not polish onto the IK: ") + e.what();
    return out;
  }
  out.q = q;
  out.tension.resize(n);
  for (int i = 0; i < n; ++i) {
    out.tension[i] = std::sqrt(tension_sq(m, opt.tension, i, q[3 * i], q[3 * i + 1], q[3 * i + 2]));
    out.margin = std::max(out.margin, out.tension[i]);
  }
  for (int i = 0; i < n; ++i)
    if (out.tension[i] >= (1.0 - opt.active_tolerance) * out.margin) out.active.push_back(i);
  out.multipliers.assign(r.lambda.begin() + K, r.lambda.end());
  out.multipliers_ik.assign(r.lambda.begin(), r.lambda.begin() + K);
  double res = 0.0;
  {
    std::array<double, Q> qa;
    std::copy(q.begin(), q.end(), qa.begin());
    for (double v : evaluate(sys, qa)) res = std::max(res, std::fabs(v));
  }
  out.residual = res;
  out.ok = true;
  out.status = "solved";
  return out;
}

// The stationarity system of min s s.t. t_i^2 / W^2 <= s (i in active), IK(q) = 0, in the
// scaled unknowns p = q / d: rows 0..3n-1 are d/dp_k, row 3n is sum lambda = 1; columns are the
// active lambdas, then the 2n + 6 IK multipliers mu. Templated on the scalar (double over a
// point, Interval over a box of q).
template <int n, class T>
void stationarity_matrix(const CdprModel& m, const std::array<T, 3>& C, const std::vector<T>& q,
                         const std::vector<int>& active, LimitKind kind,
                         std::vector<std::vector<T>>& A) {
  constexpr int Q = 3 * n, K = 2 * n + 6;
  const int na = int(active.size());
  const double W2 = sqr(m.weight());
  A.assign(Q + 1, std::vector<T>(na + K, T(0.0)));
  using D = Dual<T, Q>;
  std::array<D, Q> qd;
  for (int k = 0; k < Q; ++k) qd[k] = D::variable(q[k], k);
  std::array<D, K> f;
  m.ik_residuals(qd.data(), D(C[0]), D(C[1]), D(C[2]), f.data());
  for (int r = 0; r < K; ++r)
    for (int k = 0; k < Q; ++k) A[k][na + r] = f[r].v[k] * scale_of(m, k);
  using D3 = Dual<T, 3>;
  for (int a = 0; a < na; ++a) {
    const int i = active[a];
    const D3 t = tension_sq(m, kind, i, D3::variable(q[3 * i], 0), D3::variable(q[3 * i + 1], 1),
                            D3::variable(q[3 * i + 2], 2));
    for (int c = 0; c < 3; ++c) A[3 * i + c][a] = t.v[c] * (scale_of(m, c) / W2);
    A[Q][a] = T(1.0);
  }
}

void check_active(const CdprModel& m, const std::vector<int>& active) {
  if (active.empty()) throw std::invalid_argument("minmax_multipliers: no active cable");
  for (std::size_t a = 0; a < active.size(); ++a) {
    if (active[a] < 0 || active[a] >= m.n())
      throw std::invalid_argument("minmax_multipliers: cable index out of range");
    for (std::size_t b = 0; b < a; ++b)
      if (active[a] == active[b]) throw std::invalid_argument("minmax_multipliers: repeated cable");
  }
}

template <int n>
MinMaxMultipliers multipliers_n(const CdprModel& m, const Eigen::Vector3d& C, const std::vector<double>& q,
                                const std::vector<int>& active, LimitKind kind) {
  constexpr int Q = 3 * n, K = 2 * n + 6;
  if (int(q.size()) != Q) throw std::invalid_argument("minmax_multipliers: q must have 3n entries");
  std::vector<std::vector<double>> A;
  stationarity_matrix<n, double>(m, {C.x(), C.y(), C.z()}, q, active, kind, A);
  const int na = int(active.size());
  Eigen::MatrixXd M(Q + 1, na + K);
  for (int r = 0; r <= Q; ++r)
    for (int c = 0; c < na + K; ++c) M(r, c) = A[r][c];
  Eigen::VectorXd b = Eigen::VectorXd::Zero(Q + 1);
  b(Q) = 1.0;
  const Eigen::VectorXd x = M.completeOrthogonalDecomposition().solve(b);
  MinMaxMultipliers out;
  out.lambda.assign(x.data(), x.data() + na);
  out.mu.assign(x.data() + na, x.data() + na + K);
  out.residual = (M * x - b).lpNorm<Eigen::Infinity>();
  out.ok = x.allFinite();
  return out;
}

template <int n>
CertifiedMultipliers certified_multipliers_n(const CdprModel& m, const std::array<Interval, 3>& C,
                                             const std::vector<Interval>& qbox,
                                             const std::vector<int>& active, LimitKind kind) {
  constexpr int Q = 3 * n, N = Q + 1;
  CertifiedMultipliers out;
  if (int(qbox.size()) != Q) throw std::invalid_argument("certified_minmax_multipliers: 3n intervals");
  if (int(active.size()) != n - 5) {
    out.status = "the stationarity system is square only with n - 5 active cables";
    return out;
  }
  std::vector<std::vector<Interval>> Av;
  stationarity_matrix<n, Interval>(m, C, qbox, active, kind, Av);
  IMat<Interval, N, N> A;
  for (int r = 0; r < N; ++r)
    for (int c = 0; c < N; ++c) A[r][c] = Av[r][c];
  for (int r = 0; r < N; ++r)
    for (int c = 0; c < N; ++c)
      if (!std::isfinite(A[r][c].lo()) || !std::isfinite(A[r][c].hi())) {
        out.status = "the stationarity matrix is unbounded over the box";
        return out;
      }
  // Krawczyk for the interval linear system A x = b: with Y ~ mid(A)^-1 and x~ = Y b,
  //   K(X) = x~ - Y (A x~ - b) + (I - Y A)(X - x~);
  // K(X) in the interior of X proves every A in A regular and its solution in K(X).
  const auto Y = approximate_inverse<N>(mid_matrix(A));
  if (!Y) {
    out.status = "singular stationarity matrix";
    return out;
  }
  Eigen::Matrix<double, N, 1> bm = Eigen::Matrix<double, N, 1>::Zero();
  bm(Q) = 1.0;
  const Eigen::Matrix<double, N, 1> xm = *Y * bm;
  Box<Interval, N> xt, r;
  for (int k = 0; k < N; ++k) xt[k] = Interval(xm(k));
  r = times(A, xt);
  r[Q] = r[Q] - Interval(1.0);
  const Box<Interval, N> Yr = times(*Y, r);
  const IMat<Interval, N, N> G = identity_minus(*Y, A);
  if (!(norm_inf_upper(G) < 1.0)) {
    out.status = "no contraction: |I - Y A| >= 1 over the box";
    return out;
  }
  // X = x~ + [-rho, rho] with rho from the contraction: |Y r| / (1 - |G|), inflated.
  double yr = 0.0;
  for (const Interval& v : Yr) yr = std::max(yr, mag(v));
  const double g = norm_inf_upper(G);
  const double rho = 1.1 * yr / (1.0 - g) + 1e-300;
  Box<Interval, N> E, X;
  for (int k = 0; k < N; ++k) {
    E[k] = Interval(-rho, rho);
    X[k] = xt[k] + E[k];
  }
  const Box<Interval, N> GE = times(G, E);
  bool inside = true;
  Box<Interval, N> Kx;
  for (int k = 0; k < N; ++k) {
    Kx[k] = xt[k] - Yr[k] + GE[k];
    inside = inside && interior(Kx[k], X[k]);
  }
  if (!inside) {
    out.status = "the Krawczyk image does not lie inside the box";
    return out;
  }
  out.certified = true;
  out.status = "certified";
  for (int a = 0; a < n - 5; ++a) {
    out.lambda.push_back(Kx[a]);
    out.sign.push_back(Kx[a].lo() > 0.0 ? 1 : Kx[a].hi() < 0.0 ? -1 : 0);
  }
  return out;
}

template <int n>
bool fixed_l0_n(const CdprModel& m, const Eigen::Vector3d& C, const std::vector<int>& fixed,
                const std::vector<double>& L0, std::vector<double>& q) {
  constexpr int k = n - 6;
  if (int(fixed.size()) != k || int(L0.size()) != k || int(q.size()) != 3 * n)
    throw std::invalid_argument("solve_ik_fixed_l0: n - 6 fixed cables and lengths, q with 3n entries");
  std::array<int, k> fc;
  std::array<double, k> fl;
  for (int j = 0; j < k; ++j) {
    fc[j] = fixed[j];
    fl[j] = L0[j];
  }
  const IkFixedSystem<n, k> sys(m, C, fc, fl);
  std::array<double, 3 * n> qa;
  std::copy(q.begin(), q.end(), qa.begin());
  auto x = sys.reduce(qa);
  NewtonOptions no;
  no.max_iterations = 40;
  no.damped = true;
  newton(sys, x, no);
  double res = 0.0;
  for (double v : evaluate(sys, x)) res = std::max(res, std::isfinite(v) ? std::fabs(v) : INFINITY);
  if (!(res <= 1e-10)) return false;
  const auto qn = sys.expand(x);
  q.assign(qn.begin(), qn.end());
  return true;
}

template <int n>
ParticularIk particular_n(const CdprModel& m, const Eigen::Vector3d& C, const std::vector<double>& q) {
  constexpr int k = n - 6, Q = 3 * n;
  if (int(q.size()) != Q) throw std::invalid_argument("certified_particular_ik: q must have 3n entries");
  ParticularIk out;
  out.status = "no set of fixed lengths gave a certified square system";
  std::array<int, k> fc;
  for (int j = 0; j < k; ++j) fc[j] = j;
  while (true) {
    ++out.tried;
    std::array<double, k> fl;
    for (int j = 0; j < k; ++j) fl[j] = q[3 * fc[j] + 2];
    const IkFixedSystem<n, k> sys(m, C, fc, fl);
    std::array<double, Q> qa;
    std::copy(q.begin(), q.end(), qa.begin());
    auto x = sys.reduce(qa);
    NewtonOptions no;
    no.max_iterations = 20;
    newton(sys, x, no);
    const auto cert = verify_root<Interval>(sys, x);
    if (cert.certified()) {
      out.certified = true;
      out.status = "certified (Krawczyk)";
      out.fixed.assign(fc.begin(), fc.end());
      out.fixed_L0.assign(fl.begin(), fl.end());
      const auto qn = sys.expand(x);
      out.q.assign(qn.begin(), qn.end());
      Box<Interval, Q - k> enc = cert.enclosure, uni = cert.uniqueness;
      const auto be = sys.expand(enc), bu = sys.expand(uni);
      out.box.assign(be.begin(), be.end());
      out.uniqueness.assign(bu.begin(), bu.end());
      return out;
    }
    // Next combination in lexicographic order.
    int j = k - 1;
    while (j >= 0 && fc[j] == n - k + j) --j;
    if (j < 0) break;
    ++fc[j];
    for (int l = j + 1; l < k; ++l) fc[l] = fc[l - 1] + 1;
  }
  return out;
}

template <class R, class F>
R dispatch(const CdprModel& m, const char* what, F&& f) {
  switch (m.n()) {
    case 8: return f(std::integral_constant<int, 8>{});
    default:
      throw std::invalid_argument(std::string(what) + " supports 8 cables, not " + std::to_string(m.n()));
  }
}

}  // namespace

TensionMargin tension_margin(const CdprModel& model, const Eigen::Vector3d& C, const TensionMarginOptions& opt) {
  if (!C.allFinite()) throw std::invalid_argument("tension_margin: not a finite position");
  return dispatch<TensionMargin>(model, "tension_margin", [&](auto nc) { return margin_n<nc()>(model, C, opt); });
}

MinMaxMultipliers minmax_multipliers(const CdprModel& model, const Eigen::Vector3d& C, const std::vector<double>& q,
                                     const std::vector<int>& active, LimitKind kind) {
  check_kind(kind);
  check_active(model, active);
  return dispatch<MinMaxMultipliers>(model, "minmax_multipliers",
                                     [&](auto nc) { return multipliers_n<nc()>(model, C, q, active, kind); });
}

CertifiedMultipliers certified_minmax_multipliers(const CdprModel& model, const Eigen::Vector3d& C,
                                                  const std::vector<Interval>& qbox, const std::vector<int>& active,
                                                  LimitKind kind) {
  return certified_minmax_multipliers(model, {Interval(C.x()), Interval(C.y()), Interval(C.z())}, qbox, active, kind);
}

CertifiedMultipliers certified_minmax_multipliers(const CdprModel& model, const std::array<Interval, 3>& C,
                                                  const std::vector<Interval>& qbox, const std::vector<int>& active,
                                                  LimitKind kind) {
  check_kind(kind);
  check_active(model, active);
  return dispatch<CertifiedMultipliers>(model, "certified_minmax_multipliers", [&](auto nc) {
    return certified_multipliers_n<nc()>(model, C, qbox, active, kind);
  });
}

bool solve_ik_fixed_l0(const CdprModel& model, const Eigen::Vector3d& C, const std::vector<int>& fixed,
                       const std::vector<double>& L0, std::vector<double>& q) {
  return dispatch<bool>(model, "solve_ik_fixed_l0", [&](auto nc) { return fixed_l0_n<nc()>(model, C, fixed, L0, q); });
}

ParticularIk certified_particular_ik(const CdprModel& model, const Eigen::Vector3d& C, const std::vector<double>& q) {
  return dispatch<ParticularIk>(model, "certified_particular_ik", [&](auto nc) { return particular_n<nc()>(model, C, q); });
}

}  // namespace catena
