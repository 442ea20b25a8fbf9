// Forward evaluation and HC4-revise over an expression DAG.
#include "catena/solvers/expression.hpp"

#include "catena/interval/reverse.hpp"

namespace catena {

namespace {

Interval forward(const ExprNode& n, const std::vector<Interval>& v, const Interval* X) {
  switch (n.op) {
    case ExprOp::Var: return X[n.n];
    case ExprOp::Const: return n.c;
    case ExprOp::Add: return v[n.a] + v[n.b];
    case ExprOp::Sub: return v[n.a] - v[n.b];
    case ExprOp::Mul: return v[n.a] * v[n.b];
    case ExprOp::Div: return v[n.a] / v[n.b];
    case ExprOp::Neg: return -v[n.a];
    case ExprOp::Sqr: return sqr(v[n.a]);
    case ExprOp::Sqrt: return sqrt(v[n.a]);
    case ExprOp::Pow: return pow(v[n.a], n.n);
    case ExprOp::Exp: return exp(v[n.a]);
    case ExprOp::Log: return log(v[n.a]);
    case ExprOp::Asinh: return asinh(v[n.a]);
    case ExprOp::Sinh: return sinh(v[n.a]);
    case ExprOp::Cosh: return cosh(v[n.a]);
    case ExprOp::Abs: return abs(v[n.a]);
  }
  return Interval::entire();
}

// Contracts the children of node k given its (already intersected) value.
bool backward(const ExprNode& n, std::vector<Interval>& v, const Interval& z) {
  if (n.b >= 0 && n.a == n.b) {  // x op x: contract two copies, then meet them
    ExprNode m = n;
    std::vector<Interval> two{v[n.a], v[n.a]};
    m.a = 0;
    m.b = 1;
    if (!backward(m, two, z)) return false;
    v[n.a] = intersect(two[0], two[1]);
    return !v[n.a].is_empty();
  }
  switch (n.op) {
    case ExprOp::Var:
    case ExprOp::Const: return !z.is_empty();
    case ExprOp::Add: return bwd_add(z, v[n.a], v[n.b]);
    case ExprOp::Sub: return bwd_sub(z, v[n.a], v[n.b]);
    case ExprOp::Mul: return bwd_mul(z, v[n.a], v[n.b]);
    case ExprOp::Div: return bwd_div(z, v[n.a], v[n.b]);
    case ExprOp::Neg: return bwd_neg(z, v[n.a]);
    case ExprOp::Sqr: return bwd_sqr(z, v[n.a]);
    case ExprOp::Sqrt: return bwd_sqrt(z, v[n.a]);
    case ExprOp::Pow: return bwd_pow(z, v[n.a], n.n);
    case ExprOp::Exp: return bwd_exp(z, v[n.a]);
    case ExprOp::Log: return bwd_log(z, v[n.a]);
    case ExprOp::Asinh: return bwd_asinh(z, v[n.a]);
    case ExprOp::Sinh: return bwd_sinh(z, v[n.a]);
    case ExprOp::Cosh: return bwd_cosh(z, v[n.a]);
    case ExprOp::Abs: return bwd_abs(z, v[n.a]);
  }
  return true;
}

}  // namespace

void forward_evaluate(const ExprDag& dag, const Interval* X, std::vector<Interval>& values) {
  values.resize(dag.nodes.size());
  for (std::size_t k = 0; k < dag.nodes.size(); ++k) values[k] = forward(dag.nodes[k], values, X);
}

bool hc4_revise(const ExprDag& dag, Interval* X, std::vector<Interval>& values) {
  forward_evaluate(dag, X, values);
  for (int o : dag.outputs) {
    values[o] = intersect(values[o], Interval(0.0));
    if (values[o].is_empty()) return false;
  }
  for (std::size_t k = dag.nodes.size(); k-- > 0;) {
    const ExprNode& n = dag.nodes[k];
    if (n.op == ExprOp::Var || n.op == ExprOp::Const) continue;
    // A node's value is its forward value intersected by every parent's backward step.
    const Interval z = values[k];
    if (z.is_empty() || !backward(n, values, z)) return false;
  }
  for (std::size_t k = 0; k < dag.variables.size(); ++k) {
    X[k] = intersect(X[k], values[dag.variables[k]]);
    if (X[k].is_empty()) return false;
  }
  return true;
}

}  // namespace catena
