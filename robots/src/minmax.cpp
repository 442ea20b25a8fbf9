#include "minmax.hpp"

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>
#include <algorithm>

namespace catena::detail {

namespace {

using Ipopt::Index;
using Ipopt::Number;

class MinMaxNlp : public Ipopt::TNLP {
 public:
  MinMaxNlp(const MinMaxProblem& p, const std::vector<double>& z0) : p_(p), z0_(z0), J_(p.ng * p.nz) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& style) override {
    n = p_.nz;
    m = p_.ng;
    nnz_jac_g = p_.ng * p_.nz;
    nnz_h_lag = 0;
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) override {
    for (Index k = 0; k < n; ++k) {
      x_l[k] = p_.z_lo[k];
      x_u[k] = p_.z_hi[k];
    }
    for (Index k = 0; k < m; ++k) {
      g_l[k] = p_.g_lo[k];
      g_u[k] = p_.g_hi[k];
    }
    return true;
  }
  bool get_starting_point(Index n, bool init_x, Number* x, bool, Number*, Number*, Index, bool,
                          Number*) override {
    if (init_x) std::copy(z0_.begin(), z0_.begin() + n, x);
    return true;
  }
  bool eval_f(Index n, const Number* x, bool, Number& obj) override {
    obj = x[n - 1];
    return true;
  }
  bool eval_grad_f(Index n, const Number*, bool, Number* grad) override {
    std::fill(grad, grad + n, 0.0);
    grad[n - 1] = 1.0;
    return true;
  }
  bool eval_g(Index, const Number* x, bool, Index, Number* g) override {
    p_.g(x, g);
    return true;
  }
  bool eval_jac_g(Index, const Number* x, bool, Index, Index, Index* iRow, Index* jCol,
                  Number* values) override {
    if (values == nullptr) {
      for (int i = 0, k = 0; i < p_.ng; ++i)
        for (int j = 0; j < p_.nz; ++j, ++k) {
          iRow[k] = i;
          jCol[k] = j;
        }
      return true;
    }
    p_.jac(x, values);
    return true;
  }
  bool eval_h(Index, const Number*, bool, Number, Index, const Number*, bool, Index, Index*, Index*,
              Number*) override {
    return p_.linear;  // the objective is linear; nonlinear g: limited-memory quasi-Newton
  }
  void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number*,
                         const Number*, Index, const Number*, const Number*, Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    result.z.assign(x, x + n);
    result.ok = status == Ipopt::SUCCESS || status == Ipopt::STOP_AT_ACCEPTABLE_POINT;
    result.status = result.ok ? "solved" : "Ipopt status " + std::to_string(int(status));
  }

  MinMaxResult result;

 private:
  const MinMaxProblem& p_;
  std::vector<double> z0_;
  std::vector<double> J_;
};

}  // namespace

MinMaxResult solve_minmax(const MinMaxProblem& p, const std::vector<double>& z0) {
  Ipopt::SmartPtr<MinMaxNlp> nlp = new MinMaxNlp(p, z0);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetNumericValue("tol", p.tolerance);
  app->Options()->SetIntegerValue("max_iter", 500);
  if (p.linear) {
    app->Options()->SetStringValue("hessian_constant", "yes");
    app->Options()->SetStringValue("jac_c_constant", "yes");
    app->Options()->SetStringValue("jac_d_constant", "yes");
  } else {
    app->Options()->SetStringValue("hessian_approximation", "limited-memory");
  }
  if (app->Initialize() != Ipopt::Solve_Succeeded) return {false, {}, "Ipopt could not start"};
  app->OptimizeTNLP(nlp);
  return nlp->result;
}

}  // namespace catena::detail
