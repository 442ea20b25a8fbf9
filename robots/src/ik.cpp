// Floating-point IK: ideal-cable start, Newton, KINSOL fallback; Ipopt min-max for n > 6.
#include "catena/robots/ik.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <sstream>

#include "catena/robots/ideal.hpp"
#include "catena/robots/redundant.hpp"
#include "catena/robots/systems.hpp"
#include "catena/solvers/kinsol.hpp"
#include "catena/solvers/newton.hpp"

namespace catena {

namespace {

std::string pose_text(const Eigen::Vector3d& C) {
  std::ostringstream os;
  os.precision(6);
  os << "pose (" << C.x() << "," << C.y() << "," << C.z() << ")";
  return os.str();
}

[[noreturn]] void outside(const Eigen::Vector3d& C, const std::string& why) {
  throw PoseOutsideWorkspace(pose_text(C) + " is outside the workspace: " + why);
}

// Straight cables with tensions t. A slack or pushing ideal cable starts with a small positive
// tension: the sagging model needs Fx > 0.
std::vector<double> q_from_tensions(const CdprModel& m, const Eigen::Vector3d& C, const Eigen::VectorXd& t) {
  return ideal_q(m, C, t.cwiseMax(1e-2 * m.weight() / m.n()));
}

template <int n>
double residual_inf(const IkSystem<n>& s, const std::vector<double>& q) {
  std::array<double, 3 * n> x;
  std::copy(q.begin(), q.end(), x.begin());
  double r = 0.0;
  for (double v : evaluate(s, x)) r = std::max(r, std::fabs(v));
  return std::isfinite(r) ? r : INFINITY;
}

// Square case (n = 6): Newton, damped Newton, then KINSOL with a line search.
template <int n>
bool solve_square(const IkSystem<n>& s, std::vector<double>& q, const IkOptions& opt,
                  std::string& method) {
  using X = std::array<double, 3 * n>;
  X x0;
  std::copy(q.begin(), q.end(), x0.begin());
  auto accept = [&](const X& x, const char* name) {
    std::vector<double> qq(x.begin(), x.end());
    if (!(residual_inf(s, qq) <= opt.residual_goal)) return false;
    q = qq;
    method = name;
    return true;
  };
  NewtonOptions no;
  no.max_iterations = opt.newton_iterations;
  X x = x0;
  if (newton(s, x, no).converged && accept(x, "newton")) return true;
  no.damped = true;
  x = x0;
  if (newton(s, x, no).converged && accept(x, "damped newton")) return true;
  no.damped = false;
  if (opt.use_kinsol) {
    KinsolOptions ko;
    ko.residual_tolerance = 1e-13;
    x = x0;
    kinsol_solve(s, x, ko);
    // KINSOL's stopping test is scaled; finish with plain Newton from its result.
    if (newton(s, x, no).converged && accept(x, "kinsol")) return true;
  }
  // Continuation in the cable weight: w -> lambda w from the weightless elastic cable
  // (lambda = 0, close to the ideal start) to the real one, with adaptive steps.
  CdprModel scaled = *s.model;
  auto at = [&](double lambda) {
    for (int i = 0; i < n; ++i) scaled.cable[i].w = lambda * s.model->cable[i].w;
    return IkSystem<n>(scaled, s.C);
  };
  x = x0;
  if (!newton(at(0.0), x, no).converged) return false;
  double lambda = 0.0, step = 0.05;
  while (lambda < 1.0) {
    const double next = std::min(1.0, lambda + step);
    X y = x;
    if (newton(at(next), y, no).converged) {
      x = y;
      lambda = next;
      step *= 2.0;
    } else if ((step *= 0.25) < 1e-6) {
      return false;
    }
  }
  return accept(x, "weight continuation");
}

// Underdetermined case (n > 6): Gauss-Newton with minimum-norm steps, halved while |f| grows.
template <int n>
bool solve_min_norm(const IkSystem<n>& s, std::vector<double>& q, const IkOptions& opt) {
  constexpr int N = 3 * n, M = 2 * n + 6;
  std::array<double, N> x;
  std::copy(q.begin(), q.end(), x.begin());
  Eigen::Matrix<double, M, 1> f;
  Eigen::Matrix<double, M, N> J;
  for (int it = 0; it < 4 * opt.newton_iterations; ++it) {
    evaluate_with_jacobian(s, x, f, J);
    const double r0 = f.template lpNorm<Eigen::Infinity>();
    if (!std::isfinite(r0)) return false;
    if (r0 <= 0.1 * opt.residual_goal) break;
    const Eigen::Matrix<double, N, 1> dx = J.completeOrthogonalDecomposition().solve(f);
    if (!dx.allFinite()) return false;
    double t = 1.0;
    std::array<double, N> xn;
    bool improved = false;
    for (int half = 0; half < 40; ++half, t *= 0.5) {
      for (int k = 0; k < N; ++k) xn[k] = x[k] - t * dx(k);
      double r = 0.0;
      for (double v : evaluate(s, xn)) r = std::max(r, std::fabs(v));
      if (std::isfinite(r) && r < r0) {
        improved = true;
        break;
      }
    }
    if (!improved) break;
    x = xn;
  }
  std::vector<double> qq(x.begin(), x.end());
  if (!(residual_inf(s, qq) <= opt.residual_goal)) return false;
  q = qq;
  return true;
}

void check_physical(const CdprModel& m, const Eigen::Vector3d& C, const std::vector<double>& q) {
  for (int i = 0; i < m.n(); ++i) {
    std::ostringstream os;
    os.precision(6);
    if (!(q[3 * i] > 0.0)) {
      os << "cable " << i + 1 << " would have to push (Fx = " << q[3 * i] << " N)";
      outside(C, os.str());
    }
    if (!(q[3 * i + 2] > 0.0)) {
      os << "cable " << i + 1 << " would need a negative length (L0 = " << q[3 * i + 2] << " m)";
      outside(C, os.str());
    }
  }
}

template <int n>
IkSolution solve_n(const CdprModel& m, const Eigen::Vector3d& C, const std::vector<double>* q0,
                   const IkOptions& opt) {
  const IkSystem<n> s(m, C);
  std::vector<double> q = q0 ? *q0 : ideal_ik(m, C);
  if (int(q.size()) != 3 * n) throw std::invalid_argument("IK initial guess of the wrong size");
  std::string method;
  if constexpr (n == 6) {
    if (!solve_square(s, q, opt, method))
      outside(C, q0 ? "the IK does not converge from the given solution"
                    : "the IK does not converge from the ideal-cable solution");
  } else {
    if (!solve_min_norm(s, q, opt)) outside(C, "the IK does not converge");
    method = "gauss-newton";
    if (!q0) {
      TensionMarginOptions mo;
      mo.q0 = q;
      const TensionMargin tm = tension_margin(m, C, mo);
      if (tm.ok) {
        q = tm.q;
        method = "ipopt min-max + gauss-newton";
      }
    }
  }
  check_physical(m, C, q);
  return describe_ik(m, C, q, method);
}

IkSolution dispatch(const CdprModel& m, const Eigen::Vector3d& C, const std::vector<double>* q0,
                    const IkOptions& opt) {
  if (!C.allFinite()) outside(C, "not a finite position");
  switch (m.n()) {
    case 6: return solve_n<6>(m, C, q0, opt);
    case 8: return solve_n<8>(m, C, q0, opt);
    default:
      throw std::invalid_argument("the floating-point IK supports 6 or 8 cables, not " +
                                  std::to_string(m.n()));
  }
}

}  // namespace

std::vector<double> ideal_ik(const CdprModel& m, const Eigen::Vector3d& C) {
  Eigen::VectorXd t;
  if (m.n() == 6) {
    const auto t6 = ideal_tensions(m, C);
    if (!t6) outside(C, "the ideal-cable wrench matrix is singular");
    t = *t6;
  } else {
    const IdealMargin im = ideal_margin(m, C);
    if (!im.ok) outside(C, im.status);
    t = Eigen::Map<const Eigen::VectorXd>(im.tension.data(), m.n());
  }
  return q_from_tensions(m, C, t);
}

IkSolution solve_ik(const CdprModel& model, const Eigen::Vector3d& C, const IkOptions& opt) {
  return dispatch(model, C, nullptr, opt);
}

IkSolution solve_ik_from(const CdprModel& model, const Eigen::Vector3d& C,
                         const std::vector<double>& q0, const IkOptions& opt) {
  return dispatch(model, C, &q0, opt);
}

IkSolution describe_ik(const CdprModel& m, const Eigen::Vector3d& C, const std::vector<double>& q,
                       const std::string& method) {
  const int n = m.n();
  IkSolution s;
  s.position = C;
  s.q = q;
  s.method = method;
  for (int i = 0; i < n; ++i) {
    const double Fx = q[3 * i], Fz = q[3 * i + 1], L0 = q[3 * i + 2];
    CableReport c;
    c.Fx = Fx;
    c.Fz = Fz;
    c.L0 = L0;
    c.tension_B = std::sqrt(tension_b_sq(Fx, Fz));
    c.tension_A = std::sqrt(tension_a_sq(Fx, Fz, L0, m.cable[i].w));
    c.lowest_z = m.A[i].z() + m.lowest_altitude(i, Fx, Fz, L0);
    s.max_tension = std::max(s.max_tension, c.tension_B);
    s.cables.push_back(c);
  }
  std::vector<double> f(2 * n + 6);
  m.ik_residuals(q.data(), C.x(), C.y(), C.z(), f.data());
  for (int k = 0; k < 2 * n + 6; ++k) {
    const double a = std::isfinite(f[k]) ? std::fabs(f[k]) : INFINITY;
    s.residual = std::max(s.residual, a);
    (k < 2 * n ? s.residual_cables : s.residual_equilibrium) =
        std::max(k < 2 * n ? s.residual_cables : s.residual_equilibrium, a);
  }
  return s;
}

}  // namespace catena
