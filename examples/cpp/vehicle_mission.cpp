// Vehicle software driving the mission supervisor one leg at a time: it asks for the next leg's
// path, "flies" it (here: through a current 25 % stronger than the forecast the planners use),
// reports the time it measured, and lets the supervisor re-route when a leg ran late.
#include <auvplan/auvplan.hpp>

#include <cstdio>

namespace {
/// The truth the vehicle meets: the forecast field, 25 % stronger.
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
    const OperatingGraph graph = OperatingGraph::random(RandomGraphOptions{});  // 40 waypoints
    LambVortexOptions currents;
    currents.seed = 2;
    const LambVortexField forecast = LambVortexField::random(currents);
    const StrongerCurrent truth(forecast);
    const Vehicle vehicle = Vehicle::paper();

    MissionOptions options;
    options.path.settings.foa.iterations = 40;  // a quicker search per leg on board
    MissionSupervisor supervisor(graph, forecast, vehicle, 7200.0, 0, 39, options);
    std::printf("%6s %6s %10s %10s %s\n", "from", "to", "t_ij (s)", "flown (s)", "");
    while (!supervisor.done()) {
        const int from = supervisor.current_node();
        const LocalPath& leg = supervisor.plan_next_leg();
        PathCostOptions flown;
        flown.start_time = supervisor.report().route_time;
        const double measured = evaluate_path(leg.points, truth, vehicle, flown).travel_time;
        const std::size_t reroutes = supervisor.report().reroutes.size();
        supervisor.report_leg(measured);
        const MissionReport so_far = supervisor.report();
        const LegRecord& last = so_far.legs.back();
        std::printf("%6d %6d %10.1f %10.1f %s\n", from, last.to, last.expected_time, last.actual_time,
                    so_far.reroutes.size() > reroutes ? "re-routed" : "");
    }
    const MissionReport report = supervisor.report();
    std::printf("%s: %zu legs, %zu re-routes, %.0f s flown of %.0f s, %.0f s left, compute %.2f s\n",
                to_string(report.status).c_str(), report.legs.size(), report.reroutes.size(), report.route_time,
                report.battery_time, report.remaining_time, report.compute_time);
    return report.status == MissionStatus::InfeasibleStart ? 1 : 0;
}
