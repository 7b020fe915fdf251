#include "auvplan/test_functions.hpp"

#include <cmath>

#include "auvplan/detail/check.hpp"
#include "auvplan/units.hpp"

namespace auvplan {

std::vector<std::string> test_function_names() { return {"sphere", "rastrigin", "rosenbrock", "ackley"}; }

TestFunction::TestFunction(const std::string& name, Eigen::VectorXd lower, Eigen::VectorXd upper)
    : kind_(Kind::Sphere), name_(name), lower_(std::move(lower)), upper_(std::move(upper)) {
    if (name == "sphere") kind_ = Kind::Sphere;
    else if (name == "rastrigin") kind_ = Kind::Rastrigin;
    else if (name == "rosenbrock") kind_ = Kind::Rosenbrock;
    else if (name == "ackley") kind_ = Kind::Ackley;
    else detail::fail_argument("objective", "'" + name + "'",
                               "unknown test function; known: sphere, rastrigin, rosenbrock, ackley (or a callable)");
    if (lower_.size() != upper_.size())
        detail::fail_argument("upper.size", upper_.size(), "must equal lower.size = " + std::to_string(lower_.size()));
    validate_problem(*this);
}

TestFunction TestFunction::standard(const std::string& name, int dimension) {
    if (dimension < 1) detail::fail_argument("dimension", dimension, "must be at least 1");
    double lo = -5.12, hi = 5.12;
    if (name == "rosenbrock") { lo = -5.0; hi = 10.0; }
    if (name == "ackley") { lo = -32.768; hi = 32.768; }
    return TestFunction(name, Eigen::VectorXd::Constant(dimension, lo), Eigen::VectorXd::Constant(dimension, hi));
}

Evaluation TestFunction::evaluate(const Eigen::VectorXd& x) const {
    if (x.size() != lower_.size())
        detail::fail_argument("x.size", x.size(), "must equal the dimension (" + std::to_string(lower_.size()) + ")");
    constexpr double kTwoPi = 2.0 * units::kPi;
    const auto d = static_cast<double>(x.size());
    switch (kind_) {
        case Kind::Sphere: return x.squaredNorm();
        case Kind::Rastrigin: {
            double s = 10.0 * d;
            for (Eigen::Index i = 0; i < x.size(); ++i) s += x(i) * x(i) - 10.0 * std::cos(kTwoPi * x(i));
            return s;
        }
        case Kind::Rosenbrock: {
            double s = 0.0;
            for (Eigen::Index i = 0; i + 1 < x.size(); ++i) {
                const double a = x(i + 1) - x(i) * x(i), b = 1.0 - x(i);
                s += 100.0 * a * a + b * b;
            }
            return s;
        }
        case Kind::Ackley: {
            double c = 0.0;
            for (Eigen::Index i = 0; i < x.size(); ++i) c += std::cos(kTwoPi * x(i));
            return -20.0 * std::exp(-0.2 * std::sqrt(x.squaredNorm() / d)) - std::exp(c / d) + 20.0 + std::exp(1.0);
        }
    }
    return 0.0;
}

Eigen::VectorXd TestFunction::minimizer() const {
    return kind_ == Kind::Rosenbrock ? Eigen::VectorXd::Ones(lower_.size()) : Eigen::VectorXd::Zero(lower_.size());
}

}  // namespace auvplan
