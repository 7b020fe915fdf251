// Accuracy of the reference planner and the local path planner on the Zermelo cases with known
// optima (auvplan::zermelo_cases), with the time each takes. Writes a Markdown table to stdout
// and, given a path, to that file:  auvplan_zermelo_accuracy benchmarks/results/zermelo_accuracy.md
#include <auvplan/auvplan.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace auvplan;

namespace {
constexpr int kSeeds = 5;

double milliseconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

double percent(double time, double optimum) { return 100.0 * (time / optimum - 1.0); }

/// Median and worst error (%) and median milliseconds of a planner over the seeds.
std::string seeded(const ZermeloCase& c, const LocalPathOptions& base) {
    std::vector<double> err, ms;
    for (int seed = 0; seed < kSeeds; ++seed) {
        LocalPathOptions o = base;
        o.settings.set_seed(static_cast<std::uint64_t>(seed));
        const auto t0 = std::chrono::steady_clock::now();
        const LocalPath p = plan_local_path(c.start, c.goal, *c.field, Vehicle::unconstrained(c.speed), o);
        ms.push_back(milliseconds_since(t0));
        err.push_back(percent(p.travel_time, c.optimum));
    }
    std::sort(err.begin(), err.end());
    std::sort(ms.begin(), ms.end());
    char cell[96];
    std::snprintf(cell, sizeof cell, "%+.3f %% / %+.3f %% | %.0f", err[kSeeds / 2], err.back(), ms[kSeeds / 2]);
    return cell;
}
}  // namespace

int main(int argc, char** argv) {
    std::ostringstream table;
    table << "# Zermelo cases: reference planner and local path planner\n\n"
             "Error of the travel time against the known optimum; the local planner's columns give the median / "
             "worst over seeds 0-" << kSeeds - 1 << " and the median milliseconds. V = 1 m/s, no kinematic limits. "
             "Produced by `build/cpp/auvplan_zermelo_accuracy benchmarks/results/zermelo_accuracy.md` "
             "(benchmarks/zermelo_accuracy.cpp).\n\n"
             "| case | optimum (s) | straight leg (s) | reference (default options) | ms | local planner (default) | ms "
             "| FOA alone | ms |\n|---|---|---|---|---|---|---|---|---|\n";
    LocalPathOptions foa_alone;
    foa_alone.reference_seed = false;
    foa_alone.polish = "";
    for (const ZermeloCase& c : zermelo_cases()) {
        ReferencePlannerOptions ro;
        if (c.trap > 0.0) ro.window_margin = 1.0;  // Bryson-Ho's global optimum swings wide
        const auto t0 = std::chrono::steady_clock::now();
        const ReferencePath r = plan_reference_path(c.start, c.goal, *c.field, c.speed, ro);
        const double ref_ms = milliseconds_since(t0);
        const double straight = straight_leg_time(c.start, c.goal, *c.field, c.speed, 0.0, 256);
        char head[256];
        std::snprintf(head, sizeof head, "| %s | %.6f | %.4g | %+.3f %% | %.0f | ", c.name.c_str(), c.optimum, straight,
                      percent(r.travel_time, c.optimum), ref_ms);
        table << head << seeded(c, LocalPathOptions{}) << " | " << seeded(c, foa_alone) << " |\n";
    }
    table << "\nThe reference planner's Bryson-Ho row uses `window_margin = 1`. `inf`: no reachable path found.\n";
    std::fputs(table.str().c_str(), stdout);
    if (argc > 1) std::ofstream(argv[1]) << table.str();
    return 0;
}
