// Links the installed library and checks one ground truth: the straight-leg time in a uniform
// current (V = 1 m/s, c = (0.5, 0), 10 m east: 10 / 1.5 s).
#include <auvplan/auvplan.hpp>

#include <cmath>
#include <cstdio>

int main() {
    const auvplan::UniformCurrentField field(0.5, 0.0);
    const double t = auvplan::straight_leg_time({0, 0, 0}, {10, 0, 0}, field, 1.0);
    std::printf("auvplan %s: leg time %.6f s\n", auvplan::kVersion, t);
    return std::abs(t - 10.0 / 1.5) < 1e-9 ? 0 : 1;
}
