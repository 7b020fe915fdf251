#pragma once
// Fleet route planning: several vehicles share one operating graph. Seen from operations
// research it is the team orienteering problem, here with currents: each vehicle has its own
// start, target, battery time and expected edge times (from its own Vehicle through the field,
// so speeds may differ); the routes together collect the most score, a node's score counts once
// (for the one vehicle credited with it), and each route fits its own battery. One more layer on
// the route planner: every route is searched by the route planner's local search.
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "auvplan/graph.hpp"
#include "auvplan/route_planner.hpp"

namespace auvplan {

/// One fleet planning request, for the first plan and for the supervisor's re-allocations.
struct FleetRequest {
    /// One per vehicle: its start, target, battery time (budget), expected edge times and the
    /// edges it may not use; a vehicle's `collected` adds to the fleet's.
    std::vector<RouteRequest> vehicles;
    std::vector<int> collected;  ///< nodes whose scores the fleet has already collected
    /// Throws std::invalid_argument naming the vehicle and the field ("vehicles[1].budget = ...").
    void validate(const OperatingGraph& graph) const;
};

struct FleetPlannerOptions {
    /// Score or ScoreFill (the most score, then every battery filled); TimeFit is a single
    /// vehicle's objective and refused.
    RouteObjective objective = RouteObjective::Score;
    /// Iterated local search over the fleet: a kick removes stops from one or two routes (in
    /// 40 % of the kicks all of them), then the kicked routes and up to three others (which may
    /// take what was removed) are searched again; on graphs whose legs are all known the nodes no
    /// route collects are then exchanged for stops across the routes, and stops move or swap
    /// between routes where that saves time (on trials that score as much as the current fleet).
    /// The kicks are shared by `restarts` + 1 chains, each built in its own vehicle order and
    /// greed (every third, on small graphs, from walks through seed nodes spread far apart); a
    /// chain stops early after max(patience, the fleet's route nodes) kicks without a better
    /// fleet. Then the routes the kicks produced are recombined: the best pack of them with
    /// disjoint nodes, when it beats the best fleet, is searched on for `patience` kicks
    /// (docs/fleet.md).
    /// -1 (the defaults): by the graph. restarts 17 when every vehicle's reachable nodes are at
    /// most 120 (the legs are all known: a kick costs about 0.1 ms on Chao's instances), else 5
    /// (1 000 waypoints and 10 vehicles: about 1 ms a kick); kicks 1 000 per chain.
    int kicks = -1;
    int restarts = -1;
    int patience = 400;
    /// Bounds the whole call's wall time (s); the best fleet found so far is returned.
    double time_limit = std::numeric_limits<double>::infinity();
    std::uint64_t seed = 0;
    void validate() const;
};

struct FleetPlan {
    /// One per vehicle, in request order. A vehicle whose fastest start -> target path does not
    /// fit its battery gets an Infeasible route (with the message why) and stays where it is.
    /// A route's score is the score credited to it: the nodes no other vehicle is credited with.
    std::vector<Route> routes;
    double score = 0.0;  ///< the distinct nodes' scores over all routes (collected ones excluded)
    /// For every node of the graph the vehicle credited with its score, -1 when none.
    std::vector<int> owner;
    std::uint64_t seed = 0;
    double wall_time = 0.0;  ///< s
    /// Each better fleet, in order; time is the sum of the routes' times (s).
    std::vector<RouteProgress> progress;
};

/// Plans the routes of a fleet; deterministic for a seed (unless the time limit cuts it short).
FleetPlan plan_fleet(const OperatingGraph& graph, const FleetRequest& request, const FleetPlannerOptions& options = {});

/// Checks a fleet's routes against a request: one route per vehicle, each valid for its own
/// request (check_route) or empty (the vehicle stays unused). Returns "" when valid, else why not.
/// Routes may share nodes (a vehicle may pass another's waypoint); a node's score counts once.
std::string check_fleet(const OperatingGraph& graph, const FleetRequest& request,
                        const std::vector<std::vector<int>>& routes);

/// The fleet's score of some routes: the distinct nodes' scores, without the collected ones.
double fleet_score(const OperatingGraph& graph, const FleetRequest& request, const std::vector<std::vector<int>>& routes);

}  // namespace auvplan
