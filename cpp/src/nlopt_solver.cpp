#include "auvplan/nlopt_solver.hpp"

#include <nlopt.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <memory>
#include <string>

#include "auvplan/detail/check.hpp"
#include "auvplan/detail/random.hpp"
#include "auvplan/error.hpp"

namespace auvplan {

namespace {

bool is_offered(const std::string& name) {
    // Derivative-free (GN_/LN_) algorithms that run on a bare box-bounded problem. Left out:
    // MLSL and AUGLAG need a subsidiary optimiser; AGS is limited to low dimensions; NEWUOA
    // ignores bounds and NEWUOA_BOUND can loop forever inside NLopt 2.7 when a bound is active.
    if (name.rfind("GN_", 0) != 0 && name.rfind("LN_", 0) != 0) return false;
    return name.find("MLSL") == std::string::npos && name.find("AUGLAG") == std::string::npos &&
           name.find("NEWUOA") == std::string::npos && name != "GN_AGS";
}

nlopt_algorithm algorithm_from_name(const std::string& name) {
    for (int a = 0; a < NLOPT_NUM_ALGORITHMS; ++a) {
        const char* s = nlopt_algorithm_to_string(static_cast<nlopt_algorithm>(a));
        if (s != nullptr && name == s && is_offered(name)) return static_cast<nlopt_algorithm>(a);
    }
    std::string known;
    for (const auto& k : nlopt_algorithms()) known += (known.empty() ? "" : ", ") + k;
    detail::fail_argument("algorithm", "'" + name + "'", "unknown or unsupported NLopt algorithm; known: " + known);
}

struct OptDeleter {
    void operator()(nlopt_opt opt) const { nlopt_destroy(opt); }
};

/// State shared with the C callback: the problem, the running best, the log, and any
/// exception the objective threw (re-thrown once NLopt has returned).
struct RunState {
    const Problem* problem;
    const NloptOptions* options;
    nlopt_opt opt;
    Result* result;
    std::vector<double> block;
    int interval;
    bool stopped_by_callback = false;
    bool budget_spent = false;
    std::exception_ptr error;
};

double objective(unsigned n, const double* x, double* /*grad*/, void* data) {
    auto& st = *static_cast<RunState*>(data);
    try {
        // Some algorithms (CRS2) overshoot maxeval by a few evaluations: hold the budget here.
        if (st.result->evaluations >= st.options->max_evaluations) {
            st.budget_spent = true;
            nlopt_force_stop(st.opt);
            return HUGE_VAL;
        }
        const Eigen::VectorXd xv = Eigen::Map<const Eigen::VectorXd>(x, static_cast<Eigen::Index>(n));
        const Evaluation e = st.problem->evaluate(xv);
        const double cost = std::isnan(e.cost) ? HUGE_VAL : e.cost;
        Result& r = *st.result;
        ++r.evaluations;
        if (cost < r.cost || r.evaluations == 1) {
            r.cost = cost;
            r.violation = e.violation;
            r.x = xv;
        }
        st.block.push_back(cost);
        if (static_cast<int>(st.block.size()) >= st.interval) {
            ++r.iterations;
            r.log.record(r.iterations, r.evaluations, r.cost, r.violation, r.x, st.block);
            st.block.clear();
            if (st.options->callback && !st.options->callback(r.log)) {
                st.stopped_by_callback = true;
                nlopt_force_stop(st.opt);
            }
        }
        return cost;
    } catch (...) {
        st.error = std::current_exception();
        nlopt_force_stop(st.opt);
        return HUGE_VAL;
    }
}

}  // namespace

std::vector<std::string> nlopt_algorithms() {
    std::vector<std::string> names;
    for (int a = 0; a < NLOPT_NUM_ALGORITHMS; ++a) {
        const char* s = nlopt_algorithm_to_string(static_cast<nlopt_algorithm>(a));
        if (s != nullptr && is_offered(s)) names.emplace_back(s);
    }
    return names;
}

void NloptOptions::validate() const {
    algorithm_from_name(algorithm);
    if (max_evaluations < 1) detail::fail_argument("max_evaluations", max_evaluations, "must be at least 1");
    if (!(time_limit > 0.0)) detail::fail_argument("time_limit", time_limit, "must be positive (inf for none)");
    detail::require_non_negative("xtol_rel", xtol_rel);
    detail::require_non_negative("ftol_rel", ftol_rel);
    if (population < 0) detail::fail_argument("population", population, "must be non-negative");
    if (log_interval < 0) detail::fail_argument("log_interval", log_interval, "must be non-negative");
}

NloptOptimizer::NloptOptimizer(NloptOptions options) : options_(std::move(options)) { options_.validate(); }

Result NloptOptimizer::solve(const Problem& problem) const {
    validate_problem(problem);
    const NloptOptions& o = options_;
    const int d = problem.dimension();
    const Eigen::VectorXd lb = problem.lower_bounds(), ub = problem.upper_bounds();
    Eigen::VectorXd x(d);
    if (o.initial_point.size() > 0) {
        if (o.initial_point.size() != d)
            detail::fail_argument("initial_point.size", o.initial_point.size(),
                                  "must equal the dimension (" + std::to_string(d) + ")");
        for (int k = 0; k < d; ++k)
            if (!std::isfinite(o.initial_point(k)))
                detail::fail_argument("initial_point[" + std::to_string(k) + "]", o.initial_point(k), "must be finite");
        x = o.initial_point.cwiseMax(lb).cwiseMin(ub);
    } else {
        detail::Rng rng(o.seed);
        for (int k = 0; k < d; ++k) x(k) = rng.uniform(lb(k), ub(k));
    }

    std::unique_ptr<nlopt_opt_s, OptDeleter> opt(nlopt_create(algorithm_from_name(o.algorithm), static_cast<unsigned>(d)));
    if (!opt) throw SolverError("NLopt could not create " + o.algorithm + " for dimension " + std::to_string(d));
    Result result;
    result.solver = name();
    result.seed = o.seed;
    result.x = x;
    RunState st{&problem, &o, opt.get(), &result, {}, o.log_interval > 0 ? o.log_interval : 100, false, false, nullptr};
    nlopt_set_lower_bounds(opt.get(), lb.data());
    nlopt_set_upper_bounds(opt.get(), ub.data());
    nlopt_set_min_objective(opt.get(), objective, &st);
    nlopt_set_maxeval(opt.get(), static_cast<int>(std::min<long>(o.max_evaluations, 2147483647L)));
    if (std::isfinite(o.time_limit)) nlopt_set_maxtime(opt.get(), o.time_limit);
    if (o.xtol_rel > 0.0) nlopt_set_xtol_rel(opt.get(), o.xtol_rel);
    if (o.ftol_rel > 0.0) nlopt_set_ftol_rel(opt.get(), o.ftol_rel);
    if (o.population > 0) nlopt_set_population(opt.get(), static_cast<unsigned>(o.population));

    const auto clock_start = std::chrono::steady_clock::now();
    // NLopt's generator is per thread in Debian's build; seeding it right before the run
    // makes the run reproducible (NLopt takes an unsigned long).
    nlopt_srand(static_cast<unsigned long>(o.seed));
    double minf = HUGE_VAL;
    const nlopt_result code = nlopt_optimize(opt.get(), x.data(), &minf);
    result.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_start).count();
    if (st.error) std::rethrow_exception(st.error);
    if (!st.block.empty()) {
        ++result.iterations;
        result.log.record(result.iterations, result.evaluations, result.cost, result.violation, result.x, st.block);
    }
    switch (code) {
        case NLOPT_SUCCESS:
        case NLOPT_STOPVAL_REACHED:
        case NLOPT_FTOL_REACHED:
        case NLOPT_XTOL_REACHED: result.status = Status::Converged; break;
        case NLOPT_MAXEVAL_REACHED: result.status = Status::MaxEvaluations; break;
        case NLOPT_MAXTIME_REACHED: result.status = Status::TimeLimit; break;
        case NLOPT_FORCED_STOP: result.status = st.budget_spent ? Status::MaxEvaluations : Status::Stopped; break;
        // BOBYQA and friends report roundoff once they have converged to machine precision;
        // NLopt documents the result as still useful.
        case NLOPT_ROUNDOFF_LIMITED: result.status = Status::Converged; break;
        case NLOPT_FAILURE: result.status = Status::Failure; break;
        case NLOPT_INVALID_ARGS:
        case NLOPT_OUT_OF_MEMORY:
        default:
            throw SolverError("NLopt " + o.algorithm + " failed: " + std::string(nlopt_result_to_string(code)));
    }
    if (result.evaluations == 0) {  // some algorithms may return before evaluating: report x
        const Evaluation e = problem.evaluate(x);
        result.evaluations = 1;
        result.cost = e.cost;
        result.violation = e.violation;
        result.x = x;
    }
    return result;
}

}  // namespace auvplan
