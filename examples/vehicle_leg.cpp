// A vehicle-software style use of auvplan: build the paper's current field, shape one leg as a
// B-spline, evaluate it against the vehicle limits, and compare with the straight leg.
#include <auvplan/auvplan.hpp>

#include <cstdio>

int main() {
    using namespace auvplan;
    const Vehicle vehicle = Vehicle::paper();
    LambVortexOptions currents;  // 11 vortices over 10 km x 10 km, peak at half the vehicle speed
    currents.seed = 7;
    const LambVortexField field = LambVortexField::random(currents);

    Eigen::MatrixX3d control(5, 3);
    control << 1000, 1000, 20,  2500, 1800, 30,  4000, 2600, 40,  5500, 3200, 45,  7000, 4000, 50;
    const BSpline leg(control);
    const PathEvaluation eval = evaluate_path(leg.sample_arc_length(200), field, vehicle);
    const double straight = straight_leg_time(control.row(0).transpose(), control.row(4).transpose(), field,
                                              vehicle.speed);
    std::printf("leg length %.1f m, travel time %.1f s (straight line %.1f s), cost %.1f, feasible %s\n",
                eval.length, eval.travel_time, straight, eval.cost, eval.feasible ? "yes" : "no");

    SolverSettings settings;
    settings.set_seed(1);
    const TestFunction sphere = TestFunction::standard("sphere", 5);
    const Result r = make_optimizer("foa", settings)->solve(sphere);
    std::printf("foa on 5-D sphere: cost %.3g after %ld evaluations (%s)\n", r.cost, r.evaluations,
                to_string(r.status).c_str());
    return eval.length > 0.0 && r.cost < 1e-3 ? 0 : 1;
}
