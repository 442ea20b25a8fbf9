// Ideal cables (ideal.hpp): their wrench matrix, tensions and unknowns.
#include "catena/robots/ideal.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "minmax.hpp"

namespace catena {

Eigen::MatrixXd ideal_wrench_matrix(const std::vector<Eigen::Vector3d>& A, const std::vector<Eigen::Vector3d>& r,
                                    const Eigen::Vector3d& C, std::vector<double>* length) {
  const int n = int(A.size());
  Eigen::MatrixXd W(6, n);
  if (length) length->resize(n);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d AB = A[i] - (C + r[i]);
    if (length) (*length)[i] = AB.norm();
    const Eigen::Vector3d e = AB.normalized();
    W.block<3, 1>(0, i) = e;
    W.block<3, 1>(3, i) = r[i].cross(e);
  }
  return W;
}

Eigen::MatrixXd ideal_wrench_matrix(const CdprModel& m, const Eigen::Vector3d& C, std::vector<double>* length) {
  return ideal_wrench_matrix(m.A, m.r, C, length);
}

std::vector<double> ideal_q(const CdprModel& m, const Eigen::Vector3d& C, const Eigen::VectorXd& t) {
  std::vector<double> q(3 * m.n());
  for (int i = 0; i < m.n(); ++i) {
    const Eigen::Vector3d D = C + m.r[i] - m.A[i];
    const double d = D.head<2>().norm(), L = D.norm();
    q[3 * i] = t(i) * d / L;
    q[3 * i + 1] = t(i) * D.z() / L;
    q[3 * i + 2] = L;
  }
  return q;
}

std::optional<Eigen::Matrix<double, 6, 1>> ideal_tensions(const CdprModel& m, const Eigen::Vector3d& C) {
  if (m.n() != 6) return std::nullopt;
  Eigen::Matrix<double, 6, 1> rhs;
  rhs << -m.f_ext, -m.m_ext;
  Eigen::FullPivLU<Eigen::MatrixXd> lu(ideal_wrench_matrix(m, C));
  if (!lu.isInvertible()) return std::nullopt;
  return Eigen::Matrix<double, 6, 1>(lu.solve(rhs));
}

std::optional<Eigen::VectorXd> central_ideal_tensions(const CdprModel& m, const Eigen::Vector3d& C, double t_lo,
                                                      double t_hi) {
  const int n = m.n();
  const Eigen::MatrixXd W = ideal_wrench_matrix(m, C);
  Eigen::Matrix<double, 6, 1> rhs;
  rhs << -m.f_ext, -m.m_ext;
  Eigen::FullPivLU<Eigen::MatrixXd> lu(W);
  if (lu.rank() < 6) return std::nullopt;
  const Eigen::VectorXd t0 = W.completeOrthogonalDecomposition().solve(rhs);
  const Eigen::MatrixXd Nk = lu.kernel();
  const int d = int(Nk.cols());
  auto score = [&](const Eigen::VectorXd& al) {
    const Eigen::VectorXd t = t0 + Nk * al;
    double s = INFINITY;
    for (int i = 0; i < n; ++i) s = std::min({s, t(i) - t_lo, t_hi - t(i)});
    return s;
  };
  Eigen::VectorXd best = Eigen::VectorXd::Zero(d);
  double best_s = score(best);
  double h = 4.0 * t_hi / std::max(1.0, Nk.cwiseAbs().maxCoeff());
  for (int round = 0; round < 40; ++round) {
    bool improved = false;
    for (int k = 0; k < d; ++k)
      for (double s : {1.0, -1.0}) {
        Eigen::VectorXd al = best;
        al(k) += s * h;
        const double v = score(al);
        if (v > best_s) {
          best_s = v;
          best = al;
          improved = true;
        }
      }
    for (int k = 0; d == 2 && k < 4; ++k) {  // diagonals: the max-min is a kink along edges
      Eigen::VectorXd al = best;
      al(0) += (k & 1 ? 1.0 : -1.0) * h;
      al(1) += (k & 2 ? 1.0 : -1.0) * h;
      const double v = score(al);
      if (v > best_s) {
        best_s = v;
        best = al;
        improved = true;
      }
    }
    if (!improved) h *= 0.5;
  }
  if (!(best_s > 0.0)) return std::nullopt;
  return Eigen::VectorXd(t0 + Nk * best);
}

// min tau s.t. W t = -(f, m) / (m g), 0 <= t_i <= tau, in platform weights; Ipopt as an LP.
IdealMargin ideal_margin(const CdprModel& m, const Eigen::Vector3d& C) {
  IdealMargin out;
  if (!C.allFinite()) {
    out.status = "not a finite position";
    return out;
  }
  const int n = m.n();
  const Eigen::MatrixXd W = ideal_wrench_matrix(m, C);
  Eigen::Matrix<double, 6, 1> rhs;
  rhs << -m.f_ext, -m.m_ext;
  const double scale = m.weight();
  rhs /= scale;
  detail::MinMaxProblem p;
  p.nz = n + 1;
  p.ng = 6 + n;
  p.linear = true;
  p.tolerance = 1e-12;
  p.z_lo.assign(n + 1, 0.0);
  p.z_hi.assign(n + 1, 1e19);
  p.g_lo.assign(p.ng, 0.0);
  p.g_hi.assign(p.ng, 0.0);
  for (int i = 0; i < n; ++i) p.g_lo[6 + i] = -1e19;  // t_i - tau <= 0
  p.g = [&](const double* z, double* g) {
    Eigen::Map<const Eigen::VectorXd> t(z, n);
    const Eigen::VectorXd wt = W * t - rhs;
    for (int k = 0; k < 6; ++k) g[k] = wt(k);
    for (int i = 0; i < n; ++i) g[6 + i] = z[i] - z[n];
  };
  p.jac = [&](const double*, double* J) {
    std::fill(J, J + p.ng * p.nz, 0.0);
    for (int k = 0; k < 6; ++k)
      for (int i = 0; i < n; ++i) J[k * p.nz + i] = W(k, i);
    for (int i = 0; i < n; ++i) {
      J[(6 + i) * p.nz + i] = 1.0;
      J[(6 + i) * p.nz + n] = -1.0;
    }
  };
  const Eigen::VectorXd t0 = W.completeOrthogonalDecomposition().solve(rhs);
  std::vector<double> z0(n + 1);
  for (int i = 0; i < n; ++i) z0[i] = std::max(std::fabs(t0(i)), 1e-3);
  z0[n] = *std::max_element(z0.begin(), z0.begin() + n);
  const detail::MinMaxResult r = detail::solve_minmax(p, z0);
  if (!r.ok) {
    out.status = "no ideal-cable tensions balance the platform (" + r.status + ")";
    return out;
  }
  // The LP residual must be small: Ipopt's acceptable points can be infeasible LPs' limits.
  // A residual at Ipopt's tolerance is removed by the least-norm correction.
  Eigen::VectorXd t = Eigen::Map<const Eigen::VectorXd>(r.z.data(), n);
  if ((W * t - rhs).lpNorm<Eigen::Infinity>() <= 1e-6) t += W.completeOrthogonalDecomposition().solve(rhs - W * t);
  if ((W * t - rhs).lpNorm<Eigen::Infinity>() > 1e-10) {
    out.status = "no ideal-cable tensions balance the platform (infeasible wrench equation, residual " +
                 std::to_string((W * t - rhs).lpNorm<Eigen::Infinity>()) + ", " + r.status + ")";
    return out;
  }
  out.ok = true;
  out.status = "solved";
  out.tension.resize(n);
  for (int i = 0; i < n; ++i) {
    out.tension[i] = std::max(0.0, t(i)) * scale;
    out.margin = std::max(out.margin, out.tension[i]);
  }
  for (int i = 0; i < n; ++i) {
    if (out.tension[i] >= (1.0 - 1e-6) * out.margin) out.active.push_back(i);
    if (out.tension[i] <= 1e-6 * out.margin) out.slack.push_back(i);
  }
  return out;
}

}  // namespace catena
