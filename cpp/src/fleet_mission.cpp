#include "auvplan/fleet_mission.hpp"

#include <algorithm>
#include <limits>
#include <set>

#include "auvplan/detail/check.hpp"
#include "auvplan/error.hpp"
#include "auvplan/kinematics.hpp"

namespace auvplan {

void FleetMissionOptions::validate(int vehicles) const {
    planner.validate();
    for (std::size_t i = 0; i < losses.size(); ++i) {
        const std::string name = "losses[" + std::to_string(i) + "]";
        if (losses[i].vehicle < 0 || losses[i].vehicle >= vehicles)
            detail::fail_argument(name + ".vehicle", losses[i].vehicle,
                                  "unknown vehicle (the fleet has " + std::to_string(vehicles) + ")");
        detail::require_non_negative(name + ".time", losses[i].time);
    }
}

FleetSupervisor::FleetSupervisor(const OperatingGraph& graph, const CurrentField& planning_field,
                                 std::vector<FleetVehicle> vehicles, FleetMissionOptions options,
                                 const std::vector<const CurrentField*>& forecast_members)
    : graph_(graph), field_(planning_field), vehicles_(std::move(vehicles)), options_(std::move(options)) {
    if (vehicles_.empty()) detail::fail_argument("vehicles", "[]", "a fleet needs at least one vehicle");
    options_.validate(static_cast<int>(vehicles_.size()));
    const auto n = static_cast<std::size_t>(graph_.n_nodes());
    owner_.assign(n, -1);
    collector_.assign(n, -1);
    offered_.assign(n, 0);
    offered_by_.assign(n, -1);
    tried_.assign(vehicles_.size(), std::vector<char>(n, 0));
    lost_.assign(vehicles_.size(), 0);
    for (std::size_t k = 0; k < vehicles_.size(); ++k) {
        const FleetVehicle& v = vehicles_[k];
        try {
            missions_.push_back(std::make_unique<MissionSupervisor>(graph_, field_, v.vehicle, v.battery_time, v.start,
                                                                    v.target, v.options, forecast_members));
        } catch (const std::invalid_argument& e) {
            throw std::invalid_argument("vehicles[" + std::to_string(k) + "]." + e.what());
        }
        auto& collected = collector_[static_cast<std::size_t>(v.start)];
        if (collected < 0) collected = static_cast<int>(k);
    }
    // The first allocation: the fleet planner on the requests each vehicle's own re-plan would make.
    FleetRequest request;
    std::vector<int> active;
    for (int k = 0; k < size(); ++k)
        if (!missions_[static_cast<std::size_t>(k)]->done()) {
            request.vehicles.push_back(missions_[static_cast<std::size_t>(k)]->replan_request());
            active.push_back(k);
        }
    first_plan_.owner.assign(n, -1);
    first_plan_.routes.resize(vehicles_.size());
    for (int k = 0; k < size(); ++k)
        if (missions_[static_cast<std::size_t>(k)]->done()) {
            Route& r = first_plan_.routes[static_cast<std::size_t>(k)];
            r.message = missions_[static_cast<std::size_t>(k)]->report().message;
        }
    if (!active.empty()) {
        const FleetPlan plan = plan_fleet(graph_, request, options_.planner);
        first_plan_.score = plan.score;
        first_plan_.seed = plan.seed;
        first_plan_.wall_time = plan.wall_time;
        first_plan_.progress = plan.progress;
        for (std::size_t v = 0; v < n; ++v)
            if (plan.owner[v] >= 0) first_plan_.owner[v] = active[static_cast<std::size_t>(plan.owner[v])];
        std::vector<int> refused;
        for (std::size_t i = 0; i < active.size(); ++i) {
            const int k = active[i];
            first_plan_.routes[static_cast<std::size_t>(k)] = plan.routes[i];
            const Route& route = plan.routes[i];
            if (route.status != RouteStatus::Feasible ||
                !missions_[static_cast<std::size_t>(k)]->follow(route.nodes, "the fleet's first allocation"))
                refused.push_back(k);
        }
        for (int k : active)
            if (std::find(refused.begin(), refused.end(), k) == refused.end()) take_ownership(k);
        // A vehicle whose policy refused its allocation plans its own route around the others'.
        for (int k : refused) {
            MissionSupervisor& m = *missions_[static_cast<std::size_t>(k)];
            if (m.done()) continue;
            m.set_claimed(claimed_for(k));
            m.reroute("its policy refused the fleet's first allocation: its own route around the others'");
            take_ownership(k);
        }
    }
}

void FleetSupervisor::check_vehicle(int vehicle, const char* what) const {
    if (vehicle < 0 || vehicle >= size())
        detail::fail_argument(std::string(what) + ": vehicle", vehicle,
                              "unknown vehicle (the fleet has " + std::to_string(size()) + ")");
}

bool FleetSupervisor::done() const {
    for (int k = 0; k < size(); ++k)
        if (!done(k)) return false;
    return true;
}

bool FleetSupervisor::done(int vehicle) const {
    check_vehicle(vehicle, "done");
    return missions_[static_cast<std::size_t>(vehicle)]->done();
}

int FleetSupervisor::next_vehicle() const {
    int next = -1;
    for (int k = 0; k < size(); ++k)
        if (!done(k) && (next < 0 || missions_[static_cast<std::size_t>(k)]->clock() <
                                         missions_[static_cast<std::size_t>(next)]->clock()))
            next = k;
    return next;
}

const MissionSupervisor& FleetSupervisor::mission(int vehicle) const {
    check_vehicle(vehicle, "mission");
    return *missions_[static_cast<std::size_t>(vehicle)];
}

const LocalPath& FleetSupervisor::plan_next_leg(int vehicle) {
    check_vehicle(vehicle, "plan_next_leg");
    return missions_[static_cast<std::size_t>(vehicle)]->plan_next_leg();
}

std::vector<int> FleetSupervisor::claimed_for(int k) const {
    std::vector<int> claimed;
    for (std::size_t v = 0; v < owner_.size(); ++v) {
        const bool others = owner_[v] >= 0 && owner_[v] != k;
        // Without re-allocation a node given up stays with the vehicle that gave it up.
        const bool kept_back = !options_.reallocate && offered_[v] && offered_by_[v] != k;
        if (others || kept_back || collector_[v] >= 0) claimed.push_back(static_cast<int>(v));
    }
    return claimed;
}

std::vector<int> FleetSupervisor::take_ownership(int k) {
    const MissionSupervisor& m = *missions_[static_cast<std::size_t>(k)];
    std::vector<int> ahead = m.done() ? std::vector<int>{} : m.route_ahead();
    const std::set<int> on(ahead.begin(), ahead.end());
    for (std::size_t v = 0; v < owner_.size(); ++v)
        if (owner_[v] == k && collector_[v] < 0 && !on.count(static_cast<int>(v))) {
            owner_[v] = -1;  // given up: offered to the others
            offered_[v] = graph_.scores()(static_cast<Eigen::Index>(v)) > 0.0;
            offered_by_[v] = k;
        }
    std::vector<int> taken;
    for (int v : ahead) {
        const auto sv = static_cast<std::size_t>(v);
        if (owner_[sv] >= 0 || collector_[sv] >= 0 || !(graph_.scores()(v) > 0.0)) continue;
        owner_[sv] = k;
        if (offered_[sv]) taken.push_back(v);
        offered_[sv] = 0;
    }
    return taken;
}

void FleetSupervisor::release(int k) {
    for (std::size_t v = 0; v < owner_.size(); ++v)
        if (owner_[v] == k && collector_[v] < 0) {
            owner_[v] = -1;
            offered_[v] = graph_.scores()(static_cast<Eigen::Index>(v)) > 0.0;
            offered_by_[v] = k;
        }
}

void FleetSupervisor::report_leg(int vehicle, double measured_time) {
    check_vehicle(vehicle, "report_leg");
    const int k = vehicle;
    MissionSupervisor& m = *missions_[static_cast<std::size_t>(k)];
    // At the node it arrives at the vehicle learns what the others served and collected, so
    // that a re-plan of its own policy leaves their nodes alone.
    m.set_claimed(claimed_for(k));
    m.report_leg(measured_time);
    const int node = m.current_node();
    if (collector_[static_cast<std::size_t>(node)] < 0) collector_[static_cast<std::size_t>(node)] = k;
    offered_[static_cast<std::size_t>(node)] = 0;
    const std::vector<int> taken_by_policy = take_ownership(k);
    if (!taken_by_policy.empty())
        reallocations_.push_back({k, node, m.clock(), "its own re-plan took offered nodes", taken_by_policy});
    if (m.done()) {
        release(k);  // arrived, or ran out: what it still served is offered
        return;
    }
    if (!options_.reallocate) return;
    // Offered nodes it has not planned for yet, or nodes on its way the others collected: re-plan.
    std::vector<int> fresh;
    for (std::size_t v = 0; v < offered_.size(); ++v)
        if (offered_[v] && collector_[v] < 0 && !tried_[static_cast<std::size_t>(k)][v]) fresh.push_back(static_cast<int>(v));
    std::vector<int> collected_ahead;  // since it last looked
    for (int v : m.route_ahead())
        if (v != node && collector_[static_cast<std::size_t>(v)] >= 0 && collector_[static_cast<std::size_t>(v)] != k &&
            graph_.scores()(v) > 0.0 && !tried_[static_cast<std::size_t>(k)][static_cast<std::size_t>(v)])
            collected_ahead.push_back(v);
    if (fresh.empty() && collected_ahead.empty()) return;
    for (int v : fresh) tried_[static_cast<std::size_t>(k)][static_cast<std::size_t>(v)] = 1;
    for (int v : collected_ahead) tried_[static_cast<std::size_t>(k)][static_cast<std::size_t>(v)] = 1;
    std::string reason;
    if (!fresh.empty()) reason = std::to_string(fresh.size()) + " node(s) offered by the fleet";
    if (!collected_ahead.empty())
        reason += std::string(reason.empty() ? "" : "; ") + std::to_string(collected_ahead.size()) +
                  " node(s) on its route collected by other vehicles";
    m.set_claimed(claimed_for(k));
    m.reroute("fleet: " + reason);
    const std::vector<int> taken = take_ownership(k);
    reallocations_.push_back({k, node, m.clock(), reason, taken});
    if (m.done()) release(k);
}

void FleetSupervisor::lose(int vehicle, const std::string& reason) {
    check_vehicle(vehicle, "lose");
    if (done(vehicle)) return;
    missions_[static_cast<std::size_t>(vehicle)]->abort(reason.empty() ? "lost" : reason);
    lost_[static_cast<std::size_t>(vehicle)] = 1;
    release(vehicle);
}

FleetReport FleetSupervisor::report() const {
    FleetReport r;
    for (const auto& m : missions_) r.vehicles.push_back(m->report());
    r.first_plan = first_plan_;
    r.reallocations = reallocations_;
    r.lost = lost_;
    r.collector = collector_;
    for (std::size_t v = 0; v < collector_.size(); ++v)
        if (collector_[v] >= 0) r.score += graph_.scores()(static_cast<Eigen::Index>(v));
    return r;
}

FleetReport FleetSupervisor::run(const CurrentField& truth) {
    // Events in one clock: every vehicle at a node sets out at once (its leg flown through the
    // truth gives its arrival time); the earliest arrival or loss is taken next.
    const std::size_t vehicles = missions_.size();
    std::vector<double> arrival(vehicles, 0.0), flown(vehicles, 0.0);
    std::vector<char> flying(vehicles, 0);
    std::vector<VehicleLoss> losses = options_.losses;
    std::stable_sort(losses.begin(), losses.end(), [](const VehicleLoss& a, const VehicleLoss& b) { return a.time < b.time; });
    std::size_t next_loss = 0;
    for (;;) {
        for (std::size_t k = 0; k < vehicles; ++k) {
            if (flying[k] || missions_[k]->done()) continue;
            const LocalPath& path = missions_[k]->plan_next_leg();
            PathCostOptions cost = vehicles_[k].options.path.problem.cost;
            cost.start_time = missions_[k]->clock();
            flown[k] = path.points.rows() < 2  // no path to fly: it would end after the battery
                           ? std::numeric_limits<double>::infinity()
                           : evaluate_path(path.points, truth, vehicles_[k].vehicle, cost).travel_time;
            arrival[k] = missions_[k]->clock() + flown[k];
            flying[k] = 1;
        }
        int k = -1;
        for (std::size_t j = 0; j < vehicles; ++j)
            if (flying[j] && (k < 0 || arrival[j] < arrival[static_cast<std::size_t>(k)])) k = static_cast<int>(j);
        if (next_loss < losses.size() && (k < 0 || losses[next_loss].time <= arrival[static_cast<std::size_t>(k)])) {
            const VehicleLoss& loss = losses[next_loss++];
            if (!done(loss.vehicle)) {
                lose(loss.vehicle, "lost at t = " + detail::to_text(loss.time) + " s");
                flying[static_cast<std::size_t>(loss.vehicle)] = 0;
            }
            continue;
        }
        if (k < 0) break;
        flying[static_cast<std::size_t>(k)] = 0;
        report_leg(k, flown[static_cast<std::size_t>(k)]);
    }
    return report();
}

}  // namespace auvplan
