// The fleet search's tail exchange (2-opt* between two routes): its best cut against brute force.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "tail_exchange.hpp"
#include "plane_points.hpp"

using auvplan::detail::best_tail_exchange;
using auvplan::detail::joined_at;
using auvplan::detail::TailCut;

namespace {

using Points = auvplan::test_support::PlanePoints;

}  // namespace

TEST(TailExchange, UncrossesTwoRoutesThatCross) {
    // Start 0 at (0, 0), target 5 at (10, 0). Route a runs low then high, route b high then low:
    // they cross in the middle; exchanging the tails after the first stops gives two routes
    // that stay on their sides.
    Points p{{0, 3, 3, 7, 7, 10}, {0, -2, 2, 2, -2, 0}};
    const std::vector<int> a{0, 1, 3, 5}, b{0, 2, 4, 5};
    auto leg = [&](int u, int v) { return p.leg(u, v, 1.0); };
    TailCut cut;
    ASSERT_TRUE(best_tail_exchange(a, b, leg, leg, 100.0, 100.0, 1e-9, cut));
    EXPECT_EQ(joined_at(a, cut.a, b, cut.b), (std::vector<int>{0, 1, 4, 5}));
    EXPECT_EQ(joined_at(b, cut.b, a, cut.a), (std::vector<int>{0, 2, 3, 5}));
    EXPECT_NEAR(cut.time, p.time({0, 1, 4, 5}, 1.0) + p.time({0, 2, 3, 5}, 1.0), 1e-12);
    // The uncrossed routes have nothing left to exchange.
    EXPECT_FALSE(best_tail_exchange(std::vector<int>{0, 1, 4, 5}, std::vector<int>{0, 2, 3, 5}, leg, leg, 100.0, 100.0,
                                    1e-9, cut));
}

TEST(TailExchange, MatchesBruteForceOnRandomRoutesOfTwoVehicles) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> coordinate(0.0, 10.0);
    int found = 0;
    for (int trial = 0; trial < 300; ++trial) {
        const int n = 14;
        Points p;
        for (int v = 0; v < n; ++v) p.x.push_back(coordinate(rng)), p.y.push_back(coordinate(rng));
        // Vehicle b is slower: a route's time depends on who flies it.
        const double speed_a = 1.0, speed_b = 0.7;
        auto leg_a = [&](int u, int v) { return p.leg(u, v, speed_a); };
        auto leg_b = [&](int u, int v) { return p.leg(u, v, speed_b); };
        std::vector<int> a{0}, b{0};
        for (int v = 1; v < n - 1; ++v) (rng() % 2 ? a : b).push_back(v);
        a.push_back(n - 1), b.push_back(n - 1);
        const double a_limit = p.time(a, speed_a) * (0.9 + 0.3 * (rng() % 100) / 100.0);
        const double b_limit = p.time(b, speed_b) * (0.9 + 0.3 * (rng() % 100) / 100.0);
        // Brute force: every pair of cuts, the new routes timed from scratch.
        const double before = p.time(a, speed_a) + p.time(b, speed_b);
        double best = before - 1e-9;
        bool any = false;
        for (std::size_t i = 0; i + 1 < a.size(); ++i)
            for (std::size_t j = 0; j + 1 < b.size(); ++j) {
                const double ta = p.time(joined_at(a, i, b, j), speed_a);
                const double tb = p.time(joined_at(b, j, a, i), speed_b);
                if (ta <= a_limit && tb <= b_limit && ta + tb < best) best = ta + tb, any = true;
            }
        TailCut cut;
        ASSERT_EQ(best_tail_exchange(a, b, leg_a, leg_b, a_limit, b_limit, 1e-9, cut), any) << "trial " << trial;
        if (!any) continue;
        ++found;
        EXPECT_NEAR(cut.time, best, 1e-9) << "trial " << trial;
        const auto new_a = joined_at(a, cut.a, b, cut.b), new_b = joined_at(b, cut.b, a, cut.a);
        EXPECT_NEAR(p.time(new_a, speed_a) + p.time(new_b, speed_b), cut.time, 1e-9) << "trial " << trial;
        EXPECT_LE(p.time(new_a, speed_a), a_limit) << "trial " << trial;
        EXPECT_LE(p.time(new_b, speed_b), b_limit) << "trial " << trial;
    }
    EXPECT_GT(found, 100);  // the random routes mostly have an exchange that saves time
}
