#pragma once
// Standard optimisation test functions as Problems: for checking and benchmarking solvers.
#include <string>
#include <vector>

#include "auvplan/optimizer.hpp"

namespace auvplan {

/// sphere Σx², rastrigin 10d + Σ(x² - 10cos 2πx), rosenbrock Σ100(x_{i+1}-x_i²)² + (1-x_i)²,
/// ackley -20exp(-0.2 sqrt(Σx²/d)) - exp(Σcos 2πx / d) + 20 + e. Minimum 0 at 0 (rosenbrock: at 1).
class TestFunction final : public Problem {
public:
    /// name one of test_function_names(); bounds lower < upper, same size.
    TestFunction(const std::string& name, Eigen::VectorXd lower, Eigen::VectorXd upper);
    /// The function on its customary box: sphere/rastrigin [-5.12, 5.12], rosenbrock [-5, 10],
    /// ackley [-32.768, 32.768].
    static TestFunction standard(const std::string& name, int dimension);

    int dimension() const override { return static_cast<int>(lower_.size()); }
    Eigen::VectorXd lower_bounds() const override { return lower_; }
    Eigen::VectorXd upper_bounds() const override { return upper_; }
    Evaluation evaluate(const Eigen::VectorXd& x) const override;
    const std::string& name() const { return name_; }
    /// Where the minimum (0) lies.
    Eigen::VectorXd minimizer() const;

private:
    enum class Kind { Sphere, Rastrigin, Rosenbrock, Ackley } kind_;
    std::string name_;
    Eigen::VectorXd lower_, upper_;
};

std::vector<std::string> test_function_names();

}  // namespace auvplan
