// The fleet search's exchanges with the uncollected nodes: an analytic case, and the best move
// against brute force (every node, route, stop, place and receiving route tried from scratch).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "uncollected_exchange.hpp"
#include "plane_points.hpp"

using auvplan::detail::UncollectedExchange;
using auvplan::detail::UncollectedMove;

namespace {

using Points = auvplan::test_support::PlanePoints;

std::vector<int> by_score(const std::vector<double>& scores) {
    std::vector<int> order;
    for (std::size_t v = 0; v < scores.size(); ++v)
        if (scores[v] > 0.0) order.push_back(static_cast<int>(v));
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return scores[a] > scores[b]; });
    return order;
}

}  // namespace

TEST(UncollectedExchange, MovesAStopToTheRouteWithTimeSoThatANodeFits) {
    // Start 0 at (0, 0), target 5 at (10, 0). Route a (0 1 5) runs along the line and has no time
    // left; route b (0 2 5) runs high and has plenty. Node 3 (score 5) lies off a's line: it fits a
    // only in place of stop 1, which b can take on its way. Node 4 scores less and fits nowhere.
    Points p{{0, 5, 6, 5, 5, 10}, {0, 0, 4, 1.5, -8, 0}};
    const std::vector<double> scores{0, 2, 3, 5, 1, 0};
    const std::vector<int> owner{-1, 0, 1, -1, -1, -1};
    const std::vector<std::vector<int>> stops{{0, 1, 5}, {0, 2, 5}};
    auto leg = [&](std::size_t, int u, int v) { return p.leg(u, v, 1.0); };
    auto reach = [](std::size_t, int) { return true; };
    const double a_budget = p.time({0, 3, 5}, 1.0) + 1e-6, b_budget = 20.0;
    const std::vector<double> room{a_budget - p.time(stops[0], 1.0), b_budget - p.time(stops[1], 1.0)};
    UncollectedExchange x;
    UncollectedMove m;
    ASSERT_TRUE(x.best(stops, leg, reach, room, owner, scores, by_score(scores), 1e-9, m));
    EXPECT_EQ(m.node, 3);
    EXPECT_EQ(m.walk, 0u);
    EXPECT_EQ(m.to_walk, 1);
    EXPECT_DOUBLE_EQ(m.gain, 5.0);  // node 1 stays collected: by route b
    std::vector<int> a = stops[0], b = stops[1];
    UncollectedExchange::apply(m, a, &b);
    EXPECT_EQ(a, (std::vector<int>{0, 3, 5}));
    EXPECT_EQ(b, (std::vector<int>{0, 1, 2, 5})) << "stop 1 goes where it adds the least time";
    EXPECT_NEAR(m.added, p.time(a, 1.0) + p.time(b, 1.0) - p.time(stops[0], 1.0) - p.time(stops[1], 1.0), 1e-12);
    // With no route to take stop 1, node 3 replaces it only because it scores more (5 - 2).
    const std::vector<double> no_room{room[0], 0.0};
    ASSERT_TRUE(x.best(stops, leg, reach, no_room, owner, scores, by_score(scores), 1e-9, m));
    EXPECT_EQ(m.to_walk, -1);
    EXPECT_DOUBLE_EQ(m.gain, 3.0);
    // Node 3 worth less than stop 1 and nowhere to put stop 1: nothing gains.
    std::vector<double> low = scores;
    low[3] = 1.5;
    EXPECT_FALSE(x.best(stops, leg, reach, no_room, owner, low, by_score(low), 1e-9, m));
}

TEST(UncollectedExchange, MatchesBruteForceOnRandomFleetsOfTwoSpeeds) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> coordinate(0.0, 10.0);
    int moved = 0, dropped = 0;
    for (int trial = 0; trial < 400; ++trial) {
        const int n = 16;
        const std::size_t walks = 2 + static_cast<std::size_t>(trial % 2);
        Points p;
        std::vector<double> scores(n, 0.0);
        for (int v = 0; v < n; ++v) {
            p.x.push_back(coordinate(rng)), p.y.push_back(coordinate(rng));
            if (v > 0 && v < n - 1) scores[v] = static_cast<double>(1 + rng() % 4);  // ties happen
        }
        std::vector<double> speed{1.0, 0.7, 1.3};
        auto leg = [&](std::size_t k, int u, int v) { return p.leg(u, v, speed[k]); };
        // Each interior node on one route, or on none (uncollected); some unreachable per route.
        std::vector<std::vector<int>> stops(walks, std::vector<int>{0});
        std::vector<int> owner(n, -1);
        for (int v = 1; v < n - 1; ++v) {
            const std::size_t k = rng() % (walks + 2);
            if (k < walks) stops[k].push_back(v), owner[v] = static_cast<int>(k);
        }
        for (auto& s : stops) s.push_back(n - 1);
        std::vector<std::vector<char>> reachable(walks, std::vector<char>(n, 1));
        for (std::size_t k = 0; k < walks; ++k)
            for (int v = 1; v < n - 1; ++v)
                if (owner[v] < 0 && rng() % 5 == 0) reachable[k][v] = 0;
        auto reach = [&](std::size_t k, int v) { return reachable[k][v] != 0; };
        std::vector<double> room(walks);
        for (std::size_t k = 0; k < walks; ++k) room[k] = 0.05 * (rng() % 60);
        auto time_of = [&](std::size_t k, const std::vector<int>& s) { return p.time(s, speed[k]); };

        // Brute force: the most gain, then the least time added.
        double best_gain = -1.0, best_added = INFINITY;
        for (int u = 1; u < n - 1; ++u) {
            if (owner[u] >= 0) continue;
            for (std::size_t a = 0; a < walks; ++a) {
                if (!reach(a, u)) continue;
                for (std::size_t at = 1; at + 1 < stops[a].size(); ++at) {
                    const int v = stops[a][at];
                    std::vector<int> without = stops[a];
                    without.erase(without.begin() + static_cast<std::ptrdiff_t>(at));
                    for (std::size_t place = 1; place < without.size(); ++place) {
                        std::vector<int> with = without;
                        with.insert(with.begin() + static_cast<std::ptrdiff_t>(place), u);
                        const double change = time_of(a, with) - time_of(a, stops[a]);
                        if (change > room[a]) continue;
                        auto consider = [&](double gain, double added) {
                            if (gain > best_gain)
                                best_gain = gain, best_added = added;
                            else if (gain == best_gain)
                                best_added = std::min(best_added, added);
                        };
                        const double d = scores[u] - scores[v];
                        if (d > 0.0 || (d == 0.0 && change < -1e-9)) consider(d, change);
                        for (std::size_t b = 0; b < walks; ++b) {
                            if (b == a || !reach(b, v)) continue;
                            for (std::size_t q = 1; q < stops[b].size(); ++q) {
                                std::vector<int> other = stops[b];
                                other.insert(other.begin() + static_cast<std::ptrdiff_t>(q), v);
                                const double cost = time_of(b, other) - time_of(b, stops[b]);
                                if (cost <= room[b]) consider(scores[u], change + cost);
                            }
                        }
                    }
                }
            }
        }

        UncollectedExchange x;
        UncollectedMove m;
        const bool found = x.best(stops, leg, reach, room, owner, scores, by_score(scores), 1e-9, m);
        ASSERT_EQ(found, best_gain >= 0.0) << "trial " << trial;
        if (!found) continue;
        EXPECT_EQ(m.gain, best_gain) << "trial " << trial;
        EXPECT_NEAR(m.added, best_added, 1e-9) << "trial " << trial;
        // The move as applied: the routes' new times are what it claims, each within its room.
        std::vector<int> a = stops[m.walk];
        const std::size_t b_index = m.to_walk >= 0 ? static_cast<std::size_t>(m.to_walk) : m.walk;
        std::vector<int> b = stops[b_index];
        UncollectedExchange::apply(m, a, m.to_walk >= 0 ? &b : nullptr);
        EXPECT_NE(std::find(a.begin(), a.end(), m.node), a.end());
        const double a_added = time_of(m.walk, a) - time_of(m.walk, stops[m.walk]);
        EXPECT_LE(a_added, room[m.walk] + 1e-12);
        double added = a_added;
        if (m.to_walk >= 0) {
            const double b_added = time_of(b_index, b) - time_of(b_index, stops[b_index]);
            EXPECT_LE(b_added, room[b_index] + 1e-12);
            added += b_added;
            ++moved;
        } else {
            ++dropped;
        }
        EXPECT_NEAR(added, m.added, 1e-9) << "trial " << trial;
    }
    EXPECT_GT(moved, 20);  // both kinds of move were exercised
    EXPECT_GT(dropped, 20);
}
