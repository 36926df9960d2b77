#include "ipopt_adapter.hpp"

#include <coin/IpIpoptApplication.hpp>
#include <coin/IpTNLP.hpp>
#include <mutex>

namespace dqsd::smooth {
namespace {

using Ipopt::Index;
using Ipopt::Number;

/// Ipopt's view of an NLP (NlpEvaluator or LegNlp): every call is delegated.
template <class Nlp>
class Adapter : public Ipopt::TNLP {
 public:
  Adapter(const Nlp& nlp, const IpoptSettings& s) : nlp_(nlp), settings_(s) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h,
                    IndexStyleEnum& style) override {
    n = nlp_.variables();
    m = nlp_.constraints();
    nnz_jac = nlp_.jacobian_nonzeros();
    nnz_h = nlp_.hessian_nonzeros();
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    std::vector<double> xl, xu, gl, gu;
    nlp_.bounds(&xl, &xu, &gl, &gu);
    std::copy(xl.begin(), xl.end(), x_l);
    std::copy(xu.begin(), xu.end(), x_u);
    std::copy(gl.begin(), gl.end(), g_l);
    std::copy(gu.begin(), gu.end(), g_u);
    return static_cast<Index>(xl.size()) == n && static_cast<Index>(gl.size()) == m;
  }
  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number*, Number*, Index,
                          bool init_lambda, Number*) override {
    if (!init_x || init_z || init_lambda) return false;
    const std::vector<double> x0 = nlp_.starting_point();
    std::copy(x0.begin(), x0.end(), x);
    return static_cast<Index>(x0.size()) == n;
  }
  bool get_scaling_parameters(Number& obj_scaling, bool& use_x_scaling, Index n, Number* x_scaling,
                              bool& use_g_scaling, Index m, Number* g_scaling) override {
    std::vector<double> xs, gs;
    nlp_.scaling(&obj_scaling, &xs, &gs);
    std::copy(xs.begin(), xs.end(), x_scaling);
    std::copy(gs.begin(), gs.end(), g_scaling);
    use_x_scaling = use_g_scaling = true;
    return static_cast<Index>(xs.size()) == n && static_cast<Index>(gs.size()) == m;
  }
  bool eval_f(Index, const Number* x, bool, Number& f) override {
    f = nlp_.objective(x);
    return std::isfinite(f);
  }
  bool eval_grad_f(Index, const Number* x, bool, Number* grad) override {
    nlp_.objective_gradient(x, grad);
    return true;
  }
  bool eval_g(Index, const Number* x, bool, Index, Number* g) override {
    nlp_.constraint_values(x, g);
    return true;
  }
  bool eval_jac_g(Index, const Number* x, bool, Index, Index nele, Index* rows, Index* cols,
                  Number* values) override {
    if (values == nullptr) {
      for (Index e = 0; e < nele; ++e) {
        rows[e] = nlp_.jacobian_rows()[static_cast<std::size_t>(e)];
        cols[e] = nlp_.jacobian_cols()[static_cast<std::size_t>(e)];
      }
    } else {
      nlp_.jacobian_values(x, values);
    }
    return true;
  }
  bool eval_h(Index, const Number* x, bool, Number sigma, Index, const Number* lambda, bool,
              Index nele, Index* rows, Index* cols, Number* values) override {
    if (values == nullptr) {
      for (Index e = 0; e < nele; ++e) {
        rows[e] = nlp_.hessian_rows()[static_cast<std::size_t>(e)];
        cols[e] = nlp_.hessian_cols()[static_cast<std::size_t>(e)];
      }
    } else {
      nlp_.hessian_values(x, sigma, lambda, values);
    }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*,
                         const Number*, Index, const Number*, const Number*, Number obj,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    x_.assign(x, x + n);
    objective_ = obj;
  }
  bool intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number, Number, Number, Number,
                             Number, Number, Number, Number, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    iterations_ = iter;
    return std::chrono::steady_clock::now() < settings_.deadline;  // false stops Ipopt
  }

  std::vector<double> x_;
  double objective_ = 0.0;
  int iterations_ = 0;

 private:
  const Nlp& nlp_;
  const IpoptSettings& settings_;
};

SolverStatus status_of(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded:
      return SolverStatus::solve_succeeded;
    case Ipopt::Solved_To_Acceptable_Level:
      return SolverStatus::solved_to_acceptable_level;
    case Ipopt::Infeasible_Problem_Detected:
      return SolverStatus::infeasible_problem_detected;
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return SolverStatus::search_direction_becomes_too_small;
    case Ipopt::Diverging_Iterates:
      return SolverStatus::diverging_iterates;
    case Ipopt::User_Requested_Stop:
      return SolverStatus::stopped_at_deadline;
    case Ipopt::Feasible_Point_Found:
      return SolverStatus::feasible_point_found;
    case Ipopt::Maximum_Iterations_Exceeded:
      return SolverStatus::maximum_iterations_exceeded;
    case Ipopt::Restoration_Failed:
      return SolverStatus::restoration_failed;
    case Ipopt::Error_In_Step_Computation:
      return SolverStatus::error_in_step_computation;
    case Ipopt::Maximum_CpuTime_Exceeded:
      return SolverStatus::maximum_cputime_exceeded;
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
      return SolverStatus::not_enough_degrees_of_freedom;
    case Ipopt::Invalid_Problem_Definition:
      return SolverStatus::invalid_problem_definition;
    case Ipopt::Invalid_Option:
      return SolverStatus::invalid_option;
    case Ipopt::Invalid_Number_Detected:
      return SolverStatus::invalid_number_detected;
    default:
      return SolverStatus::internal_error;
  }
}

std::mutex& mumps_mutex() {
  static std::mutex m;
  return m;
}

}  // namespace

// The names of the solver statuses status_of maps Ipopt's return statuses to (smoother.hpp).
const char* to_string(SolverStatus s) {
  switch (s) {
    case SolverStatus::not_run:
      return "not_run";
    case SolverStatus::solve_succeeded:
      return "solve_succeeded";
    case SolverStatus::solved_to_acceptable_level:
      return "solved_to_acceptable_level";
    case SolverStatus::infeasible_problem_detected:
      return "infeasible_problem_detected";
    case SolverStatus::search_direction_becomes_too_small:
      return "search_direction_becomes_too_small";
    case SolverStatus::diverging_iterates:
      return "diverging_iterates";
    case SolverStatus::stopped_at_deadline:
      return "stopped_at_deadline";
    case SolverStatus::feasible_point_found:
      return "feasible_point_found";
    case SolverStatus::maximum_iterations_exceeded:
      return "maximum_iterations_exceeded";
    case SolverStatus::restoration_failed:
      return "restoration_failed";
    case SolverStatus::error_in_step_computation:
      return "error_in_step_computation";
    case SolverStatus::maximum_cputime_exceeded:
      return "maximum_cputime_exceeded";
    case SolverStatus::not_enough_degrees_of_freedom:
      return "not_enough_degrees_of_freedom";
    case SolverStatus::invalid_problem_definition:
      return "invalid_problem_definition";
    case SolverStatus::invalid_option:
      return "invalid_option";
    case SolverStatus::invalid_number_detected:
      return "invalid_number_detected";
    case SolverStatus::initialisation_failed:
      return "initialisation_failed";
    case SolverStatus::internal_error:
      return "internal_error";
  }
  return "unknown";
}

namespace {

template <class Nlp>
IpoptOutcome solve_any(const Nlp& nlp, const IpoptSettings& settings) {
  std::lock_guard<std::mutex> lock(mumps_mutex());
  Ipopt::SmartPtr<Adapter<Nlp>> adapter = new Adapter<Nlp>(nlp, settings);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");  // no banner: the library never prints
  app->Options()->SetIntegerValue("max_iter", settings.max_iterations);
  app->Options()->SetNumericValue("tol", settings.tolerance);
  app->Options()->SetNumericValue("constr_viol_tol", 1e-6);
  app->Options()->SetStringValue("mu_strategy", "adaptive");
  // The leg NLP gives first derivatives only (hessian_nonzeros() == 0): Ipopt's L-BFGS then.
  app->Options()->SetStringValue("hessian_approximation",
                                 nlp.hessian_nonzeros() > 0 ? "exact" : "limited-memory");
  // Variables and constraints scaled by their typical sizes (NlpEvaluator::scaling): about 40 %
  // fewer iterations on the shipped maps than Ipopt's gradient-based scaling.
  app->Options()->SetStringValue("nlp_scaling_method", "user-scaling");
  // With MUMPS's automatic ordering (SCOTCH is linked here) the same problem gave different
  // iterates from run to run (seen on the strait, seed 7: 4 distinct results in 8 runs); with AMD
  // all 8 agreed to the bit. Determinism is a requirement (issue #9), so AMD.
  app->Options()->SetIntegerValue("mumps_pivot_order", 0);
  IpoptOutcome out;
  if (app->Initialize("") !=
      Ipopt::Solve_Succeeded) {  // "": never read an ipopt.opt from the working directory
    out.status = SolverStatus::initialisation_failed;
    return out;
  }
  const Ipopt::ApplicationReturnStatus st =
      app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(adapter)));
  out.status = status_of(st);
  out.converged = st == Ipopt::Solve_Succeeded || st == Ipopt::Solved_To_Acceptable_Level;
  out.iterations = adapter->iterations_;
  out.objective = adapter->objective_;
  out.x = adapter->x_;
  return out;
}

}  // namespace

IpoptOutcome solve_nlp(const NlpEvaluator& nlp, const IpoptSettings& settings) {
  return solve_any(nlp, settings);
}

IpoptOutcome solve_nlp(const LegNlp& nlp, const IpoptSettings& settings) {
  return solve_any(nlp, settings);
}

}  // namespace dqsd::smooth
