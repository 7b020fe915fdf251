#pragma once
// Solvers by stable name: "foa+ls" (route planner only), "foa", "nlopt:<ALGORITHM>". The list
// only grows.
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

/// A solver name, the planners that accept it ("route", "local_path", "minimize") and what it is.
struct SolverEntry {
    std::string name;
    std::vector<std::string> planners;
    std::string description;
};

/// Every solver by name, with the planners that accept it: the one list the planners check names
/// against and the CLI prints.
std::vector<SolverEntry> solver_registry();

/// The solver names a planner accepts ("route", "local_path", "minimize"), or every name for "".
/// An unknown planner throws std::invalid_argument.
std::vector<std::string> solver_names(const std::string& planner = "");

/// Throws std::invalid_argument naming the parameter "solver", its value and the names the
/// planner accepts, unless it accepts the name.
void check_solver(const std::string& name, const std::string& planner);

}  // namespace auvplan
