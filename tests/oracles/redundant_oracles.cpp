#include "redundant_oracles.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>

#include "catena/interval/dual.hpp"
#include "catena/robots/systems.hpp"
#include "catena/solvers/box.hpp"
#include "catena/solvers/krawczyk.hpp"
#include "catena/solvers/linear.hpp"
#include "catena/solvers/newton.hpp"

namespace catena {

namespace {

// The unknowns in platform weights (forces) and metres (lengths), as the margin's NLP scales them.
double scale_of(const CdprModel& m, int k) { return k % 3 == 2 ? 1.0 : m.weight(); }

// The stationarity system of min s s.t. H_i / W^2 <= s (i in active), IK(q) = 0, in the
// scaled unknowns p = q / d: rows 0..3n-1 are d/dp_k, row 3n is sum lambda = 1; columns are the
// active lambdas, then the 2n + 6 IK multipliers mu. Templated on the scalar (double over a
// point, Interval over a box of q).
template <int n, class T>
void stationarity_matrix(const CdprModel& m, const std::array<T, 3>& C, const std::vector<T>& q,
                         const std::vector<int>& active, std::vector<std::vector<T>>& A) {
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
    const D3 t = tension_b_sq(D3::variable(q[3 * i], 0), D3::variable(q[3 * i + 1], 1));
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
                                const std::vector<int>& active) {
  constexpr int Q = 3 * n, K = 2 * n + 6;
  if (int(q.size()) != Q) throw std::invalid_argument("minmax_multipliers: q must have 3n entries");
  std::vector<std::vector<double>> A;
  stationarity_matrix<n, double>(m, {C.x(), C.y(), C.z()}, q, active, A);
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
                                             const std::vector<int>& active) {
  constexpr int Q = 3 * n, N = Q + 1;
  CertifiedMultipliers out;
  if (int(qbox.size()) != Q) throw std::invalid_argument("certified_minmax_multipliers: 3n intervals");
  if (int(active.size()) != n - 5) {
    out.status = "the stationarity system is square only with n - 5 active cables";
    return out;
  }
  std::vector<std::vector<Interval>> Av;
  stationarity_matrix<n, Interval>(m, C, qbox, active, Av);
  IMat<Interval, N, N> A;
  for (int r = 0; r < N; ++r)
    for (int c = 0; c < N; ++c) A[r][c] = Av[r][c];
  for (int r = 0; r < N; ++r)
    for (int c = 0; c < N; ++c)
      if (!std::isfinite(A[r][c].lo()) || !std::isfinite(A[r][c].hi())) {
        out.status = "the stationarity matrix is unbounded over the box";
        return out;
      }
  const IntervalLinear<Interval, N> lin(A);
  if (!lin.regular()) {
    out.status = "no contraction: mid(A) is singular or |I - Y A| does not contract over the box";
    return out;
  }
  Box<Interval, N> b;
  b.fill(Interval(0.0));
  b[Q] = Interval(1.0);
  const auto Kx = lin.solve(b);
  if (!Kx) {
    out.status = "the Krawczyk image does not lie inside the box";
    return out;
  }
  out.certified = true;
  out.status = "certified";
  for (int a = 0; a < n - 5; ++a) {
    out.lambda.push_back((*Kx)[a]);
    out.sign.push_back((*Kx)[a].lo() > 0.0 ? 1 : (*Kx)[a].hi() < 0.0 ? -1 : 0);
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
  if (m.n() != 8) throw std::invalid_argument(std::string(what) + " supports 8 cables, not " + std::to_string(m.n()));
  return f(std::integral_constant<int, 8>{});
}

}  // namespace

MinMaxMultipliers minmax_multipliers(const CdprModel& model, const Eigen::Vector3d& C, const std::vector<double>& q,
                                     const std::vector<int>& active) {
  check_active(model, active);
  return dispatch<MinMaxMultipliers>(model, "minmax_multipliers",
                                     [&](auto nc) { return multipliers_n<nc()>(model, C, q, active); });
}

CertifiedMultipliers certified_minmax_multipliers(const CdprModel& model, const Eigen::Vector3d& C,
                                                  const std::vector<Interval>& qbox, const std::vector<int>& active) {
  return certified_minmax_multipliers(model, {Interval(C.x()), Interval(C.y()), Interval(C.z())}, qbox, active);
}

CertifiedMultipliers certified_minmax_multipliers(const CdprModel& model, const std::array<Interval, 3>& C,
                                                  const std::vector<Interval>& qbox, const std::vector<int>& active) {
  check_active(model, active);
  return dispatch<CertifiedMultipliers>(model, "certified_minmax_multipliers", [&](auto nc) {
    return certified_multipliers_n<nc()>(model, C, qbox, active);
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
