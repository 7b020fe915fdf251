#pragma once
// Points in the plane as a test's complete graph: a leg's time is its length over the speed.
#include <cmath>
#include <vector>

namespace auvplan::test_support {

struct PlanePoints {
    std::vector<double> x, y;
    double leg(int u, int v, double speed) const { return std::hypot(x[u] - x[v], y[u] - y[v]) / speed; }
    /// A route's time through its stops in order.
    double time(const std::vector<int>& stops, double speed) const {
        double t = 0.0;
        for (std::size_t i = 1; i < stops.size(); ++i) t += leg(stops[i - 1], stops[i], speed);
        return t;
    }
};

}  // namespace auvplan::test_support
