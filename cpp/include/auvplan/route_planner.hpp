#pragma once
// The route planner (paper section 2, eq. 1-3 and 8; Fig. 1 left column): which nodes of the
// operating graph to visit between a start and a target node within the battery time. Seen
// from operations research it is an orienteering problem with distinct (or equal) start and end
// on a sparse graph. Routes are walks on the graph that never use an edge twice.
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "auvplan/current.hpp"
#include "auvplan/graph.hpp"
#include "auvplan/kinematics.hpp"
#include "auvplan/optimizer.hpp"
#include "auvplan/solvers.hpp"
#include "auvplan/vehicle.hpp"

namespace auvplan {

/// What a route optimises.
enum class RouteObjective {
    Score,      ///< maximise the collected node scores; ties go to the shorter time
    ScoreFill,  ///< maximise the collected node scores; ties go to the time closest to the budget
                ///< (the mission supervisor's default: the most nodes, then the battery filled)
    TimeFit,    ///< eq. 8: T_R as close to the budget as possible from below; ties go to the higher score
};
RouteObjective route_objective_from_string(const std::string& name);
std::string to_string(RouteObjective objective);

/// The paper's route cost (eq. 8) as written: C_R = |T_R - T_τ| · max(0, T_R / T_τ).
double route_time_fit_cost(double route_time, double battery_time);

/// Expected time of every edge in both directions, (m, 2): column 0 is edges(k,0) -> edges(k,1).
/// paper: l_ij / V + δ_ij; physical: the straight leg's time through the field (t_ij != t_ji,
/// inf where the current beats the vehicle) + δ_ij; an edge whose straight line is blocked (land,
/// obstacles, a current the vehicle cannot beat) gets the time of the way around (a lattice
/// search), inf when there is none; an edge steeper than the vehicle's pitch limit at least
/// |Δz| / (V sin θ_max), the time its depth change takes. delays (m) may be empty (no delay).
Eigen::MatrixX2d expected_edge_times(const OperatingGraph& graph, const Vehicle& vehicle, CostModel model,
                                     const CurrentField* field = nullptr, const Eigen::VectorXd& delays = {});

/// An edge direction that cannot be flown (its expected time is infinite), and why.
struct DroppedEdge {
    int edge = -1;           ///< index into graph.edges()
    int from_node = -1, to_node = -1;  ///< the direction
    std::string reason;
};

/// The infinite directions of edge_times (as from expected_edge_times), each with its reason read
/// from the field: an end where there is no water or no data, land or an obstacle across the
/// straight line with no way round found, or a current that beats the vehicle.
std::vector<DroppedEdge> dropped_edges(const OperatingGraph& graph, const Eigen::MatrixX2d& edge_times,
                                       const Vehicle& vehicle, const CurrentField* field);

/// One planning request: from any node with a remaining budget, for the supervisor's re-plans too.
struct RouteRequest {
    int start = 0;
    int target = 0;
    double budget = 0.0;                     ///< T_τ or the remaining time T_r (s)
    Eigen::MatrixX2d edge_times;             ///< (m, 2) directed expected times t_ij (s)
    std::vector<int> removed_edges;          ///< edge indices that may not be used (already flown)
    std::vector<int> collected;              ///< nodes whose scores were already collected
    void validate(const OperatingGraph& graph) const;
};

struct RoutePlannerOptions {
    /// "foa+ls" (default: FOA whose decoded routes are improved by local search), "foa" (the
    /// paper's: priority vectors decoded, nothing more) or any "nlopt:<ALGORITHM>" over the same
    /// priority vectors.
    std::string solver = "foa+ls";
    RouteObjective objective = RouteObjective::Score;
    /// Solver options (population, iterations, time limit, seed). The constructor sets the FOA to
    /// population 20 and 60 iterations, and gives NLopt the same evaluation budget.
    /// settings.foa.time_limit bounds the whole call ("foa", "foa+ls"): each phase stops at the
    /// deadline and the best route found so far is returned (never one worse than an earlier
    /// phase's).
    SolverSettings settings;
    /// "foa+ls": FOA generations (each decoded route improved by local search; it replaces
    /// settings.foa.iterations, which is the plain FOA's), local search passes per decoded route,
    /// and the iterated local search that follows: kicks (one to 15 % of the stops removed, or
    /// in 3 % of the kicks, fewer above 200 stops, a run of 20-60 % of them; after such a run
    /// and after a tenth of the other kicks a node off the route, drawn at random, put in where
    /// it costs least; then a full local search) shared by the chain from the FOA's best and
    /// `restarts` further chains; a chain stops early after max(120, stops) kicks without a
    /// better route. Then recombination: the stops the best route shares with each of the four
    /// best chains' routes are searched again by a chain of its own.
    int memetic_iterations = 6;
    int local_search_rounds = 2;
    int kicks = 5000;
    /// Further iterated-local-search chains, sharing the kicks ("foa+ls"): each starts from the
    /// fastest route through a node drawn at random (by the seed), filled by insertion with a
    /// greed of its own (score / detour^g, g = 0, 0.5, 0.25, 1, 2 in turn).
    int restarts = 14;
    /// Workers that run the chains ("foa+ls"), each on a core of its own. The result for a seed
    /// does not depend on it unless the time limit cuts the search short.
    int threads = 1;
    RoutePlannerOptions();
    void validate() const;
};

enum class RouteStatus {
    Feasible,    ///< a valid route within the budget
    Infeasible,  ///< even the fastest start -> target path exceeds the budget (or there is none)
};
std::string to_string(RouteStatus status);

/// The best route so far at a moment of the search.
struct RouteProgress {
    double seconds = 0.0;  ///< since the call began
    double score = 0.0;
    double time = 0.0;     ///< the route's T_R (s)
};

struct Route {
    RouteStatus status = RouteStatus::Infeasible;
    std::string message;                 ///< why, when infeasible
    std::vector<int> nodes;              ///< the walk, start first, target last; empty when infeasible
    std::vector<double> expected_leg_times;  ///< t_ij of each leg (nodes.size() - 1)
    double time = 0.0;                   ///< T_R = Σ t_ij (s)
    double score = 0.0;                  ///< the scores of the distinct nodes visited, collected ones excluded
    double budget = 0.0;
    double cost = 0.0;                   ///< the objective's cost: -score (score), eq. 8's C_R (time_fit)
    double shortest_time = 0.0;          ///< the fastest start -> target time (s; inf: unreachable)
    std::string solver;
    Status solver_status = Status::Failure;
    long evaluations = 0;                ///< routes decoded
    std::uint64_t seed = 0;
    double wall_time = 0.0;              ///< s
    IterationLog log;
    /// Each better route ("foa+ls": the FOA's best, then every gain of the local search), in order.
    std::vector<RouteProgress> progress;
};

class RoutePlanner {
public:
    explicit RoutePlanner(RoutePlannerOptions options = {});
    Route plan(const OperatingGraph& graph, const RouteRequest& request) const;
    const RoutePlannerOptions& options() const { return options_; }

private:
    RoutePlannerOptions options_;
};

/// RoutePlanner(options).plan(graph, request).
Route plan_route(const OperatingGraph& graph, const RouteRequest& request, const RoutePlannerOptions& options = {});

/// Checks a route against a request: starts at start, ends at target, consecutive nodes joined
/// by edges that are not removed, no edge twice, time within the budget (1e-9 relative). Returns
/// "" when valid, else why not.
std::string check_route(const OperatingGraph& graph, const RouteRequest& request, const std::vector<int>& nodes);

}  // namespace auvplan
