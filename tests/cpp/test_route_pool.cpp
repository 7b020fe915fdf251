// The fleet search's route pool: its set packing against brute force.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <random>
#include <vector>

#include "route_pool.hpp"

using auvplan::detail::RoutePool;
using auvplan::detail::Walk;

namespace {

Walk walk_of(std::vector<int> nodes, double time) {
    Walk w;
    w.nodes = std::move(nodes);
    w.time = time;
    return w;
}

}  // namespace

TEST(RoutePool, PacksTheDisjointRoutesOfMostScore) {
    RoutePool pool({0, 0}, 8);  // two interchangeable vehicles
    pool.add(0, walk_of({0, 1, 2, 7}, 5.0), {1, 2}, 10.0);
    pool.add(1, walk_of({0, 2, 3, 7}, 5.0), {2, 3}, 9.0);
    pool.add(0, walk_of({0, 3, 4, 7}, 5.0), {3, 4}, 8.0);
    pool.add(1, walk_of({0, 5, 7}, 5.0), {5}, 2.0);
    std::vector<const Walk*> packed;
    ASSERT_TRUE(pool.pack(17.0, 1000, packed));
    ASSERT_EQ(packed.size(), 2u);
    ASSERT_TRUE(packed[0] && packed[1]);
    std::vector<std::vector<int>> routes{packed[0]->nodes, packed[1]->nodes};
    std::sort(routes.begin(), routes.end());
    EXPECT_EQ(routes, (std::vector<std::vector<int>>{{0, 1, 2, 7}, {0, 3, 4, 7}}));  // 10 + 8, not 10 + 9
    EXPECT_FALSE(pool.pack(18.0, 1000, packed));  // nothing scores more than 18
}

TEST(RoutePool, AVehicleFliesOnlyTheRoutesOfItsClass) {
    RoutePool pool({0, 1}, 6);
    pool.add(0, walk_of({0, 1, 2, 5}, 4.0), {1, 2}, 10.0);
    pool.add(1, walk_of({1, 2, 5}, 4.0), {2}, 9.0);
    pool.add(1, walk_of({1, 3, 5}, 4.0), {3}, 4.0);
    std::vector<const Walk*> packed;
    ASSERT_TRUE(pool.pack(0.0, 1000, packed));
    ASSERT_TRUE(packed[0] && packed[1]);
    EXPECT_EQ(packed[0]->nodes, (std::vector<int>{0, 1, 2, 5}));
    EXPECT_EQ(packed[1]->nodes, (std::vector<int>{1, 3, 5}));  // {2} overlaps vehicle 0's route
}

TEST(RoutePool, KeepsTheFastestWalkOfACreditedSet) {
    RoutePool pool({0}, 5);
    pool.add(0, walk_of({0, 1, 2, 4}, 7.0), {1, 2}, 3.0);
    pool.add(0, walk_of({0, 2, 1, 4}, 6.0), {1, 2}, 3.0);
    pool.add(0, walk_of({0, 1, 3, 2, 4}, 9.0), {1, 2}, 3.0);
    EXPECT_EQ(pool.size(), 1u);
    std::vector<const Walk*> packed;
    ASSERT_TRUE(pool.pack(0.0, 100, packed));
    EXPECT_EQ(packed[0]->nodes, (std::vector<int>{0, 2, 1, 4}));
    EXPECT_EQ(pool.pack(0.0, 0, packed), false);  // no step allowed: nothing found
}

TEST(RoutePool, MatchesBruteForceOnRandomPools) {
    std::mt19937 rng(7);
    for (int trial = 0; trial < 200; ++trial) {
        const std::vector<int> classes = trial % 2 ? std::vector<int>{0, 0, 1} : std::vector<int>{0, 1, 0};
        const int n = 12;
        RoutePool pool(classes, n);
        struct Entry {
            int cls;
            std::vector<int> credited;
            double score;
        };
        std::vector<Entry> entries;
        const int count = 5 + static_cast<int>(rng() % 20);
        for (int e = 0; e < count; ++e) {
            const std::size_t k = rng() % classes.size();
            std::vector<int> credited;
            for (int v = 1; v < n - 1; ++v)
                if (rng() % 4 == 0) credited.push_back(v);
            if (credited.empty()) continue;
            double score = 0.0;
            for (int v : credited) score += 1.0 + v % 3;
            pool.add(k, walk_of(credited, 1.0), credited, score);
            entries.push_back({classes[k], credited, score});
        }
        // Brute force: every vehicle any entry of its class or none, credited nodes disjoint.
        double best = 0.0;
        std::vector<char> used(n, 0);
        std::function<void(std::size_t, double)> all = [&](std::size_t d, double sum) {
            if (d == classes.size()) {
                best = std::max(best, sum);
                return;
            }
            all(d + 1, sum);
            for (const Entry& e : entries) {
                if (e.cls != classes[d]) continue;
                if (std::any_of(e.credited.begin(), e.credited.end(), [&](int v) { return used[v]; })) continue;
                for (int v : e.credited) used[v] = 1;
                all(d + 1, sum + e.score);
                for (int v : e.credited) used[v] = 0;
            }
        };
        all(0, 0.0);
        std::vector<const Walk*> packed;
        if (best == 0.0) {
            EXPECT_FALSE(pool.pack(0.0, 1'000'000, packed));
            continue;
        }
        ASSERT_TRUE(pool.pack(0.0, 1'000'000, packed)) << "trial " << trial;
        double sum = 0.0;
        std::vector<char> seen(n, 0);
        for (std::size_t d = 0; d < packed.size(); ++d) {
            if (!packed[d]) continue;
            const auto it = std::find_if(entries.begin(), entries.end(), [&](const Entry& e) {
                return e.cls == classes[d] && e.credited == packed[d]->nodes;
            });
            ASSERT_NE(it, entries.end()) << "trial " << trial << ": a route of another class";
            for (int v : it->credited) {
                EXPECT_FALSE(seen[v]) << "trial " << trial << ": node " << v << " twice";
                seen[v] = 1;
            }
            sum += it->score;
        }
        EXPECT_DOUBLE_EQ(sum, best) << "trial " << trial;
        EXPECT_FALSE(pool.pack(best, 1'000'000, packed)) << "trial " << trial;
    }
}

TEST(RoutePool, AFullClassKeepsItsBetterHalf) {
    RoutePool pool({0}, 256);
    pool.add(0, walk_of({0, 1, 255}, 1.0), {1}, 1000.0);  // the best, met first
    std::size_t added = 1;
    for (int a = 2; a < 255 && added < RoutePool::kCapacity + 1; ++a)
        for (int b = a + 1; b < 255 && added < RoutePool::kCapacity + 1; ++b, ++added)
            pool.add(0, walk_of({0, a, b, 255}, 1.0), {a, b}, static_cast<double>(a + b));
    // Full at kCapacity: the better half stays, then the last one joins it.
    EXPECT_EQ(pool.size(), RoutePool::kCapacity / 2 + 1);
    std::vector<const Walk*> packed;
    ASSERT_TRUE(pool.pack(0.0, 1000, packed));
    EXPECT_EQ(packed[0]->nodes, (std::vector<int>{0, 1, 255}));
}
