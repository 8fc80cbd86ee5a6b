// SPDX-License-Identifier: GPL-3.0-or-later
// Submap_2: the default model of CGAL's MixedIntegerProgramTraits, GLPK with a time limit, a
// work limit and a status that tells an infeasible program from one the solver gave up on.
#ifndef CGAL_SUBMAP_2_GLPK_MIXED_INTEGER_PROGRAM_TRAITS_H
#define CGAL_SUBMAP_2_GLPK_MIXED_INTEGER_PROGRAM_TRAITS_H

#include <CGAL/Mixed_integer_program_traits.h>

#include <glpk.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Submap_2 {

/// \ingroup PkgSubmap2Ref
/// How a program ended.
enum class Program_status {
  OPTIMAL,       ///< solved to optimality: the solution values are set
  INFEASIBLE,    ///< proven to have no (integer) solution
  LIMIT_REACHED, ///< the time limit or the work limit came first
  FAILED         ///< unbounded, or the solver failed; `error_message()` says how
};

/// \ingroup PkgSubmap2Ref
/// A model of CGAL's `MixedIntegerProgramTraits` concept over GLPK, the default solver of every
/// program of the package. It differs from `CGAL::GLPK_mixed_integer_program_traits` in what
/// the package needs to bound and trust its solves:
/// - `set_time_limit()` bounds the solve: the LP relaxation under GLPK's `tm_lim`, then branch
///   and cut from its basis, stopped by a callback at the deadline;
/// - `set_work_limit()` bounds it by `work()`, a count that, unlike the clock, is the same on
///   every run and under any load;
/// - `status()` reports how the solve ended. CGAL 5.5's model returns `true` with the values of
///   no solution when `glp_intopt()` ends normally on a program whose relaxation is feasible but
///   that has no integer solution (`glp_mip_status()` is then `GLP_NOFEAS`); here `solve()`
///   returns `true` only for an optimal solution;
/// - GLPK prints nothing;
/// - `release_thread_resources()` frees GLPK's environment of a thread that is about to end.
template <class FT = double>
class GLPK_mixed_integer_program_traits : public CGAL::Mixed_integer_program_traits<FT>
{
  using Base = CGAL::Mixed_integer_program_traits<FT>;

public:
  using Variable = typename Base::Variable;                   ///< as in `MixedIntegerProgramTraits`
  using Linear_constraint = typename Base::Linear_constraint; ///< as in `MixedIntegerProgramTraits`
  using Linear_objective = typename Base::Linear_objective;   ///< as in `MixedIntegerProgramTraits`

  /// Frees what GLPK keeps for the calling thread (its environment, made at the thread's first
  /// program). `submap_model_2()` calls it before each thread it started ends; on a thread that
  /// made no program it does nothing.
  static void release_thread_resources() { glp_free_env(); }

  /// Limits every later `solve()` to `seconds` (infinity, the default: no limit).
  void set_time_limit(double seconds) { m_time_limit = seconds; }
  /// Limits every later `solve()` to `units` of `work()` (infinity, the default: no limit).
  void set_work_limit(double units) { m_work_limit = units; }
  /// How the last `solve()` ended.
  Program_status status() const { return m_status; }
  /// The work of the last `solve()`: the matrix's nonzeros times the simplex iterations plus 10
  /// per branch-and-bound subproblem. A simplex iteration reads the matrix, and so does the
  /// branching at a subproblem. The branching is by pseudocosts, whose first estimate for a
  /// column is at most 30 dual simplex iterations on a copy of the program for each branch:
  /// those are not in the count, at most 60 iterations a column in a solve. Over the solves of
  /// real faces' programs that took over 20 ms, 80 % took 0.3 to 1.7 times this count's
  /// least-squares fit to their time under GLPK's default branching, and pseudocosts take less
  /// than half of that (doc/pipeline.md, "Robustness").
  double work() const { return m_work; }

  /// Solves the program. \returns `true` if it found an optimal solution, whose values are then
  /// set on the variables (integers rounded to the nearest integer).
  bool solve() override
  {
    Base::error_message_.clear();
    m_status = Program_status::FAILED;
    m_work = 0;
    glp_term_out(GLP_OFF);
    glp_prob* lp = glp_create_prob();
    if(!lp) {
      Base::error_message_ = "GLPK could not create a program";
      return false;
    }
    const int columns = static_cast<int>(Base::variables_.size());
    const int rows = static_cast<int>(Base::constraints_.size());
    bool integer = false;
    if(columns > 0) glp_add_cols(lp, columns);
    for(int i = 0; i < columns; ++i) {
      const Variable* v = Base::variables_[i];
      const int kind = v->variable_type() == Variable::INTEGER ? GLP_IV
                     : v->variable_type() == Variable::BINARY  ? GLP_BV : GLP_CV;
      glp_set_col_kind(lp, i + 1, kind);
      integer |= kind != GLP_CV;
      FT lb, ub;
      v->get_bounds(lb, ub);
      glp_set_col_bnds(lp, i + 1, bound_type(lb, ub), lb, ub);
    }
    // The matrix in one call: GLPK's row-by-row setters search each row.
    std::vector<int> ia{0}, ja{0};
    std::vector<double> ar{0.0};
    if(rows > 0) glp_add_rows(lp, rows);
    for(int r = 0; r < rows; ++r) {
      const Linear_constraint* c = Base::constraints_[r];
      for(const auto& [v, a] : c->coefficients()) {
        ia.push_back(r + 1);
        ja.push_back(v->index() + 1);
        ar.push_back(a);
      }
      FT lb, ub;
      c->get_bounds(lb, ub);
      glp_set_row_bnds(lp, r + 1, bound_type(lb, ub), lb, ub);
    }
    const double nonzeros = std::max<double>(1, double(ia.size()) - 1);
    glp_load_matrix(lp, static_cast<int>(ia.size()) - 1, ia.data(), ja.data(), ar.data());
    for(const auto& [v, a] : Base::objective_->coefficients()) glp_set_obj_coef(lp, v->index() + 1, a);
    glp_set_obj_dir(lp, Base::objective_->sense() == Linear_objective::MINIMIZE ? GLP_MIN : GLP_MAX);

    // The relaxation first, by the simplex method under the time limit (without GLPK's
    // presolver, which takes no limit: 5 s for the 10^5-vertex zigzag's corner program), then
    // branch and cut from its optimal basis, stopped from its callback at the deadline or the
    // work limit.
    const auto start = std::chrono::steady_clock::now();
    Limits limits{start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(std::min(m_time_limit, 1e9))),
                  m_work_limit / nonzeros, false};
    const auto milliseconds_left = [&] {
      const double ms = std::chrono::duration<double, std::milli>(limits.end - std::chrono::steady_clock::now()).count();
      return ms >= 2e9 ? std::numeric_limits<int>::max() : static_cast<int>(std::max(1.0, std::ceil(ms)));
    };
    int code = 0, solution = GLP_UNDEF;
    glp_smcp simplex;
    glp_init_smcp(&simplex);
    simplex.msg_lev = GLP_MSG_OFF;
    simplex.presolve = GLP_OFF; // the presolver knows no time limit
    simplex.tm_lim = milliseconds_left();
    simplex.it_lim = limits.steps >= 2e9 ? std::numeric_limits<int>::max() : static_cast<int>(std::max(1.0, limits.steps));
    code = glp_simplex(lp, &simplex);
    limits.stopped = code == GLP_EITLIM;
    if(code == 0) solution = glp_get_status(lp);
    if(integer && code == 0 && solution == GLP_OPT) {
      glp_iocp parm;
      glp_init_iocp(&parm);
      parm.msg_lev = GLP_MSG_OFF;
      // Pseudocosts, not GLPK's default Driebeck-Tomlin rule, whose tableau row per fractional
      // column at every branching was most of the time of the hard faces (doc/benchmarks.md,
      // "GLPK's branching rule"): the same work counted, under half the time.
      parm.br_tech = GLP_BR_PCH;
      parm.tm_lim = milliseconds_left();
      parm.cb_func = &stop_at_limits;
      parm.cb_info = &limits;
      code = glp_intopt(lp, &parm);
      solution = code == 0 ? glp_mip_status(lp) : GLP_UNDEF;
    }
    m_work = nonzeros * (glp_get_it_cnt(lp) + 10.0 * limits.subproblems);
    if(limits.stopped || code == GLP_ETMLIM || code == GLP_ESTOP) {
      m_status = Program_status::LIMIT_REACHED;
      Base::error_message_ = limits.stopped ? "GLPK reached the work limit" : "GLPK reached the time limit";
    } else if(code == 0 && (solution == GLP_NOFEAS || solution == GLP_INFEAS)) {
      m_status = Program_status::INFEASIBLE;
      Base::error_message_ = "the program has no feasible solution";
    } else if(code == 0 && solution == GLP_OPT) {
      m_status = Program_status::OPTIMAL;
      Base::result_.resize(columns);
      for(int i = 0; i < columns; ++i) {
        Variable* v = Base::variables_[i];
        double x = integer ? glp_mip_col_val(lp, i + 1) : glp_get_col_prim(lp, i + 1);
        if(v->variable_type() != Variable::CONTINUOUS) x = std::round(x);
        v->set_solution_value(x);
        Base::result_[i] = x;
      }
    } else {
      Base::error_message_ = solution == GLP_UNBND
                               ? "the program is unbounded"
                               : "GLPK failed (return code " + std::to_string(code) + ", status " + std::to_string(solution) + ")";
    }
    glp_delete_prob(lp);
    return m_status == Program_status::OPTIMAL;
  }

private:
  // What stops a solve: the deadline, and the work limit over the nonzeros (simplex iterations
  // plus 10 per subproblem).
  struct Limits
  {
    std::chrono::steady_clock::time_point end;
    double steps;
    bool stopped; // by the work limit
    int subproblems = 0;
  };

  static void stop_at_limits(glp_tree* tree, void* info)
  {
    auto& limits = *static_cast<Limits*>(info);
    int active, current;
    glp_ios_tree_size(tree, &active, &current, &limits.subproblems);
    if(glp_get_it_cnt(glp_ios_get_prob(tree)) + 10.0 * limits.subproblems >= limits.steps) {
      limits.stopped = true;
      glp_ios_terminate(tree);
    } else if(std::chrono::steady_clock::now() >= limits.end) {
      glp_ios_terminate(tree);
    }
  }

  static int bound_type(FT lb, FT ub)
  {
    const bool low = lb > -Variable::infinity(), up = ub < Variable::infinity();
    if(low && up) return lb == ub ? GLP_FX : GLP_DB;
    return low ? GLP_LO : up ? GLP_UP : GLP_FR;
  }

  double m_time_limit = std::numeric_limits<double>::infinity();
  double m_work_limit = std::numeric_limits<double>::infinity();
  double m_work = 0;
  Program_status m_status = Program_status::FAILED;
};

} // namespace Submap_2
} // namespace CGAL

#endif // CGAL_SUBMAP_2_GLPK_MIXED_INTEGER_PROGRAM_TRAITS_H
