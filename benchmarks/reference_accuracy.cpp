// Accuracy of the reference planner against analytic optima (and its time per leg).
//   build/cpp/auvplan_reference_accuracy [benchmarks/results/reference_accuracy.md]
#include <auvplan/auvplan.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
using namespace auvplan;
namespace {
struct Shear final : CurrentField { using CurrentField::velocity; Velocity2 velocity(double, double y, double, double) const override { return {0.5*y, 0}; } };
struct BH final : CurrentField { using CurrentField::velocity; Velocity2 velocity(double x, double y, double, double) const override { double w = std::exp(-x*x-y*y+0.25); return {y*w, -x*w}; } };
std::ostringstream table;
}  // namespace

static void row(const char* name, const Eigen::Vector3d& a, const Eigen::Vector3d& b, const CurrentField& f, double speed, double exact, ReferencePlannerOptions o = {}) {
    auto t0 = std::chrono::steady_clock::now();
    auto r = plan_reference_path(a, b, f, speed, o);
    double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now()-t0).count();
    double st = straight_leg_time(a, b, f, speed, 0.0, 256);
    char line[256];
    if (exact > 0) std::snprintf(line, sizeof line, "| %s | %.6f | %.6f | %+.3f %% | %.6g | %.0f |\n", name, exact, r.travel_time, 100*(r.travel_time/exact-1), st, ms);
    else std::snprintf(line, sizeof line, "| %s | - | %.2f | - | %.2f | %.0f |\n", name, r.travel_time, st, ms);
    table << line;
}
int main(int argc, char** argv) {
    table << "# Reference planner accuracy\n\nV = 1 m/s unless stated; default options (grid 160 cells, stencil radius 4, 40 relaxation sweeps).\n"
             "Produced by `auvplan_reference_accuracy` (benchmarks/reference_accuracy.cpp).\n\n"
             "| case | optimum (s) | reference (s) | error | straight leg (s) | ms |\n|---|---|---|---|---|---|\n";
    row("uniform c=(0.5,0), to (10,10)", {0,0,0},{10,10,0}, UniformCurrentField(0.5,0), 1.0, 10.971675);
    row("uniform c=(0.3,0.4), to (10,0)", {0,0,0},{10,0,0}, UniformCurrentField(0.3,0.4), 1.0, 8.220202);
    row("uniform c=(0.5,0), to (-10,0)", {0,0,0},{-10,0,0}, UniformCurrentField(0.5,0), 1.0, 20.0);
    row("shear u=0.5y, to (6,0)", {0,0,0},{6,0,0}, Shear(), 1.0, 4.939092);
    row("shear u=0.5y, to (5,2)", {0,0,0},{5,2,0}, Shear(), 1.0, 3.573546);
    for (double g : {10.0, 50.0}) {
        LambVortexField f(Eigen::MatrixX2d::Zero(1,2), Eigen::VectorXd::Constant(1,2.0), Eigen::VectorXd::Constant(1,g));
        row(g < 20 ? "Lamb vortex Γ=10, ρ=2 at start, to (3,4)" : "Lamb vortex Γ=50, ρ=2 at start, to (3,4)", {0,0,0},{3,4,0}, f, 1.0, 5.0);
    }
    ReferencePlannerOptions wide; wide.window_margin = 1.0;
    row("Bryson-Ho, (-2,0) to (0.5,-1.6), margin 1", {-2,0,0},{0.5,-1.6,0}, BH(), 1.0, 3.519740, wide);
    LambVortexOptions lo; lo.peak_speed_ratio = 0.7; lo.seed = 3;
    auto f = LambVortexField::random(lo);
    row("paper-like field (11 vortices, peak 70 % of V), 2.5 km leg, V = 5.5 kn", {3000,3000,20},{5000,4500,60}, f, Vehicle::paper().speed, -1);
    std::fputs(table.str().c_str(), stdout);
    if (argc > 1) std::ofstream(argv[1]) << table.str();
    return 0;
}
