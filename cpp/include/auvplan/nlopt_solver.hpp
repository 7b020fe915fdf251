#pragma once
// Any derivative-free NLopt algorithm behind the same Optimizer interface.
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "auvplan/optimizer.hpp"

namespace auvplan {

struct NloptOptions {
    /// NLopt's algorithm name without the prefix, e.g. "GN_CRS2_LM", "LN_BOBYQA".
    std::string algorithm = "GN_CRS2_LM";
    long max_evaluations = 20000;
    std::uint64_t seed = 0;   ///< seeds nlopt_srand right before the run, and the start point
    double time_limit = std::numeric_limits<double>::infinity();
    double xtol_rel = 0.0;    ///< 0: off
    double ftol_rel = 0.0;    ///< 0: off
    /// Start point; empty: uniform in the bounds from the seed (local algorithms need one).
    Eigen::VectorXd initial_point;
    /// Population size for the algorithms that have one (CRS2, ISRES, ESCH); 0: NLopt's default.
    int population = 0;
    /// Evaluations summarised in one log entry; 0: the dimension-free default of 100.
    int log_interval = 0;
    IterationCallback callback;

    void validate() const;
};

/// The derivative-free algorithms NLopt offers without extra set-up ("GN_..." global, "LN_..."
/// local), by name.
std::vector<std::string> nlopt_algorithms();

class NloptOptimizer final : public Optimizer {
public:
    explicit NloptOptimizer(NloptOptions options = {});
    std::string name() const override { return "nlopt:" + options_.algorithm; }
    Result solve(const Problem& problem) const override;
    const NloptOptions& options() const { return options_; }

private:
    NloptOptions options_;
};

}  // namespace auvplan
