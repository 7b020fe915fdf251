// Fleet software driving the fleet supervisor one leg at a time: three vehicles share a paper-like
// area; the software asks which vehicle's leg comes next in one clock, flies it (here: through a
// current 25 % stronger than the forecast the planners use), reports the measured time when the
// vehicle arrives at its node, and reports vehicle 1 lost when it has gone silent. The others take
// over its nodes at their next arrivals, where they can communicate.
#include <auvplan/auvplan.hpp>

#include <cstdio>

namespace {
class StrongerCurrent final : public auvplan::CurrentField {
public:
    explicit StrongerCurrent(const auvplan::CurrentField& forecast) : forecast_(forecast) {}
    using CurrentField::velocity;
    auvplan::Velocity2 velocity(double x, double y, double z, double t) const override {
        return 1.25 * forecast_.velocity(x, y, z, t);
    }

private:
    const auvplan::CurrentField& forecast_;
};
}  // namespace

int main() {
    using namespace auvplan;
    RandomGraphOptions area;
    area.n_nodes = 60;
    area.seed = 3;
    const OperatingGraph graph = OperatingGraph::random(area);
    LambVortexOptions currents;
    currents.seed = 2;
    const LambVortexField forecast = LambVortexField::random(currents);
    const StrongerCurrent truth(forecast);

    std::vector<FleetVehicle> vehicles(3);
    for (int k = 0; k < 3; ++k) {
        vehicles[k].battery_time = 7200.0;
        vehicles[k].start = k;
        vehicles[k].target = 59;
        vehicles[k].options.policy = ReroutePolicy::Robust;
        vehicles[k].options.path.settings.foa.iterations = 40;  // a quicker search per leg on board
    }
    FleetSupervisor fleet(graph, forecast, vehicles);
    std::printf("first allocation: fleet score %.0f\n", fleet.report().first_plan.score);
    std::printf("%8s %5s %6s %6s %10s %10s\n", "vehicle", "leg", "from", "to", "t_ij (s)", "flown (s)");
    bool lost_reported = false;
    while (!fleet.done()) {
        const int k = fleet.next_vehicle();
        if (k == 1 && fleet.mission(k).clock() > 2000.0 && !lost_reported) {  // vehicle 1 went silent
            fleet.lose(1, "no contact since t = 2000 s");
            lost_reported = true;
            std::printf("vehicle 1 lost: its nodes are offered to the others\n");
            continue;
        }
        const int from = fleet.mission(k).current_node();
        const LocalPath& leg = fleet.plan_next_leg(k);
        PathCostOptions flown;
        flown.start_time = fleet.mission(k).clock();
        fleet.report_leg(k, evaluate_path(leg.points, truth, vehicles[k].vehicle, flown).travel_time);
        const MissionReport so_far = fleet.mission(k).report();
        const LegRecord& last = so_far.legs.back();
        std::printf("%8d %5zu %6d %6d %10.1f %10.1f\n", k, so_far.legs.size(), from, last.to, last.expected_time,
                    last.actual_time);
    }
    const FleetReport report = fleet.report();
    for (int k = 0; k < 3; ++k)
        std::printf("vehicle %d: %s, %zu legs, %.0f s left\n", k, to_string(report.vehicles[k].status).c_str(),
                    report.vehicles[k].legs.size(), report.vehicles[k].remaining_time);
    std::printf("fleet score %.0f, %zu re-allocations\n", report.score, report.reallocations.size());
    for (const MissionReport& m : report.vehicles)
        if (m.status == MissionStatus::BatteryExhausted) return 1;
    return 0;
}
