#include "auvplan/optimizer.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "auvplan/detail/check.hpp"

namespace auvplan {

void validate_problem(const Problem& problem) {
    const int d = problem.dimension();
    if (d < 1) detail::fail_argument("dimension", d, "must be at least 1");
    const Eigen::VectorXd lb = problem.lower_bounds(), ub = problem.upper_bounds();
    if (lb.size() != d || ub.size() != d)
        detail::fail_argument("bounds.shape[0]", lb.size(), "must equal the dimension (" + std::to_string(d) + ")");
    for (int i = 0; i < d; ++i) {
        // The width too: the solvers scale by it (+-1.7e308 has an infinite one).
        if (!std::isfinite(lb(i)) || !std::isfinite(ub(i)) || !(lb(i) < ub(i)) || !std::isfinite(ub(i) - lb(i)))
            detail::fail_argument("bounds[" + std::to_string(i) + "]",
                                  "(" + detail::to_text(lb(i)) + ", " + detail::to_text(ub(i)) + ")",
                                  "needs finite lower < upper, with a finite width upper - lower");
    }
}

std::string to_string(Status status) {
    switch (status) {
        case Status::Converged: return "converged";
        case Status::MaxIterations: return "max_iterations";
        case Status::MaxEvaluations: return "max_evaluations";
        case Status::TimeLimit: return "time_limit";
        case Status::Stopped: return "stopped";
        case Status::Failure: return "failure";
    }
    return "failure";
}

namespace {
double quantile(const std::vector<double>& sorted, double q) {
    if (sorted.empty()) return std::nan("");
    const double pos = q * static_cast<double>(sorted.size() - 1);
    const auto lo = static_cast<std::size_t>(std::floor(pos));
    const auto hi = std::min(lo + 1, sorted.size() - 1);
    const double f = pos - static_cast<double>(lo);
    return sorted[lo] * (1.0 - f) + sorted[hi] * f;
}
}  // namespace

void IterationLog::record(int it, long evals, double best_cost, double best_viol, const Eigen::VectorXd& best_point,
                          std::vector<double> costs) {
    std::sort(costs.begin(), costs.end());
    best_x.push_back(best_point);
    iteration.push_back(it);
    evaluations.push_back(evals);
    best.push_back(best_cost);
    best_violation.push_back(best_viol);
    mean.push_back(costs.empty() ? std::nan("")
                                 : std::accumulate(costs.begin(), costs.end(), 0.0) / static_cast<double>(costs.size()));
    q25.push_back(quantile(costs, 0.25));
    median.push_back(quantile(costs, 0.5));
    q75.push_back(quantile(costs, 0.75));
    worst.push_back(costs.empty() ? std::nan("") : costs.back());
}

bool IterationLog::operator==(const IterationLog& o) const {
    return iteration == o.iteration && evaluations == o.evaluations && best == o.best &&
           best_violation == o.best_violation && mean == o.mean && q25 == o.q25 && median == o.median &&
           q75 == o.q75 && worst == o.worst &&
           std::equal(best_x.begin(), best_x.end(), o.best_x.begin(), o.best_x.end(),
                      [](const Eigen::VectorXd& a, const Eigen::VectorXd& b) { return a.size() == b.size() && a == b; });
}

}  // namespace auvplan
