// More than 6 cables: the tension margin, Ipopt over the IK variety (redundant.hpp).
#include "catena/robots/redundant.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "catena/robots/ideal.hpp"
#include "catena/robots/ik.hpp"
#include "catena/robots/systems.hpp"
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

}  // namespace catena
