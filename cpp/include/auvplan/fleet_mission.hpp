#pragma once
// Fleet supervision: several vehicles fly one operating area in one clock. The first routes come
// from the fleet planner; then every vehicle is its own MissionSupervisor (its own policy, re-plans
// and local paths), and the fleet layer keeps who serves which node. Vehicles communicate only at
// the nodes they arrive at (a surfacing or an acoustic link there), so that is when anything is
// re-allocated: a vehicle that arrives learns which nodes were offered (given up by a late vehicle's
// re-plan, or left by a vehicle that was lost or ran out) and which were collected by others, and
// re-plans to take what it can. Driven a leg at a time by fleet software, or simulated by run().
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "auvplan/current.hpp"
#include "auvplan/fleet_planner.hpp"
#include "auvplan/graph.hpp"
#include "auvplan/mission.hpp"
#include "auvplan/vehicle.hpp"

namespace auvplan {

/// One vehicle of a fleet: what it is, its battery, where it starts and ends, how it is supervised.
struct FleetVehicle {
    Vehicle vehicle = Vehicle::paper();
    double battery_time = 7200.0;  ///< s
    int start = 0, target = 0;
    MissionOptions options;        ///< its policy and planners
};

/// A vehicle lost (or aborting) at a mission time, for run().
struct VehicleLoss {
    int vehicle = 0;
    double time = 0.0;  ///< s; lost on the leg it is flying then (or at the node it is at)
};

struct FleetMissionOptions {
    /// The first allocation's planner (its objective defaults to score_fill, as a mission's routes).
    FleetPlannerOptions planner = [] {
        FleetPlannerOptions o;
        o.objective = RouteObjective::ScoreFill;
        return o;
    }();
    /// Offered nodes are re-planned for by the other vehicles at their next arrivals; false: a
    /// node given up, or left by a lost vehicle, stays out of the others' plans (the comparison
    /// without re-allocation; only the vehicle that gave it up may plan for it again).
    bool reallocate = true;
    std::vector<VehicleLoss> losses;  ///< run()'s loss events
    void validate(int vehicles) const;
};

/// A re-allocation: a vehicle that arrived at a node and re-planned for nodes others had offered
/// (or because others collected nodes on its route).
struct ReallocationRecord {
    int vehicle = 0;
    int at_node = 0;
    double time = 0.0;        ///< the vehicle's mission time (s)
    std::string reason;
    std::vector<int> taken;   ///< offered nodes its new route serves
};

struct FleetReport {
    std::vector<MissionReport> vehicles;  ///< one per vehicle, in order
    FleetPlan first_plan;                 ///< the first allocation
    std::vector<ReallocationRecord> reallocations;
    std::vector<char> lost;               ///< per vehicle: lost or aborted
    std::vector<int> collector;           ///< per node: the vehicle that collected it first, -1 none
    double score = 0.0;                   ///< the collected nodes' scores (each once)
};

class FleetSupervisor {
public:
    /// Plans the first allocation in `planning_field`; graph and field must outlive it.
    /// forecast_members: read by the vehicles under the robust policy (MissionSupervisor).
    FleetSupervisor(const OperatingGraph& graph, const CurrentField& planning_field, std::vector<FleetVehicle> vehicles,
                    FleetMissionOptions options = {}, const std::vector<const CurrentField*>& forecast_members = {});

    int size() const { return static_cast<int>(missions_.size()); }
    /// True when every vehicle reached its target, ran out, or was lost.
    bool done() const;
    bool done(int vehicle) const;
    /// The vehicle still flying whose mission clock is least (-1 when done): the one whose leg
    /// comes next in one clock.
    int next_vehicle() const;
    /// The local path of a vehicle's next leg (its own supervisor's).
    const LocalPath& plan_next_leg(int vehicle);
    /// The vehicle arrived at the end of its leg after `measured_time` s: it reports, learns what
    /// the fleet offered and collected, and re-plans as its policy and the fleet say.
    void report_leg(int vehicle, double measured_time);
    /// The vehicle is lost or aborts: its nodes not collected are offered to the others.
    void lose(int vehicle, const std::string& reason);
    const MissionSupervisor& mission(int vehicle) const;
    /// Who serves each node now (-1: nobody) and whether it is collected.
    const std::vector<int>& owner() const { return owner_; }
    FleetReport report() const;

    /// A whole simulated mission: each leg flown through `truth`, the arrivals and options.losses
    /// taken in the order of one clock.
    FleetReport run(const CurrentField& truth);

private:
    void check_vehicle(int vehicle, const char* what) const;
    /// The nodes vehicle k must leave alone: served by others, or collected.
    std::vector<int> claimed_for(int k) const;
    /// Brings the owners up to date with vehicle k's route ahead: nodes it gave up are offered,
    /// free nodes on its route are its own; returns the offered nodes it took.
    std::vector<int> take_ownership(int k);
    void release(int k);

    const OperatingGraph& graph_;
    const CurrentField& field_;
    std::vector<FleetVehicle> vehicles_;
    FleetMissionOptions options_;
    std::vector<std::unique_ptr<MissionSupervisor>> missions_;
    std::vector<int> owner_;       ///< per node: the vehicle serving it, -1 none
    std::vector<int> collector_;   ///< per node: who collected it, -1 not yet
    std::vector<char> offered_;    ///< per node: given up or left, not yet taken
    std::vector<int> offered_by_;  ///< per node: the vehicle that gave it up last
    /// Per vehicle: the offered nodes, and the nodes on its route others collected, it re-planned for already.
    std::vector<std::vector<char>> tried_;
    std::vector<char> lost_;
    FleetPlan first_plan_;
    std::vector<ReallocationRecord> reallocations_;
};

}  // namespace auvplan
