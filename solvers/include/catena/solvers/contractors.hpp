// Contractors over boxes of a square system. A contractor is a const object (threads share it)
// with `Prune operator()(Box<Interval, N>& X) const`: it replaces X by a box that still holds
// every zero of X, and says whether X is now known to be empty, to hold exactly one zero, or
// neither.
//
//   Hc4Contractor        forward-backward propagation over the system's expression DAG
//   NewtonContractor     interval Newton (Hansen-Sengupta or Krawczyk), iterated while it
//                        shrinks the box; proves uniqueness when the operator maps X inside
//   Sequence<C1, C2>     C1 then C2, repeated while the box shrinks by more than `ratio`
#pragma once

#include <algorithm>
#include <vector>

#include "catena/solvers/box.hpp"
#include "catena/solvers/expression.hpp"
#include "catena/solvers/krawczyk.hpp"

namespace catena {

enum class Prune { Empty, Unique, Open };

// Sum of widths relative to a reference, to measure contraction.
template <std::size_t N>
double relative_size(const std::array<Interval, N>& X, const std::array<double, N>& ref) {
  double s = 0.0;
  for (std::size_t k = 0; k < N; ++k) s += width(X[k]) / ref[k];
  return s;
}
template <std::size_t N>
std::array<double, N> widths(const std::array<Interval, N>& X) {
  std::array<double, N> w;
  for (std::size_t k = 0; k < N; ++k) w[k] = std::max(width(X[k]), 1e-300);
  return w;
}

template <System S>
class Hc4Contractor {
 public:
  static constexpr int N = S::N;
  Hc4Contractor(const S& sys, const Box<Interval, N>& domain) : dag_(record_system(sys, midpoint(domain))) {}
  Prune operator()(Box<Interval, N>& X) const {
    thread_local std::vector<Interval> values;
    return hc4_revise(dag_, X.data(), values) ? Prune::Open : Prune::Empty;
  }
  const ExprDag& dag() const { return dag_; }

 private:
  ExprDag dag_;
};

template <System S>
  requires(S::M == S::N)
struct NewtonContractor {
  static constexpr int N = S::N;
  const S& sys;
  RootTestMethod method = RootTestMethod::HansenSengupta;
  int max_iterations = 4;
  double ratio = 0.9;  // iterate while the box shrinks to less than this fraction

  Prune operator()(Box<Interval, N>& X) const {
    for (int it = 0; it < max_iterations; ++it) {
      const auto w0 = widths(X);
      const auto r = interval_newton<Interval>(sys, X, method);
      switch (r.status) {
        case BoxTest::NoSolution: return Prune::Empty;
        case BoxTest::Failed: return Prune::Open;
        case BoxTest::Unique: X = r.box; return Prune::Unique;
        case BoxTest::Contracted:
          X = r.box;
          if (relative_size(X, w0) > ratio * N) return Prune::Open;
      }
    }
    return Prune::Open;
  }
};

template <class C1, class C2, int N>
struct Sequence {
  const C1& first;
  const C2& second;
  int max_rounds = 6;
  double ratio = 0.9;

  Prune operator()(Box<Interval, N>& X) const {
    for (int round = 0; round < max_rounds; ++round) {
      const auto w0 = widths(X);
      Prune p = first(X);
      if (p != Prune::Open) return p;
      p = second(X);
      if (p != Prune::Open) return p;
      if (relative_size(X, w0) > ratio * N) return Prune::Open;
    }
    return Prune::Open;
  }
};

}  // namespace catena
