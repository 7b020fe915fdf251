// A vehicle-software style use of auvplan: build the paper's current field, plan one leg as a
// B-spline through it under the vehicle limits, and compare with the straight leg.
#include <auvplan/auvplan.hpp>

#include <cstdio>

int main() {
    using namespace auvplan;
    const Vehicle vehicle = Vehicle::paper();
    LambVortexOptions currents;  // 11 vortices over 10 km x 10 km, peak at half the vehicle speed
    currents.seed = 7;
    const LambVortexField field = LambVortexField::random(currents);

    const Eigen::Vector3d from(1000, 1000, 20), to(3500, 2800, 50);
    LocalPathOptions options;
    options.problem.map.x_min = options.problem.map.y_min = 0.0;  // stay in the 10 km x 10 km area
    options.problem.map.x_max = options.problem.map.y_max = 10000.0;
    const LocalPathPlanner planner(options);
    const LocalPath leg = planner.plan(from, to, field, vehicle);
    std::printf("leg %s: length %.1f m, travel time %.1f s (straight line %.1f s), %ld evaluations, %.1f ms\n",
                to_string(leg.status).c_str(), leg.length, leg.travel_time, leg.straight_time, leg.evaluations,
                1e3 * leg.wall_time);

    SolverSettings settings;
    settings.set_seed(1);
    const TestFunction sphere = TestFunction::standard("sphere", 5);
    const Result r = make_optimizer("foa", settings)->solve(sphere);
    std::printf("foa on 5-D sphere: cost %.3g after %ld evaluations (%s)\n", r.cost, r.evaluations,
                to_string(r.status).c_str());
    return leg.feasible && leg.travel_time <= leg.straight_time && r.cost < 1e-3 ? 0 : 1;
}
