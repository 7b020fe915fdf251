#pragma once
// The local path planner (paper section 3, Fig. 1 right column): the B-spline path of one leg
// through the current under the vehicle's limits, found by the FOA (or an NLopt solver for
// comparison), seeded by the straight leg, spread candidates, a coarse reference path and,
// when given, the previous path, then polished by a local solver.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "auvplan/current.hpp"
#include "auvplan/kinematics.hpp"
#include "auvplan/optimizer.hpp"
#include "auvplan/path_problem.hpp"
#include "auvplan/reference_planner.hpp"
#include "auvplan/solvers.hpp"
#include "auvplan/vehicle.hpp"

namespace auvplan {

/// The outcome of a local plan: an ordinary result, never an exception.
enum class LocalPathStatus {
    Feasible,        ///< reachable and every limit satisfied
    LimitsViolated,  ///< reachable, but the best path found breaks a kinematic limit
    Unreachable,     ///< the current beats the vehicle on every path found in the window
};
std::string to_string(LocalPathStatus status);

/// The search, iteration by iteration (the data of the paper's Fig. 3): the population's cost
/// spread and the best-so-far path's travel time and per-constraint violations.
struct LocalPathLog {
    std::vector<int> iteration;
    std::vector<long> evaluations;
    std::vector<double> best, mean, q25, median, q75, worst;  ///< cost C_℘ (s)
    std::vector<double> travel_time;                          ///< of the best so far (s; inf: unreachable)
    /// Violations of the best so far, SI units: surge v_x, sway v_y, pitch θ, yaw rate ψ̇, crab
    /// angle, current shortfall.
    std::vector<double> surge, sway, pitch, yaw_rate, crab, current;
    std::size_t size() const { return iteration.size(); }
};

struct LocalPathOptions {
    /// "foa" (the paper's) or any "nlopt:<ALGORITHM>" (see solver_names()).
    std::string solver = "foa";
    /// Solver options. The constructor sets the FOA to 100 iterations (the paper's Fig. 3) and
    /// gives the NLopt solvers the FOA's evaluation budget. The seed is settings' seed.
    SolverSettings settings;
    /// The decision vector, window, samples, cost model, weights and start time.
    LocalPathProblemOptions problem;
    /// Hybrid search: a coarse reference path (lattice Dijkstra) is fitted and put into the
    /// initial population. False with polish = "" is the paper's FOA alone.
    bool reference_seed = true;
    /// The coarse lattice of the seed (its start_time is taken from problem.cost).
    ReferencePlannerOptions reference;
    /// Local solver run from the best point found ("nlopt:<LN_...>"), "" for none.
    std::string polish = "nlopt:LN_SBPLX";
    long polish_evaluations = 600;
    /// Cross-track bulges of the straight leg in the initial population (and as many jittered
    /// copies of the best seed).
    int spread_candidates = 6;
    /// Warm start: a previous path (m,3) from start to goal, fitted into the initial population.
    Eigen::MatrixX3d initial_path;
    /// Points of the returned path, evenly spaced in arc length; the reported time, cost and
    /// violations are evaluated on them.
    int output_samples = 201;

    LocalPathOptions();
    void validate() const;
};

struct LocalPath {
    LocalPathStatus status = LocalPathStatus::Unreachable;
    std::string message;              ///< why, when not feasible
    Eigen::MatrixX3d points;          ///< dense samples (output_samples, 3)
    Eigen::MatrixX3d control_points;  ///< all control points, end points included (world frame)
    Eigen::VectorXd x;                ///< the decision vector (leg frame)
    double travel_time = 0.0;         ///< T_℘ (s); +inf when unreachable
    double cost = 0.0;                ///< C_℘ (s), finite
    double length = 0.0;              ///< m
    Violations violations;
    bool feasible = false;
    PathStates states;                ///< per-sample states along points
    double straight_time = 0.0;       ///< the straight leg's time on the same samples (s; inf: unreachable)
    double reference_time = 0.0;      ///< the lattice path's time (the global stage's when it ran), NaN when not searched
    std::string solver;
    Status solver_status = Status::Failure;
    long evaluations = 0;             ///< every cost evaluation: seeds, search and polish
    std::uint64_t seed = 0;
    double wall_time = 0.0;           ///< s
    LocalPathLog log;
};

class LocalPathPlanner {
public:
    explicit LocalPathPlanner(LocalPathOptions options = {});
    /// The leg start -> goal (m, world frame) through `field`, leaving at options.problem.cost.start_time.
    LocalPath plan(const Eigen::Vector3d& start, const Eigen::Vector3d& goal, const CurrentField& field,
                   const Vehicle& vehicle) const;
    const LocalPathOptions& options() const { return options_; }

private:
    LocalPathOptions options_;
};

/// LocalPathPlanner(options).plan(start, goal, field, vehicle).
LocalPath plan_local_path(const Eigen::Vector3d& start, const Eigen::Vector3d& goal, const CurrentField& field,
                          const Vehicle& vehicle, const LocalPathOptions& options = {});

}  // namespace auvplan
