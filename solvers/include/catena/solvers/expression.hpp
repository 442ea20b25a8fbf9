// A small expression DAG of a templated system, recorded once by evaluating the system with a
// recording scalar, for forward-backward contraction (HC4-revise).
//
// Recording happens at a point x_rec (usually the middle of the search box): where the model
// chooses between equal formulas with selector_value(), the choice made at x_rec is recorded.
// Every formula offered is an identity (docs/design.md), so the DAG is valid over any box; only
// its tightness depends on x_rec. Systems that branch on value ranges (piecewise functions) cannot
// be recorded: they do not compile with Recorder.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "catena/interval/interval.hpp"
#include "catena/interval/jacobian.hpp"

namespace catena {

enum class ExprOp : std::uint8_t {
  Var, Const, Add, Sub, Mul, Div, Neg, Sqr, Sqrt, Pow, Exp, Log, Asinh, Sinh, Cosh, Abs
};

struct ExprNode {
  ExprOp op = ExprOp::Const;
  int a = -1, b = -1;  // children (earlier nodes)
  int n = 0;           // variable index (Var) or exponent (Pow)
  Interval c;          // constant (Const)
};

struct ExprDag {
  std::vector<ExprNode> nodes;  // topological order: children before parents
  std::vector<int> outputs;     // f_i = nodes[outputs[i]]
  std::vector<int> variables;   // x_k = nodes[variables[k]]
};

// The recording scalar: a node of the tape being recorded and its value at x_rec.
class Recorder {
 public:
  Recorder() : Recorder(0.0) {}
  Recorder(double c) : id_(push({ExprOp::Const, -1, -1, 0, Interval(c)})), v_(c) {}  // NOLINT
  template <class J>
    requires std::is_integral_v<J>
  Recorder(J c) : Recorder(double(c)) {}  // NOLINT
  static Recorder variable(int k, double v) {
    Recorder r(push({ExprOp::Var, -1, -1, k, Interval()}), v);
    return r;
  }
  static Recorder node(ExprOp op, const Recorder& a, double v, int n = 0) {
    return Recorder(push({op, a.id_, -1, n, Interval()}), v);
  }
  static Recorder node(ExprOp op, const Recorder& a, const Recorder& b, double v) {
    return Recorder(push({op, a.id_, b.id_, 0, Interval()}), v);
  }
  int id() const { return id_; }
  double value() const { return v_; }

  Recorder& operator+=(const Recorder& y) { return *this = node(ExprOp::Add, *this, y, v_ + y.v_); }
  Recorder& operator-=(const Recorder& y) { return *this = node(ExprOp::Sub, *this, y, v_ - y.v_); }
  Recorder& operator*=(const Recorder& y) { return *this = node(ExprOp::Mul, *this, y, v_ * y.v_); }
  Recorder& operator/=(const Recorder& y) { return *this = node(ExprOp::Div, *this, y, v_ / y.v_); }

  // The tape of the calling thread (set by record_system).
  static thread_local ExprDag* tape;

 private:
  Recorder(int id, double v) : id_(id), v_(v) {}
  static int push(const ExprNode& n) {
    if (!tape) throw std::logic_error("Recorder used outside record_system");
    tape->nodes.push_back(n);
    return int(tape->nodes.size()) - 1;
  }
  int id_;
  double v_;
};
inline thread_local ExprDag* Recorder::tape = nullptr;

inline Recorder operator+(const Recorder& x) { return x; }
inline Recorder operator-(const Recorder& x) { return Recorder::node(ExprOp::Neg, x, -x.value()); }
inline Recorder operator+(Recorder x, const Recorder& y) { return x += y; }
inline Recorder operator-(Recorder x, const Recorder& y) { return x -= y; }
inline Recorder operator*(Recorder x, const Recorder& y) { return x *= y; }
inline Recorder operator/(Recorder x, const Recorder& y) { return x /= y; }
inline Recorder sqr(const Recorder& x) { return Recorder::node(ExprOp::Sqr, x, x.value() * x.value()); }
inline Recorder sqrt(const Recorder& x) { return Recorder::node(ExprOp::Sqrt, x, std::sqrt(x.value())); }
inline Recorder pow(const Recorder& x, int n) {
  return Recorder::node(ExprOp::Pow, x, std::pow(x.value(), n), n);
}
inline Recorder exp(const Recorder& x) { return Recorder::node(ExprOp::Exp, x, std::exp(x.value())); }
inline Recorder log(const Recorder& x) { return Recorder::node(ExprOp::Log, x, std::log(x.value())); }
inline Recorder asinh(const Recorder& x) { return Recorder::node(ExprOp::Asinh, x, std::asinh(x.value())); }
inline Recorder sinh(const Recorder& x) { return Recorder::node(ExprOp::Sinh, x, std::sinh(x.value())); }
inline Recorder cosh(const Recorder& x) { return Recorder::node(ExprOp::Cosh, x, std::cosh(x.value())); }
inline Recorder abs(const Recorder& x) { return Recorder::node(ExprOp::Abs, x, std::fabs(x.value())); }
inline double selector_value(const Recorder& x) { return x.value(); }

// Records sys at x_rec.
template <System S>
ExprDag record_system(const S& sys, const std::array<double, S::N>& x_rec) {
  ExprDag dag;
  ExprDag* saved = Recorder::tape;
  Recorder::tape = &dag;
  std::array<Recorder, S::N> x;
  for (int k = 0; k < S::N; ++k) {
    x[k] = Recorder::variable(k, x_rec[k]);
    dag.variables.push_back(x[k].id());
  }
  std::array<Recorder, S::M> f;
  sys(x, f);
  for (int i = 0; i < S::M; ++i) dag.outputs.push_back(f[i].id());
  Recorder::tape = saved;
  return dag;
}

// Forward evaluation of every node over the box X (values[k] for node k).
void forward_evaluate(const ExprDag& dag, const Interval* X, std::vector<Interval>& values);

// HC4-revise: forward evaluation, f_i intersected with [0, 0], backward propagation through the
// reverse operations (interval/reverse.hpp). Contracts X in place; false when X has no zero.
bool hc4_revise(const ExprDag& dag, Interval* X, std::vector<Interval>& values);

}  // namespace catena
