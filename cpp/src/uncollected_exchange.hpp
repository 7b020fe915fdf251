#pragma once
// Exchanges with the nodes no route of a fleet collects: such a node u goes into route a in place
// of a stop v of a (at v's place or at u's cheapest other gap), and v either moves to the cheapest
// gap of another route that has the time for it (the fleet gains u's score) or is dropped (when u
// scores more, or as much in less time). The single-route search exchanges a stop for a node only
// in the stop's own place and sees one route: a node that fits one route only once another takes a
// stop off it is out of its reach. Not public.
#include <algorithm>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

namespace auvplan::detail {

struct UncollectedMove {
    int node = -1;            ///< u, the node that comes in
    std::size_t walk = 0;     ///< a, the route it joins
    std::size_t stop = 0;     ///< v's place among a's stops
    std::size_t place = 0;    ///< u goes before a's stop `place` (== stop: in v's place)
    int to_walk = -1;         ///< the route v moves to; -1: v is dropped
    std::size_t to_place = 0; ///< v goes before that route's stop `to_place`; 0: it visits v already
    double gain = 0.0;        ///< the fleet's score gained
    double added = 0.0;       ///< the routes' time added in all (negative: saved)
};

/// The best exchange of a fleet's routes (each route's stops, start first and target last), the
/// most gain first and then the least time added; false when none gains (a gain of 0 counts when
/// it saves more than `tiny`). leg(k, x, y): route k's leg time; room[k]: the time route k may
/// still add; owner[x]: the route credited with node x (-1: none; only credited stops are
/// displaced); scores by node; by_score: the nodes that may come in, highest score first;
/// can_reach(k, x): whether route k may visit x. About 2 |stops| look-ups per (node, route).
class UncollectedExchange {
public:
    template <class Leg, class Reach>
    bool best(const std::vector<std::vector<int>>& stops, const Leg& leg, const Reach& can_reach,
              const std::vector<double>& room, const std::vector<int>& owner, const std::vector<double>& scores,
              const std::vector<int>& by_score, double tiny, UncollectedMove& out) {
        constexpr double kInf = std::numeric_limits<double>::infinity();
        const std::size_t walks = stops.size();
        gap_.resize(walks);
        skip_.resize(walks);
        eject_.resize(walks);
        for (std::size_t a = 0; a < walks; ++a) {
            const std::vector<int>& sa = stops[a];
            gap_[a].assign(sa.size(), 0.0);
            skip_[a].assign(sa.size(), 0.0);
            eject_[a].assign(sa.size(), Eject{});
            for (std::size_t q = 0; q + 1 < sa.size(); ++q) gap_[a][q] = leg(a, sa[q], sa[q + 1]);
            for (std::size_t p = 1; p + 1 < sa.size(); ++p) skip_[a][p] = leg(a, sa[p - 1], sa[p + 1]);
        }
        // Where a stop would go if it left its route: the route where it adds the least time,
        // found when first asked (most stops never are).
        auto ejected = [&](std::size_t a, std::size_t p) -> const Eject& {
            Eject& e = eject_[a][p];
            if (e.walk != Eject::kUnknown) return e;
            e.walk = -1;
            const int v = stops[a][p];
            for (std::size_t b = 0; b < walks; ++b) {
                if (b == a || !can_reach(b, v)) continue;
                const std::vector<int>& sb = stops[b];
                if (std::find(sb.begin(), sb.end(), v) != sb.end()) {  // b visits v already
                    e = Eject{static_cast<int>(b), 0, 0.0};
                    break;
                }
                for (std::size_t q = 0; q + 1 < sb.size(); ++q) {
                    const double d = leg(b, sb[q], v) + leg(b, v, sb[q + 1]) - gap_[b][q];
                    if (d <= room[b] && d < e.cost) e = Eject{static_cast<int>(b), q + 1, d};
                }
            }
            return e;
        };
        bool found = false;
        out = UncollectedMove{};
        out.gain = -1.0;
        out.added = kInf;
        for (int u : by_score) {  // the highest scores first: once one gains, the rest cannot gain more
            const double su = scores[static_cast<std::size_t>(u)];
            if (su < out.gain) break;
            if (owner[static_cast<std::size_t>(u)] >= 0) continue;
            for (std::size_t a = 0; a < walks; ++a) {
                if (!can_reach(a, u)) continue;
                const std::vector<int>& sa = stops[a];
                in_.resize(sa.size());
                out_.resize(sa.size());
                for (std::size_t q = 0; q < sa.size(); ++q) in_[q] = leg(a, sa[q], u), out_[q] = leg(a, u, sa[q]);
                // u's three cheapest gaps: displacing a stop spoils at most two of them.
                std::size_t top[3] = {0, 0, 0};
                double top_cost[3] = {kInf, kInf, kInf};
                for (std::size_t q = 0; q + 1 < sa.size(); ++q) {
                    double d = in_[q] + out_[q + 1] - gap_[a][q];
                    std::size_t at = q;
                    for (int i = 0; i < 3; ++i)
                        if (d < top_cost[i]) std::swap(d, top_cost[i]), std::swap(at, top[i]);
                }
                for (std::size_t p = 1; p + 1 < sa.size(); ++p) {
                    const int v = sa[p];
                    if (owner[static_cast<std::size_t>(v)] != static_cast<int>(a)) continue;
                    double ins = in_[p - 1] + out_[p + 1] - skip_[a][p];  // u in v's place
                    std::size_t place = p;
                    for (int i = 0; i < 3; ++i)
                        if (top[i] + 1 != p && top[i] != p) {  // the first gap v's removal leaves
                            if (top_cost[i] < ins) ins = top_cost[i], place = top[i] + 1;
                            break;
                        }
                    const double change = ins - (gap_[a][p - 1] + gap_[a][p] - skip_[a][p]);  // route a's time
                    if (!(change <= room[a])) continue;
                    // v dropped: a gain when u scores more, or as much in less time.
                    const double dropped = su - scores[static_cast<std::size_t>(v)];
                    double gain = dropped > 0.0 || (dropped == 0.0 && change < -tiny) ? dropped : -1.0;
                    double added = change;
                    int to_walk = -1;
                    std::size_t to_place = 0;
                    // v to another route: u's whole score, worth the look-up when it may be the best.
                    if (su > gain && su >= out.gain) {
                        const Eject& e = ejected(a, p);
                        if (e.walk >= 0) gain = su, added = change + e.cost, to_walk = e.walk, to_place = e.at;
                    }
                    if (gain < 0.0) continue;
                    if (gain > out.gain || (gain == out.gain && added < out.added)) {
                        out = UncollectedMove{u, a, p, place, to_walk, to_place, gain, added};
                        found = true;
                    }
                }
            }
        }
        return found;
    }

    /// The stops of the move's two routes after it: `walk` the joined route's, `to` the other's
    /// (when v moves to one that does not visit it yet; untouched otherwise).
    static void apply(const UncollectedMove& m, std::vector<int>& walk, std::vector<int>* to) {
        const int v = walk[m.stop];
        if (m.place == m.stop) {
            walk[m.stop] = m.node;
        } else {
            walk.insert(walk.begin() + static_cast<std::ptrdiff_t>(m.place), m.node);
            walk.erase(walk.begin() + static_cast<std::ptrdiff_t>(m.stop + (m.place < m.stop ? 1 : 0)));
        }
        if (to != nullptr && m.to_walk >= 0 && m.to_place > 0)
            to->insert(to->begin() + static_cast<std::ptrdiff_t>(m.to_place), v);
    }

private:
    struct Eject {
        static constexpr int kUnknown = -2;
        int walk = kUnknown;  ///< the route that would take the stop, -1 none, kUnknown not asked yet
        std::size_t at = 0;   ///< its place there; 0: that route visits it already
        double cost = std::numeric_limits<double>::infinity();  ///< the time it adds there
    };
    std::vector<std::vector<double>> gap_;   ///< per route, each gap's leg
    std::vector<std::vector<double>> skip_;  ///< per route and interior stop, the leg that skips it
    std::vector<std::vector<Eject>> eject_;  ///< per route and stop
    std::vector<double> in_, out_;           ///< legs from each stop to a node, and back
};

}  // namespace auvplan::detail
