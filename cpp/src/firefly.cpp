#include "auvplan/firefly.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "auvplan/detail/check.hpp"
#include "auvplan/detail/random.hpp"

namespace auvplan {

namespace {
constexpr int kMaxPopulation = 100000;
}  // namespace

void FireflyOptions::validate() const {
    // Sizes that drive memory are bounded before anything is allocated (a population of 1e9
    // would be a std::bad_alloc, or the machine's memory, otherwise).
    if (population < 2 || population > kMaxPopulation)
        detail::fail_argument("population", population, "must lie in [2, " + std::to_string(kMaxPopulation) + "]");
    if (iterations < 0) detail::fail_argument("iterations", iterations, "must be non-negative");
    detail::require_non_negative("beta0", beta0);
    detail::require_non_negative("gamma", gamma);
    detail::require_non_negative("alpha0", alpha0);
    if (!(kappa > 0.0 && kappa <= 1.0)) detail::fail_argument("kappa", kappa, "must lie in (0, 1]");
    if (!(time_limit > 0.0)) detail::fail_argument("time_limit", time_limit, "must be positive (inf for none)");
    if (max_evaluations < 0) detail::fail_argument("max_evaluations", max_evaluations, "must be non-negative");
    if (max_evaluations > 0 && max_evaluations < population)
        detail::fail_argument("max_evaluations", max_evaluations,
                              "must be 0 (no limit) or at least population = " + std::to_string(population) +
                                  " (the first generation)");
    if (initial_population.rows() > population)
        detail::fail_argument("initial_population.shape[0]", initial_population.rows(),
                              "must not exceed population = " + std::to_string(population));
}

FireflyOptimizer::FireflyOptimizer(FireflyOptions options) : options_(std::move(options)) { options_.validate(); }

Result FireflyOptimizer::solve(const Problem& problem) const {
    validate_problem(problem);
    const FireflyOptions& o = options_;
    const int d = problem.dimension();
    const int n = o.population;
    if (o.initial_population.rows() > 0 && o.initial_population.cols() != d)
        detail::fail_argument("initial_population.shape[1]", o.initial_population.cols(),
                              "must equal the dimension (" + std::to_string(d) + ")");
    for (Eigen::Index r = 0; r < o.initial_population.rows(); ++r)
        for (Eigen::Index c = 0; c < d; ++c)
            if (!std::isfinite(o.initial_population(r, c)))
                detail::fail_argument("initial_population[" + std::to_string(r) + "][" + std::to_string(c) + "]",
                                      o.initial_population(r, c), "must be finite");
    const auto clock_start = std::chrono::steady_clock::now();
    auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_start).count(); };

    const Eigen::VectorXd lb = problem.lower_bounds(), width = problem.upper_bounds() - lb;
    detail::Rng rng(o.seed);
    // Fireflies live in the unit box; x = lb + u ∘ width.
    Eigen::MatrixXd u(d, n), start(d, n);
    for (int i = 0; i < n; ++i) {
        if (i < o.initial_population.rows())
            u.col(i) = ((o.initial_population.row(i).transpose() - lb).cwiseQuotient(width)).cwiseMax(0.0).cwiseMin(1.0);
        else
            for (int k = 0; k < d; ++k) u(k, i) = rng.uniform01();
    }

    Result result;
    result.solver = name();
    result.seed = o.seed;
    std::vector<double> cost(static_cast<std::size_t>(n)), viol(static_cast<std::size_t>(n));
    Eigen::VectorXd best_u = u.col(0);
    auto to_x = [&](const Eigen::VectorXd& unit) -> Eigen::VectorXd { return lb + unit.cwiseProduct(width); };
    auto evaluate_all = [&] {
        for (int i = 0; i < n; ++i) {
            const Evaluation e = problem.evaluate(to_x(u.col(i)));
            cost[static_cast<std::size_t>(i)] = std::isnan(e.cost) ? std::numeric_limits<double>::infinity() : e.cost;
            viol[static_cast<std::size_t>(i)] = e.violation;
            ++result.evaluations;
            if (cost[static_cast<std::size_t>(i)] < result.cost || result.evaluations == 1) {
                result.cost = cost[static_cast<std::size_t>(i)];
                result.violation = e.violation;
                best_u = u.col(i);
            }
        }
    };
    evaluate_all();
    result.log.record(0, result.evaluations, result.cost, result.violation, to_x(best_u), cost);

    // r_ij is measured in the unit box and divided by sqrt(d), so r lies in [0, 1] whatever the
    // dimension and γ keeps one meaning.
    const double inv_d = 1.0 / d;
    result.status = Status::MaxIterations;
    double alpha = o.alpha0;
    const bool stop_at_start = o.callback && !o.callback(result.log);
    if (stop_at_start) result.status = Status::Stopped;
    for (int t = 1; t <= o.iterations && !stop_at_start; ++t) {
        if (elapsed() >= o.time_limit) { result.status = Status::TimeLimit; break; }
        if (o.max_evaluations > 0 && result.evaluations + n > o.max_evaluations) { result.status = Status::MaxEvaluations; break; }
        start = u;  // brightness and positions of the generation's start attract
        const auto brightest = static_cast<int>(std::min_element(cost.begin(), cost.end()) - cost.begin());
        for (int i = 0; i < n; ++i) {
            bool moved = false;
            for (int j = 0; j < n; ++j) {
                if (!(cost[static_cast<std::size_t>(j)] < cost[static_cast<std::size_t>(i)])) continue;
                const double r2 = (start.col(j) - u.col(i)).squaredNorm() * inv_d;
                const double beta = o.beta0 * std::exp(-o.gamma * r2);
                for (int k = 0; k < d; ++k) u(k, i) += beta * (start(k, j) - u(k, i));
                moved = true;
            }
            if (moved || i == brightest)
                for (int k = 0; k < d; ++k) u(k, i) += alpha * (rng.uniform01() - 0.5);
            u.col(i) = u.col(i).cwiseMax(0.0).cwiseMin(1.0);
        }
        evaluate_all();
        // Elitism: the best point ever seen stays in the population.
        const auto worst = std::max_element(cost.begin(), cost.end()) - cost.begin();
        if (*std::min_element(cost.begin(), cost.end()) > result.cost) {
            u.col(worst) = best_u;
            cost[static_cast<std::size_t>(worst)] = result.cost;
            viol[static_cast<std::size_t>(worst)] = result.violation;
        }
        result.iterations = t;
        result.log.record(t, result.evaluations, result.cost, result.violation, to_x(best_u), cost);
        alpha *= o.kappa;
        if (o.callback && !o.callback(result.log)) { result.status = Status::Stopped; break; }
    }
    result.x = to_x(best_u);
    result.wall_time = elapsed();
    return result;
}

}  // namespace auvplan
