// One-parameter families of the verifier: the arc and singular-curve systems with both pose
// coordinates among the unknowns, and the crossing system. Each one calls the model's own
// templated functions (CdprModel::ik_residuals, limit_residual), exactly as robots/systems.hpp
// does, so that the verifier evaluates the same equations as the tracer, in its own scalar.
//
//   ArcFamily        x = (q, x, y), 20 unknowns; f = (IK residuals, one limit residual), 19.
//                    Fixing x or y gives BorderSystem<6, 1>; the tube test of an arc piece uses
//                    the fixed coordinate as an interval parameter.
//   SingularFamily   x = (q, v, x, y), 38 unknowns; f = (IK, J_q v, c . v - 1), 37.
//                    Fixing x or y gives SingularSystem<6>.
//   CrossingSystem   x = (qa, qb, x, y), 38 x 38: two IK solutions at one pose, each with its
//                    arc's leading constraint at its bound (the paper's point M).
//   FixedParameter   a family with its parameter (index P) fixed at a double: square.
#pragma once

#include <array>

#include "catena/interval/dual.hpp"
#include "catena/robots/model.hpp"
#include "catena/robots/systems.hpp"

namespace catena::verify {

inline constexpr int kCables = 6;
inline constexpr int kQ = 3 * kCables;  // IK unknowns

struct ArcFamily {
  static constexpr int N = kQ + 2;
  static constexpr int M = kQ + 1;
  static constexpr int X = kQ, Y = kQ + 1;  // where the pose coordinates are
  const CdprModel* model = nullptr;
  Limit limit{};
  double z = 0.0;

  template <class T>
  void operator()(const std::array<T, N>& u, std::array<T, M>& f) const {
    model->ik_residuals(u.data(), u[X], u[Y], T(z), f.data());
    f[kQ] = model->limit_residual(limit, u.data());
  }
};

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

struct CrossingSystem {
  static constexpr int N = 2 * kQ + 2;
  static constexpr int M = N;
  static constexpr int X = 2 * kQ, Y = 2 * kQ + 1;
  const CdprModel* model = nullptr;
  Limit limit_a{}, limit_b{};
  double z = 0.0;

  template <class T>
  void operator()(const std::array<T, N>& u, std::array<T, M>& f) const {
    model->ik_residuals(u.data(), u[X], u[Y], T(z), f.data());
    f[kQ] = model->limit_residual(limit_a, u.data());
    model->ik_residuals(u.data() + kQ, u[X], u[Y], T(z), f.data() + kQ + 1);
    f[2 * kQ + 1] = model->limit_residual(limit_b, u.data() + kQ);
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
