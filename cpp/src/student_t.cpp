#include "auvplan/detail/student_t.hpp"

#include <cmath>
#include <stdexcept>

namespace auvplan::detail {

double normal_cdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

namespace {

constexpr double kPi = 3.14159265358979323846;

// P(0 <= T <= t) for t >= 0: Simpson's rule on the density over [0, t]. Accurate to about 1e-9
// in the quantile for the degrees of freedom and probabilities tested (1-200, against scipy);
// coarser for 1 degree of freedom far in the tail, where t is in the hundreds.
double t_central_mass(double t, double dof) {
    constexpr int kIntervals = 2000;  // even
    const double log_norm = std::lgamma(0.5 * (dof + 1.0)) - std::lgamma(0.5 * dof) - 0.5 * std::log(dof * kPi);
    auto density = [&](double x) { return std::exp(log_norm - 0.5 * (dof + 1.0) * std::log1p(x * x / dof)); };
    const double h = t / kIntervals;
    double sum = density(0.0) + density(t);
    for (int i = 1; i < kIntervals; ++i) sum += (i % 2 == 1 ? 4.0 : 2.0) * density(i * h);
    return sum * h / 3.0;
}

}  // namespace

double student_t_quantile(double p, double dof) {
    if (!(p > 0.0 && p < 1.0) || !(dof > 0.0)) throw std::invalid_argument("student_t_quantile: p in (0, 1), dof > 0");
    if (p < 0.5) return -student_t_quantile(1.0 - p, dof);
    const double target = p - 0.5;
    double lo = 0.0, hi = 1.0;
    while (t_central_mass(hi, dof) < target && hi < 1e6) hi *= 2.0;
    for (int i = 0; i < 80 && hi - lo > 1e-12 * hi; ++i) {
        const double mid = 0.5 * (lo + hi);
        (t_central_mass(mid, dof) < target ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

double predictive_widening(double sigmas, int samples) {
    if (!(sigmas > 0.0) || samples < 2) throw std::invalid_argument("predictive_widening: sigmas > 0, samples >= 2");
    const double n = static_cast<double>(samples);
    return student_t_quantile(normal_cdf(sigmas), n - 1.0) * std::sqrt(1.0 + 1.0 / n) / sigmas;
}

}  // namespace auvplan::detail
