// One-parameter families of the verifier: the arc and singular-curve systems with both pose
// coordinates among the unknowns, and the crossing system. Each one calls the model's own
// templated functions (CdprModel::ik_residuals, limit_residual), exactly as robots/systems.hpp
// does, so that the verifier evaluates the same equations as the tracer, in its own scalar.
//
//   ArcFamilyN<n>    x = (q, x, y), 3n + 2 unknowns; f = (IK residuals, the n - 5 limit
//                    residuals of the arc's leading constraints), 3n + 1. Fixing x or y gives
//                    BorderSystem<n, n - 5> (6 cables: 20 unknowns, one leading constraint;
//                    8 cables: 26 unknowns, three). The tube test of an arc piece uses the
//                    fixed coordinate as an interval parameter. ArcFamily = ArcFamilyN<6>.
//   SingularFamily   x = (q, v, x, y), 38 unknowns; f = (IK, J_q v, c . v - 1), 37.
//                    Fixing x or y gives SingularSystem<6>.
//   FixedParameter   a family with its parameter (index P) fixed at a double: square.
// The crossing system is the tracers' own, CrossingSystem<n> (robots/crossing_system.hpp): two IK
// solutions at one pose, each with its arc's leading constraints at their bounds (point M).
#pragma once

#include <array>

#include "catena/interval/dual.hpp"
#include "catena/robots/crossing_system.hpp"
#include "catena/robots/model.hpp"
#include "catena/robots/systems.hpp"

namespace catena::verify {

inline constexpr int kCables = 6;
inline constexpr int kQ = 3 * kCables;  // IK unknowns (6 cables)

// n cables: an arc has n - 5 leading constraints (one for 6 cables, three for 8).
template <int n>
struct ArcFamilyN {
  static constexpr int K = n - 5;  // leading constraints
  static constexpr int Q = 3 * n;
  static constexpr int N = Q + 2;
  static constexpr int M = Q + 1;  // 2n + 6 + K
  static constexpr int X = Q, Y = Q + 1;  // where the pose coordinates are
  const CdprModel* model = nullptr;
  std::array<Limit, K> limits{};
  double z = 0.0;

  template <class T>
  void operator()(const std::array<T, N>& u, std::array<T, M>& f) const {
    model->ik_residuals(u.data(), u[X], u[Y], T(z), f.data());
    for (int j = 0; j < K; ++j) f[2 * n + 6 + j] = model->limit_residual(limits[j], u.data());
  }
};
using ArcFamily = ArcFamilyN<6>;

struct SingularFamily {
  static constexpr int N = 2 * kQ + 2;
  static constexpr int M = 2 * kQ + 1;
  static constexpr int X = 2 * kQ, Y = 2 * kQ + 1;
  const CdprModel* model = nullptr;
  double z = 0.0;
  std::array<double, kQ> c{};  // normalisation of the kernel vector: c . v = 1

  template <class T>
  void operator()(const std::array<T, N>& u, std::array<T, M>& f) const {
    singular_residuals<6>(*model, u.data(), u.data() + kQ, u[X], u[Y], T(z), c.data(), f.data());
  }
};

// The family with unknown P fixed at `value`: a square system in the other unknowns.
template <class Fam>
struct FixedParameter {
  static constexpr int N = Fam::M;
  static constexpr int M = Fam::M;
  const Fam* family = nullptr;
  int P = 0;
  double value = 0.0;

  template <class T>
  std::array<T, Fam::N> full(const std::array<T, N>& u) const {
    std::array<T, Fam::N> w;
    for (int k = 0, j = 0; k < Fam::N; ++k) w[k] = k == P ? T(value) : u[j++];
    return w;
  }
  template <class T>
  void operator()(const std::array<T, N>& u, std::array<T, M>& f) const {
    (*family)(full(u), f);
  }
};

}  // namespace catena::verify
