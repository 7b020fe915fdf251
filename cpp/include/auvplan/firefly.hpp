#pragma once
// The Firefly Optimisation Algorithm (eq. 9; Yang 2010).
#include <cstdint>
#include <limits>

#include "auvplan/optimizer.hpp"

namespace auvplan {

/// Options of FireflyOptimizer. Positions are scaled to the unit box and r_ij is the distance
/// there divided by sqrt(dimension), so r lies in [0, 1] and gamma and alpha0 mean the same for
/// any bounds and dimension. Defaults were chosen on sphere, rastrigin, rosenbrock and ackley in
/// 10 and 30 dimensions (docs/optimizers.md).
struct FireflyOptions {
    int population = 40;
    int iterations = 500;
    double beta0 = 0.2;    ///< attractiveness at r = 0
    double gamma = 20.0;   ///< light absorption: β = β0 exp(-γ r²), r in [0, 1] (see above)
    double alpha0 = 0.05;  ///< initial random step, as a fraction of each bound's width
    double kappa = 0.985;  ///< damping: α_t = α0 κ^t
    std::uint64_t seed = 0;
    double time_limit = std::numeric_limits<double>::infinity();  ///< seconds
    long max_evaluations = 0;  ///< 0: no evaluation limit (population x (iterations + 1) are used)
    /// Optional start: (k, dimension) rows used as the first k fireflies (k <= population), the
    /// rest drawn uniformly in the bounds. Rows are clipped to the bounds.
    Eigen::MatrixXd initial_population;
    IterationCallback callback;

    void validate() const;
};

/// Fireflies move towards every brighter (lower-cost) one:
///   x_i <- x_i + β0 exp(-γ r_ij²) (x_j - x_i) + α_t ς,  ς uniform in [-1/2, 1/2] per coordinate;
/// the attractions use the positions at the start of the generation, and the random term is
/// added once per generation after them (not once per attraction, which would let the noise
/// grow with the number of brighter fireflies); the brightest one only walks randomly. Positions are clipped to the bounds; each firefly is
/// evaluated once per generation after its moves. The best point ever seen is kept and
/// replaces the worst firefly when the population has lost it (elitism).
class FireflyOptimizer final : public Optimizer {
public:
    explicit FireflyOptimizer(FireflyOptions options = {});
    std::string name() const override { return "foa"; }
    Result solve(const Problem& problem) const override;
    const FireflyOptions& options() const { return options_; }

private:
    FireflyOptions options_;
};

}  // namespace auvplan
