#pragma once
// Solvers by stable name: "foa", "nlopt:<ALGORITHM>". The list only grows.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "auvplan/firefly.hpp"
#include "auvplan/nlopt_solver.hpp"
#include "auvplan/optimizer.hpp"

namespace auvplan {

/// Options for every solver kind; make_optimizer uses the part its name selects.
struct SolverSettings {
    FireflyOptions foa;
    NloptOptions nlopt;
    /// Sets the seed of every kind at once.
    void set_seed(std::uint64_t seed) { foa.seed = nlopt.seed = seed; }
};

/// "foa" or "nlopt:<ALGORITHM>" (the algorithm overrides settings.nlopt.algorithm). An unknown
/// name throws std::invalid_argument listing the known names.
std::unique_ptr<Optimizer> make_optimizer(const std::string& name, const SolverSettings& settings = {});

/// Every accepted solver name.
std::vector<std::string> solver_names();

}  // namespace auvplan
