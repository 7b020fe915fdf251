#pragma once
// The problem/solver interface. An optimiser sees only a box-bounded problem with evaluate(x)
// and knows nothing of AUVs; planners build problems and pick a solver by a stable name.
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace auvplan {

/// One evaluation: the cost to minimise and, for problems with constraints folded into the cost
/// as penalties, the raw constraint violation (0 when satisfied), kept for the logs.
struct Evaluation {
    double cost = 0.0;
    double violation = 0.0;
    Evaluation() = default;
    Evaluation(double cost_, double violation_ = 0.0) : cost(cost_), violation(violation_) {}  // NOLINT: implicit on purpose
};

/// A box-bounded minimisation problem. evaluate() must be callable from the solver's thread
/// and may throw; the exception then leaves solve() unchanged.
class Problem {
public:
    virtual ~Problem() = default;
    virtual int dimension() const = 0;
    virtual Eigen::VectorXd lower_bounds() const = 0;
    virtual Eigen::VectorXd upper_bounds() const = 0;
    virtual Evaluation evaluate(const Eigen::VectorXd& x) const = 0;
};

/// Checks a problem's bounds: dimension >= 1, finite, lower < upper. Throws invalid_argument.
void validate_problem(const Problem& problem);

/// Why a solver stopped: ordinary outcomes, never exceptions.
enum class Status {
    Converged,        ///< a tolerance or the target cost was reached
    MaxIterations,    ///< the iteration count ran out
    MaxEvaluations,   ///< the evaluation budget ran out
    TimeLimit,        ///< the wall-clock limit ran out
    Stopped,          ///< the callback asked to stop
    Failure,          ///< the solver gave up (e.g. NLopt roundoff); best found is still returned
};
std::string to_string(Status status);

/// Per-iteration log. For population solvers an iteration is one generation; for NLopt it is a
/// block of evaluations (see NloptOptions::log_interval), the "population" being that block.
struct IterationLog {
    std::vector<int> iteration;
    std::vector<long> evaluations;      ///< cumulative evaluations at the end of the iteration
    std::vector<double> best;           ///< best cost found so far
    std::vector<double> best_violation; ///< the violation of that best point
    std::vector<double> mean;           ///< population (block) cost: mean and quantiles
    std::vector<double> q25;
    std::vector<double> median;
    std::vector<double> q75;
    std::vector<double> worst;
    /// The best point so far at each entry, so that a planner can tell what its cost was made of
    /// (the per-constraint violations of the paper's Fig. 3b) without re-running the solver.
    std::vector<Eigen::VectorXd> best_x;

    std::size_t size() const { return iteration.size(); }
    /// Appends an entry summarising the costs of one iteration's population.
    void record(int it, long evals, double best_cost, double best_viol, const Eigen::VectorXd& best_point,
                std::vector<double> population_costs);
    bool operator==(const IterationLog& other) const;
};

/// What a solve returns.
struct Result {
    Eigen::VectorXd x;           ///< best point
    double cost = std::numeric_limits<double>::infinity();
    double violation = 0.0;      ///< violation at x
    Status status = Status::Failure;
    long evaluations = 0;
    int iterations = 0;
    std::uint64_t seed = 0;      ///< the seed the run used
    double wall_time = 0.0;      ///< seconds (not part of the log, so logs compare exactly)
    std::string solver;          ///< the solver's stable name
    IterationLog log;
};

/// Called after each logged iteration with the log so far; return false to stop the solver.
using IterationCallback = std::function<bool(const IterationLog&)>;

/// A solver: options fixed at construction, solve() is const and re-entrant.
class Optimizer {
public:
    virtual ~Optimizer() = default;
    virtual std::string name() const = 0;
    virtual Result solve(const Problem& problem) const = 0;
};

}  // namespace auvplan
