// The outside certificate's direction (equilibrium_direction.hpp): NNLS over polygonal sectors.
#include "catena/pave/equilibrium_direction.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <vector>

#include "catena/robots/force_bound.hpp"

namespace catena::pave {

namespace {

// Tangents to each arc: the polygon exceeds the sector by at most 1/cos(pi/(2 k)) - 1 (0.9 %),
// since the arc spans less than pi.
constexpr int kTangents = 12;

// Lawson-Hanson: x >= 0 minimising |M x - e|. Returns the residual e - M x.
Eigen::VectorXd nnls_residual(const Eigen::MatrixXd& M, const Eigen::VectorXd& e) {
  const int m = int(M.cols());
  Eigen::VectorXd x = Eigen::VectorXd::Zero(m);
  std::vector<char> passive(m, 0);
  Eigen::VectorXd rho = e;
  const double tol = 1e-12 * (1.0 + M.cwiseAbs().maxCoeff()) * (1.0 + e.norm());
  for (int outer = 0; outer < 3 * m; ++outer) {
    const Eigen::VectorXd w = M.transpose() * rho;
    int j = -1;
    for (int k = 0; k < m; ++k)
      if (!passive[k] && w(k) > tol && (j < 0 || w(k) > w(j))) j = k;
    if (j < 0) break;
    passive[j] = 1;
    for (int inner = 0; inner < m; ++inner) {
      std::vector<int> P;
      for (int k = 0; k < m; ++k)
        if (passive[k]) P.push_back(k);
      Eigen::MatrixXd MP(M.rows(), int(P.size()));
      for (int k = 0; k < int(P.size()); ++k) MP.col(k) = M.col(P[k]);
      const Eigen::VectorXd zP = MP.colPivHouseholderQr().solve(e);
      Eigen::VectorXd z = Eigen::VectorXd::Zero(m);
      for (int k = 0; k < int(P.size()); ++k) z(P[k]) = zP(k);
      double alpha = 1.0;
      for (int k : P)
        if (z(k) <= 0.0) alpha = std::min(alpha, x(k) / (x(k) - z(k)));
      if (alpha >= 1.0) {
        x = z;
        break;
      }
      x += alpha * (z - x);
      for (int k : P)
        if (x(k) <= 1e-15) {
          x(k) = 0.0;
          passive[k] = 0;
        }
    }
    rho = e - M * x;
  }
  return rho;
}

}  // namespace

std::optional<std::array<double, 6>> equilibrium_direction(const CdprModel& model, double x, double y, double z,
                                                           double T, bool tension_at_A) {
  const int n = model.n();
  const int per_cable = kTangents + 3;  // the arc's two ends, the tangents' corners, the slack
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(6 + n, n * per_cable);
  Eigen::VectorXd e(6 + n);
  const double inv_mg = 1.0 / model.weight();
  for (int k = 0; k < 3; ++k) e(k) = -model.f_ext(k) * inv_mg;
  for (int k = 0; k < 3; ++k) e(3 + k) = -model.m_ext(k) * inv_mg;
  e.tail(n).setOnes();
  int col = 0;
  for (int i = 0; i < n; ++i) {
    const CableGeometry<double> gm = model.geometry<double>(i, x, y, z);
    if (!(gm.d > 0.0) || !std::isfinite(gm.d)) return std::nullopt;
    const double R = force_radius(model, i, Interval(gm.h), T, tension_at_A).hi();
    // The wrench of (Fx, Fz) is linear: columns of (1, 0) and of (0, 1), from the model's terms.
    double t10[8], t11[8];
    model.cable_terms(i, 1.0, 0.0, 1.0, x, y, z, t10);
    model.cable_terms(i, 1.0, 1.0, 1.0, x, y, z, t11);
    Eigen::Matrix<double, 6, 1> cx, cz;
    for (int k = 0; k < 6; ++k) {
      cx(k) = t10[2 + k] * inv_mg;
      cz(k) = (t11[2 + k] - t10[2 + k]) * inv_mg;
    }
    auto add = [&](double rad, double theta) {
      M.block<6, 1>(0, col) = rad * (std::cos(theta) * cx + std::sin(theta) * cz);
      M(6 + i, col) = 1.0;
      ++col;
    };
    const double lo = -std::atan(-gm.h / gm.d), hi = 0.5 * std::numbers::pi;
    const double step = (hi - lo) / kTangents;
    add(R, lo);
    add(R, hi);
    for (int k = 0; k < kTangents; ++k) add(R / std::cos(0.5 * step), lo + (k + 0.5) * step);
    M(6 + i, col++) = 1.0;  // the slack: the cable may pull less than the polygon's edge
  }
  const Eigen::VectorXd rho = nnls_residual(M, e);
  if (!(rho.squaredNorm() > 1e-14)) return std::nullopt;  // the relaxed equilibrium holds
  std::array<double, 6> dir;
  for (int k = 0; k < 6; ++k) dir[k] = rho(k);
  if (!(equilibrium_bound(model, Interval(x), Interval(y), z, T, tension_at_A, dir) < 0.0)) return std::nullopt;
  return dir;
}

}  // namespace catena::pave
