#include "auvplan/fleet_planner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>

#include "auvplan/detail/check.hpp"
#include "auvplan/detail/random.hpp"
#include "route_pool.hpp"
#include "route_search.hpp"
#include "tail_exchange.hpp"
#include "uncollected_exchange.hpp"

namespace auvplan {

namespace {

using Clock = std::chrono::steady_clock;
/// The share of kicks that rebuild the kicked routes from nothing rather than remove some of
/// their stops: on Chao's 4-vehicle instances of 100 nodes the mean gap to the best-known scores
/// was 1.3 % without, 0.9 % at 0.05, 0.27 % at 0.4 and 0.39 % at 1.
constexpr double kRebuildShare = 0.4;

/// Recombination rounds after the chains, and the steps of each round's set packing (about
/// 10 ns each).
constexpr int kRecombinations = 4;
constexpr long kPackEffort = 2'000'000;

/// The default effort (FleetPlannerOptions' -1): chains on small graphs (every vehicle's legs
/// all known) and on others, and kicks per chain.
constexpr int kSmallGraphRestarts = 17;
constexpr int kRestarts = 5;
constexpr int kKicksPerChain = 1000;

/// The nearest nodes of a stop whose walks' stops trade() tries it next to (a search's near
/// lists hold 16 on large graphs, every node on small ones).
constexpr std::size_t kTradeNear = 16;

/// The fleet's routes (one walk per vehicle that can start) and who is credited with each node.
struct Fleet {
    std::vector<detail::Walk> walks;
    std::vector<int> owner;  ///< per node: the walk credited with its score, -1 none
    double score = 0.0;
    double time = 0.0;  ///< the walks' times summed
};

/// The iterated local search over a fleet. Each vehicle's route is searched by its own
/// RouteContext (its start, target, battery and edge times) with the nodes credited to the other
/// vehicles excluded, so that the single-vehicle moves (insertion, exchange, 2-opt, relocation,
/// removal) serve the fleet; a kick removes stops from one or two routes, and the other routes
/// may take what it freed before the kicked ones refill: nodes move between vehicles that way.
class FleetSearch {
public:
    FleetSearch(std::vector<detail::RouteContext>& contexts, std::vector<double> scores, RouteObjective objective)
        : contexts_(contexts), scores_(std::move(scores)), objective_(objective) {
        const std::size_t n = scores_.size();
        excluded_.assign(n, 0);
        position_.assign(contexts_.size(), std::vector<int>(n, -1));
        reachable_.assign(n, 0);
        for (const auto& c : contexts_)
            for (int v : c.reachable()) reachable_[static_cast<std::size_t>(v)] = 1;
        double smallest = std::numeric_limits<double>::infinity();
        for (std::size_t v = 0; v < n; ++v) {
            if (reachable_[v]) reachable_score_ += scores_[v];
            if (scores_[v] > 0.0) smallest = std::min(smallest, scores_[v]);
        }
        for (const auto& c : contexts_) {
            total_budget_ += c.budget();
            all_legs_known_ = all_legs_known_ && c.scans_everything();
        }
        exchange_stops_.resize(contexts_.size());
        exchange_room_.resize(contexts_.size());
        for (std::size_t v = 0; v < n; ++v)
            if (reachable_[v] && scores_[v] > 0.0) by_score_.push_back(static_cast<int>(v));
        std::stable_sort(by_score_.begin(), by_score_.end(),
                         [&](int a, int b) { return scores_[static_cast<std::size_t>(a)] > scores_[static_cast<std::size_t>(b)]; });
        // Ties (equal scores) go by the routes' times, by a term that never outweighs a score.
        tie_weight_ = 1e-6 * (std::isfinite(smallest) ? smallest : 1.0);
    }

    /// Credits the walks' nodes: a node stays with the walk it was credited to while that walk
    /// still visits it, otherwise it goes to the first walk that does.
    void credit(Fleet& f) const {
        std::vector<int> owner(scores_.size(), -1);
        for (std::size_t k = 0; k < f.walks.size(); ++k)
            for (int v : f.walks[k].nodes)
                if (!f.owner.empty() && f.owner[static_cast<std::size_t>(v)] == static_cast<int>(k))
                    owner[static_cast<std::size_t>(v)] = static_cast<int>(k);
        f.time = 0.0;
        for (std::size_t k = 0; k < f.walks.size(); ++k) {
            f.time += f.walks[k].time;
            for (int v : f.walks[k].nodes)
                if (owner[static_cast<std::size_t>(v)] < 0 && scores_[static_cast<std::size_t>(v)] > 0.0)
                    owner[static_cast<std::size_t>(v)] = static_cast<int>(k);
        }
        f.score = 0.0;
        for (std::size_t v = 0; v < owner.size(); ++v)
            if (owner[v] >= 0) f.score += scores_[v];
        f.owner = std::move(owner);
    }

    /// Points context k at the fleet: the nodes credited to other walks count nothing for it.
    void focus_on(const Fleet& f, std::size_t k) {
        for (std::size_t v = 0; v < excluded_.size(); ++v)
            excluded_[v] = f.owner[v] >= 0 && f.owner[v] != static_cast<int>(k);
        contexts_[k].exclude(excluded_);
    }

    /// Searches walk k again with the other walks' nodes excluded.
    void improve(Fleet& f, std::size_t k, double greed, const std::vector<int>& tabu, const std::vector<int>* focus) {
        focus_on(f, k);
        contexts_[k].rescore(f.walks[k]);
        contexts_[k].improve(f.walks[k], -1, greed, tabu, focus);
        credit(f);
    }

    /// Moves between routes, which the single-route search cannot make: a stop of one walk goes
    /// to the cheapest gap of another when that saves time, and two walks trade a stop each (in
    /// each other's place) when that saves time, and walks with the same target exchange their
    /// tails when that saves time; the walks that gave stops up are refilled by insertion (they
    /// have time to spare now). Returns whether anything moved.
    bool trade(Fleet& f) {
        const std::size_t walks = f.walks.size();
        if (walks < 2 || expired()) return false;
        constexpr double kTiny = 1e-9;
        std::vector<std::vector<int>> stops(walks);
        // Where each node is a stop of each walk (-1: not), kept for the stops only.
        auto index = [&](std::size_t k, int value) {
            for (std::size_t q = 0; q < stops[k].size(); ++q)
                position_[k][static_cast<std::size_t>(stops[k][q])] = value < 0 ? -1 : static_cast<int>(q);
        };
        for (std::size_t k = 0; k < walks; ++k) {
            stops[k] = contexts_[k].stops(f.walks[k]);
            index(k, 0);
        }
        auto leg = [&](std::size_t k, int a, int b) { return contexts_[k].leg_time(a, b); };
        auto fits = [&](std::size_t k, const detail::Walk& w) { return w.time <= contexts_[k].budget() * (1 + 1e-12); };
        auto credited = [&](std::size_t k, int v) { return f.owner[static_cast<std::size_t>(v)] == static_cast<int>(k); };
        std::vector<char> gave(walks, 0);
        detail::Walk wa, wb;
        bool any = false;
        auto apply = [&](std::size_t a, std::vector<int> sa, std::size_t b, std::vector<int> sb) {
            if (!contexts_[a].walk_through_stops(sa, wa) || !fits(a, wa)) return false;
            if (!contexts_[b].walk_through_stops(sb, wb) || !fits(b, wb)) return false;
            const double before = f.walks[a].time + f.walks[b].time;
            if (!(wa.time + wb.time < before - kTiny)) return false;
            f.walks[a] = wa;
            f.walks[b] = wb;
            index(a, -1);
            index(b, -1);
            stops[a] = std::move(sa);
            stops[b] = std::move(sb);
            index(a, 0);
            index(b, 0);
            credit(f);
            return true;
        };
        // The stops of walk a a move of v may go next to: the other walks' stops among v's
        // kTradeNear nearest, found once per v through the walk credited with each (every gap of
        // every walk cost a search per leg on long routes, and on small graphs 10 % more time for
        // the same fleets).
        std::vector<std::size_t> candidates;
        std::vector<std::pair<std::size_t, std::size_t>> near_pairs;  // (walk, place) near v
        auto find_near = [&](std::size_t b, int v) {
            near_pairs.clear();
            const std::vector<int>& near = contexts_[b].near_nodes(v);
            for (std::size_t i = 0; i < std::min(near.size(), kTradeNear); ++i) {
                const int c = near[i];
                const int a = f.owner[static_cast<std::size_t>(c)];
                if (a < 0 || a == static_cast<int>(b)) continue;
                const int q = position_[static_cast<std::size_t>(a)][static_cast<std::size_t>(c)];
                if (q >= 0) near_pairs.push_back({static_cast<std::size_t>(a), static_cast<std::size_t>(q)});
            }
        };
        auto near_stops = [&](std::size_t a, int v) {
            candidates.clear();
            if (!contexts_[a].can_reach(v)) return;
            for (const auto& [w, q] : near_pairs)
                if (w == a) candidates.push_back(q);
        };
        for (std::size_t b = 0; b < walks; ++b)
            for (std::size_t p = 1; p + 1 < stops[b].size(); ++p) {
                const int v = stops[b][p];
                if (!credited(b, v)) continue;
                const std::vector<int>& sb = stops[b];
                const double saving = leg(b, sb[p - 1], v) + leg(b, v, sb[p + 1]) - leg(b, sb[p - 1], sb[p + 1]);
                bool moved = false;
                find_near(b, v);
                for (std::size_t a = 0; a < walks && !moved; ++a) {
                    if (a == b || near_pairs.empty()) continue;
                    const std::vector<int>& sa = stops[a];
                    near_stops(a, v);
                    // Relocation: v to the cheapest of those gaps of walk a.
                    double cheapest = std::numeric_limits<double>::infinity();
                    std::size_t at = 0;
                    for (std::size_t c : candidates)
                        for (std::size_t q = c > 0 ? c - 1 : 0; q <= c && q + 1 < sa.size(); ++q) {
                            const double d = leg(a, sa[q], v) + leg(a, v, sa[q + 1]) - leg(a, sa[q], sa[q + 1]);
                            if (d < cheapest || (d == cheapest && q + 1 < at)) cheapest = d, at = q + 1;
                        }
                    if (cheapest < saving - kTiny && f.walks[a].time + cheapest <= contexts_[a].budget() * (1 + 1e-12)) {
                        std::vector<int> new_a = sa, new_b = sb;
                        new_a.insert(new_a.begin() + static_cast<std::ptrdiff_t>(at), v);
                        new_b.erase(new_b.begin() + static_cast<std::ptrdiff_t>(p));
                        if (apply(a, std::move(new_a), b, std::move(new_b))) {
                            moved = true;
                            break;
                        }
                    }
                    // Swap: v takes the place of a stop u of walk a, u takes v's.
                    for (std::size_t q : candidates) {
                        if (q == 0 || q + 1 >= sa.size()) continue;
                        const int u = sa[q];
                        if (!credited(a, u)) continue;
                        const double da = leg(a, sa[q - 1], v) + leg(a, v, sa[q + 1]) - leg(a, sa[q - 1], u) - leg(a, u, sa[q + 1]);
                        const double db = leg(b, sb[p - 1], u) + leg(b, u, sb[p + 1]) - leg(b, sb[p - 1], v) - leg(b, v, sb[p + 1]);
                        if (!(da + db < -kTiny) || f.walks[a].time + da > contexts_[a].budget() * (1 + 1e-12) ||
                            f.walks[b].time + db > contexts_[b].budget() * (1 + 1e-12))
                            continue;
                        std::vector<int> new_a = sa, new_b = sb;
                        new_a[q] = v;
                        new_b[p] = u;
                        if (apply(a, std::move(new_a), b, std::move(new_b))) {
                            moved = true;
                            break;
                        }
                    }
                }
                if (moved) {
                    gave[b] = 1;
                    any = true;
                    --p;  // the stop now at p is new
                }
            }
        if (tail_exchange(stops, apply)) {
            std::fill(gave.begin(), gave.end(), 1);
            any = true;
        }
        for (std::size_t k = 0; k < walks; ++k) index(k, -1);
        const std::vector<int> insertion_only;
        for (std::size_t k = 0; k < walks; ++k)
            if (gave[k]) improve(f, k, 1.0, {}, &insertion_only);
        return any;
    }

    /// Tail exchanges (see tail_exchange.hpp) between walks with the same target, each pair's
    /// best, while they save time (at most four passes). For walks whose legs are all known: a
    /// pair costs a table look-up per pair of their stops.
    template <class Apply>
    bool tail_exchange(std::vector<std::vector<int>>& stops, Apply& apply) {
        constexpr double kTiny = 1e-9;
        bool any = false;
        for (int pass = 0; pass < 4; ++pass) {
            bool moved = false;
            for (std::size_t a = 0; a < stops.size(); ++a)
                for (std::size_t b = a + 1; b < stops.size(); ++b) {
                    if (expired()) return any;
                    const auto& ca = contexts_[a];
                    const auto& cb = contexts_[b];
                    if (ca.target() != cb.target() || !ca.scans_everything() || !cb.scans_everything()) continue;
                    detail::TailCut cut;
                    if (!detail::best_tail_exchange(stops[a], stops[b], [&](int u, int v) { return ca.leg_time(u, v); },
                                                    [&](int u, int v) { return cb.leg_time(u, v); },
                                                    ca.budget() * (1 + 1e-12), cb.budget() * (1 + 1e-12), kTiny, cut))
                        continue;
                    if (apply(a, detail::joined_at(stops[a], cut.a, stops[b], cut.b), b,
                              detail::joined_at(stops[b], cut.b, stops[a], cut.a)))
                        moved = any = true;
                }
            if (!moved) break;
        }
        return any;
    }

    /// Exchanges with the nodes no walk collects (see uncollected_exchange.hpp), the best while one
    /// gains, at most eight. For walks whose legs are all known.
    bool exchange_uncollected(Fleet& f) {
        if (!all_legs_known_) return false;
        const std::size_t walks = f.walks.size();
        constexpr double kTiny = 1e-9;
        auto leg = [&](std::size_t k, int a, int b) { return contexts_[k].leg_time(a, b); };
        auto can_reach = [&](std::size_t k, int v) { return contexts_[k].can_reach(v); };
        auto fits = [&](std::size_t k, const detail::Walk& w) { return w.time <= contexts_[k].budget() * (1 + 1e-12); };
        bool any = false;
        for (int pass = 0; pass < 8 && !expired(); ++pass) {
            for (std::size_t k = 0; k < walks; ++k) {
                exchange_stops_[k] = contexts_[k].stops(f.walks[k]);
                exchange_room_[k] = contexts_[k].budget() * (1 + 1e-12) - f.walks[k].time;
            }
            detail::UncollectedMove m;
            if (!exchange_.best(exchange_stops_, leg, can_reach, exchange_room_, f.owner, scores_, by_score_, kTiny, m))
                break;
            // The walks rebuilt from their new stops and checked; kept only when the fleet gains.
            const std::size_t a = m.walk;
            const bool moves = m.to_walk >= 0 && m.to_place > 0;
            const std::size_t b = moves ? static_cast<std::size_t>(m.to_walk) : a;
            std::vector<int> new_a = exchange_stops_[a], new_b = exchange_stops_[b];
            detail::UncollectedExchange::apply(m, new_a, moves ? &new_b : nullptr);
            detail::Walk wa, wb;
            if (!contexts_[a].walk_through_stops(new_a, wa) || !fits(a, wa)) break;
            if (moves && (!contexts_[b].walk_through_stops(new_b, wb) || !fits(b, wb))) break;
            const double score_before = f.score, time_before = f.time;
            detail::Walk old_a = f.walks[a], old_b = f.walks[b];
            f.walks[a] = std::move(wa);
            if (moves) f.walks[b] = std::move(wb);
            credit(f);
            if (!(f.score > score_before || (f.score == score_before && f.time < time_before - kTiny))) {
                f.walks[b] = std::move(old_b);
                f.walks[a] = std::move(old_a);
                credit(f);
                break;
            }
            any = true;
        }
        return any;
    }

    double cost(const Fleet& f) const {
        const double fill = total_budget_ > 0.0 ? f.time / total_budget_ : 0.0;
        return -f.score + (objective_ == RouteObjective::ScoreFill ? -1.0 : 1.0) * tie_weight_ * fill;
    }
    bool better(const Fleet& a, const Fleet& b) const { return cost(a) < cost(b); }
    bool complete(const Fleet& f) const { return f.score >= reachable_score_; }
    /// Whether every vehicle's legs are all known (few reachable nodes: a kick costs little).
    bool all_legs_known() const { return all_legs_known_; }
    bool expired() const { return contexts_.front().expired(); }

    /// One chain: the walks built in `order` (spread: each through a seed node of its own first)
    /// with insertion by score / detour^greed, then `kicks` kicks (fewer when stagnant).
    Fleet chain(const std::vector<std::size_t>& order, double greed, bool spread, int kicks, int patience,
                std::uint64_t seed, const std::function<void(const Fleet&)>& on_better) {
        Fleet best;
        detail::Rng rng(seed);
        for (auto& c : contexts_) best.walks.push_back(c.fastest_walk());
        if (spread) spread_out(best, order, rng);
        credit(best);
        for (std::size_t k : order) improve(best, k, greed, {}, nullptr);
        trade(best);
        if (on_better) on_better(best);
        return iterate(std::move(best), kicks, patience, rng, on_better);
    }

    /// The iterated local search from a fleet: `kicks` kicks (fewer when stagnant); every
    /// trial's routes go to the pool.
    Fleet iterate(Fleet best, int kicks, int patience, detail::Rng& rng,
                  const std::function<void(const Fleet&)>& on_better) {
        const std::size_t vehicles = contexts_.size();
        remember(best);
        Fleet current = best, trial;
        std::vector<int> removed[2], focus[2];
        const std::vector<int> receiver_focus;  // insertion, then moves next to what it changed
        std::vector<std::size_t> others;
        int last_gain = 0;
        for (int kick = 0; kick < kicks; ++kick) {
            if (expired() || complete(best)) break;
            // Kick one route, or two (so that both may trade nodes), among those with stops.
            std::vector<std::size_t> kickable;
            std::size_t stops = 0;
            for (std::size_t k = 0; k < vehicles; ++k) {
                stops += current.walks[k].nodes.size();
                if (current.walks[k].nodes.size() > 2) kickable.push_back(k);
            }
            if (kickable.empty()) break;
            trial = current;
            std::size_t kicked[2] = {0, 0};
            std::size_t n_kicked = 0;
            const std::size_t wanted = kickable.size() > 1 && rng.uniform01() < 0.5 ? 2 : 1;
            // Now and then the kicked routes are rebuilt from nothing, so that the fleet can
            // share the area out anew.
            const bool rebuild = rng.uniform01() < kRebuildShare;
            while (n_kicked < wanted) {
                const std::size_t k = kickable[static_cast<std::size_t>(rng.index(kickable.size()))];
                if (n_kicked == 1 && k == kicked[0]) continue;
                focus_on(trial, k);
                detail::Walk w;
                if (rebuild) {
                    removed[n_kicked] = contexts_[k].stops(trial.walks[k]);
                    w = contexts_[k].fastest_walk();
                } else if (!contexts_[k].kick(trial.walks[k], rng, w, removed[n_kicked], focus[n_kicked],
                                              /*jumps=*/false)) {  // the rebuilds move routes between regions
                    break;
                }
                trial.walks[k] = std::move(w);
                kicked[n_kicked++] = k;
            }
            if (n_kicked == 0) continue;
            credit(trial);
            // The others in a random order, at most three of them: they may take what was freed.
            others.clear();
            for (std::size_t k = 0; k < vehicles; ++k)
                if (k != kicked[0] && (n_kicked < 2 || k != kicked[1])) others.push_back(k);
            for (std::size_t i = others.size(); i > 1; --i)
                std::swap(others[i - 1], others[static_cast<std::size_t>(rng.index(i))]);
            if (others.size() > 3) others.resize(3);
            const bool others_first = rng.uniform01() < 0.5;
            auto refill_kicked = [&] {
                for (std::size_t i = 0; i < n_kicked; ++i)
                    improve(trial, kicked[i], detail::RouteContext::refill_greed(rng), removed[i], rebuild ? nullptr : &focus[i]);
            };
            if (!others_first) refill_kicked();
            for (std::size_t k : others) improve(trial, k, detail::RouteContext::refill_greed(rng), {}, &receiver_focus);
            if (others_first) refill_kicked();
            exchange_uncollected(trial);
            // Trades only save time: worth their cost on a trial that scores as much as the current fleet.
            if (trial.score >= current.score) trade(trial);
            remember(trial);
            // Walk on from a better fleet, or now and then from any; back to the best after a streak.
            if (better(trial, current) || rng.uniform01() < 0.1) current = trial;
            if (better(current, best)) {
                best = current;
                last_gain = kick;
                if (on_better) on_better(best);
            } else if (kick % 20 == 19) {
                current = best;
            }
            if (kick - last_gain >= std::max<int>(patience, static_cast<int>(stops))) break;
        }
        return best;
    }

    /// Starts the walks in different regions (small graphs, whose legs are all known): each walk
    /// through a seed node, the first drawn at random, each next the reachable node farthest from
    /// the seeds so far. Sequential insertion alone lets the first vehicle take the best nodes
    /// wherever they are, and no kick moves a whole fleet to a sectored split.
    void spread_out(Fleet& f, const std::vector<std::size_t>& order, detail::Rng& rng) {
        std::vector<int> seeds;
        for (std::size_t k : order) {
            const auto& c = contexts_[k];
            if (!c.scans_everything() || c.reachable().empty()) return;
            int pick = -1;
            if (seeds.empty()) {
                pick = c.reachable()[static_cast<std::size_t>(rng.index(c.reachable().size()))];
            } else {
                double farthest = -1.0;
                for (int v : c.reachable()) {
                    double nearest = std::numeric_limits<double>::infinity();
                    for (int s : seeds) nearest = std::min(nearest, std::min(c.leg_time(s, v), c.leg_time(v, s)));
                    if (nearest > farthest) farthest = nearest, pick = v;
                }
            }
            if (pick < 0) return;
            seeds.push_back(pick);
            f.walks[k] = contexts_[k].walk_through(pick);
        }
    }

    /// Puts the fleet's routes in the pool, each with the nodes credited to it.
    void remember(const Fleet& f) {
        if (pool_ == nullptr) return;
        for (std::size_t k = 0; k < f.walks.size(); ++k) {
            credited_.clear();
            double score = 0.0;
            for (int v : f.walks[k].nodes)
                if (f.owner[static_cast<std::size_t>(v)] == static_cast<int>(k)) credited_.push_back(v);
            std::sort(credited_.begin(), credited_.end());
            credited_.erase(std::unique(credited_.begin(), credited_.end()), credited_.end());
            for (int v : credited_) score += scores_[static_cast<std::size_t>(v)];
            pool_->add(k, f.walks[k], credited_, score);
        }
    }

    /// The pool's best pack of routes when it scores more than `than`: each vehicle flies its
    /// packed walk or its fastest one.
    bool recombine(const Fleet& than, long effort, Fleet& out) {
        std::vector<const detail::Walk*> packed;
        if (pool_ == nullptr || !pool_->pack(than.score, effort, packed)) return false;
        out = Fleet{};
        for (std::size_t k = 0; k < contexts_.size(); ++k)
            out.walks.push_back(packed[k] != nullptr ? *packed[k] : contexts_[k].fastest_walk());
        credit(out);
        return out.score > than.score;
    }

    void set_pool(detail::RoutePool* pool) { pool_ = pool; }

    /// Lengthens every walk towards its battery (score_fill) without giving up a node.
    void lengthen(Fleet& f) {
        for (std::size_t k = 0; k < f.walks.size(); ++k) {
            focus_on(f, k);
            contexts_[k].lengthen(f.walks[k]);
            credit(f);
        }
    }

private:
    std::vector<detail::RouteContext>& contexts_;
    std::vector<double> scores_;  ///< the graph's scores, the fleet's collected nodes at 0
    RouteObjective objective_;
    std::vector<char> excluded_;
    std::vector<char> reachable_;  ///< nodes some vehicle can reach
    std::vector<int> by_score_;  ///< the reachable nodes that score, highest score first
    std::vector<std::vector<int>> position_;  ///< trade(): per walk, each node's place among its stops, -1 none
    detail::RoutePool* pool_ = nullptr;
    std::vector<int> credited_;  ///< remember()'s scratch
    detail::UncollectedExchange exchange_;  ///< exchange_uncollected()'s search and scratch
    std::vector<std::vector<int>> exchange_stops_;
    std::vector<double> exchange_room_;
    double reachable_score_ = 0.0;
    double total_budget_ = 0.0;
    double tie_weight_ = 0.0;
    bool all_legs_known_ = true;
};

/// Per context, its vehicle's class: vehicles with the same start, target, battery, edge times
/// and removed edges can fly each other's routes.
std::vector<int> vehicle_classes(const FleetRequest& request, const std::vector<std::size_t>& vehicle_of) {
    std::vector<int> cls(vehicle_of.size());
    for (std::size_t i = 0; i < vehicle_of.size(); ++i) {
        const RouteRequest& a = request.vehicles[vehicle_of[i]];
        cls[i] = static_cast<int>(i);
        for (std::size_t j = 0; j < i; ++j) {
            const RouteRequest& b = request.vehicles[vehicle_of[j]];
            if (a.start == b.start && a.target == b.target && a.budget == b.budget && a.removed_edges == b.removed_edges &&
                a.edge_times.rows() == b.edge_times.rows() && a.edge_times == b.edge_times) {
                cls[i] = cls[j];
                break;
            }
        }
    }
    // Classes numbered 0, 1, ... in order of first appearance.
    std::vector<int> number(cls.size(), -1);
    int next = 0;
    for (int& c : cls) {
        if (number[static_cast<std::size_t>(c)] < 0) number[static_cast<std::size_t>(c)] = next++;
        c = number[static_cast<std::size_t>(c)];
    }
    return cls;
}

}  // namespace

void FleetRequest::validate(const OperatingGraph& graph) const {
    if (vehicles.empty()) detail::fail_argument("vehicles", "[]", "a fleet needs at least one vehicle");
    for (std::size_t k = 0; k < vehicles.size(); ++k) {
        try {
            vehicles[k].validate(graph);
        } catch (const std::invalid_argument& e) {
            throw std::invalid_argument("vehicles[" + std::to_string(k) + "]." + e.what());
        }
    }
    for (int c : collected)
        if (c < 0 || c >= graph.n_nodes())
            detail::fail_argument("collected", c, "unknown node (the graph has " + std::to_string(graph.n_nodes()) + ")");
}

void FleetPlannerOptions::validate() const {
    if (objective == RouteObjective::TimeFit)
        detail::fail_argument("objective", to_string(objective), "a fleet plans for score or score_fill");
    if (kicks < -1) detail::fail_argument("kicks", kicks, "must be non-negative, or -1 (1 000 per chain)");
    if (restarts < -1) detail::fail_argument("restarts", restarts, "must be non-negative, or -1 (by the graph)");
    if (patience < 1) detail::fail_argument("patience", patience, "must be positive");
    detail::require_limit("time_limit", time_limit);
}

FleetPlan plan_fleet(const OperatingGraph& graph, const FleetRequest& request, const FleetPlannerOptions& options) {
    const auto clock_start = Clock::now();
    request.validate(graph);
    options.validate();
    const auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - clock_start).count(); };
    FleetPlan out;
    out.seed = options.seed;
    const std::size_t n = static_cast<std::size_t>(graph.n_nodes());
    out.owner.assign(n, -1);
    out.routes.resize(request.vehicles.size());

    // The fleet's collected nodes count for no vehicle; each vehicle's request gets them all.
    std::vector<int> collected = request.collected;
    for (const auto& v : request.vehicles) collected.insert(collected.end(), v.collected.begin(), v.collected.end());
    std::sort(collected.begin(), collected.end());
    collected.erase(std::unique(collected.begin(), collected.end()), collected.end());
    std::vector<double> scores(graph.scores().data(), graph.scores().data() + graph.n_nodes());
    for (int c : collected) scores[static_cast<std::size_t>(c)] = 0.0;

    std::vector<detail::RouteContext> contexts;
    std::vector<std::size_t> vehicle_of;  // the request's index of each context
    for (std::size_t k = 0; k < request.vehicles.size(); ++k) {
        RouteRequest r = request.vehicles[k];
        r.collected = collected;
        Route& route = out.routes[k];
        route.budget = r.budget;
        route.solver = "fleet";
        route.seed = options.seed;
        detail::RouteContext context(graph, r, options.objective);
        route.shortest_time = context.from_start()[static_cast<std::size_t>(r.target)];
        if (!(route.shortest_time <= r.budget * (1 + 1e-12))) {
            route.message = detail::no_route_message(r, route.shortest_time);
            route.cost = std::numeric_limits<double>::infinity();
            continue;
        }
        contexts.push_back(std::move(context));
        vehicle_of.push_back(k);
    }
    if (std::isfinite(options.time_limit)) {
        const auto deadline = clock_start + std::chrono::duration_cast<Clock::duration>(
                                                std::chrono::duration<double>(options.time_limit));
        for (auto& c : contexts) c.set_deadline(deadline);
    }

    if (!contexts.empty()) {
        FleetSearch search(contexts, scores, options.objective);
        detail::RoutePool pool(vehicle_classes(request, vehicle_of), graph.n_nodes());
        search.set_pool(&pool);
        auto record = [&](const Fleet& f) {
            if (out.progress.empty() || f.score > out.progress.back().score ||
                (f.score == out.progress.back().score && f.time != out.progress.back().time))
                out.progress.push_back({elapsed(), f.score, f.time});
        };
        // Chains: the vehicles built in the request's order, then in orders and greeds drawn by
        // the seed (a vehicle built first takes the best nodes near it; the order decides who
        // serves what).
        // The effort by the graph where not given: on small graphs, whose legs are all known, a
        // kick costs a tenth of what it costs on 1 000 waypoints; on Chao's sets 4, 5 and 7, 18
        // chains reach 179-180 of the 198 best-known scores where 6 reach 168-175 (docs/fleet.md).
        const int restarts = options.restarts >= 0 ? options.restarts
                             : search.all_legs_known() ? kSmallGraphRestarts
                                                       : kRestarts;
        const int kicks = options.kicks >= 0 ? options.kicks : kKicksPerChain * (restarts + 1);
        const int chains = std::max(1, std::min(restarts + 1, std::max(1, kicks)));
        detail::Rng rng(options.seed ^ 0x2545f4914f6cdd1dULL);
        constexpr double kGreed[] = {1.0, 0.5, 2.0, 0.0, 0.25};
        Fleet best;
        for (int c = 0; c < chains; ++c) {
            if (c > 0 && search.expired()) break;  // the first chain always runs: it returns valid walks at once
            std::vector<std::size_t> order(contexts.size());
            std::iota(order.begin(), order.end(), std::size_t{0});
            if (c > 0)
                for (std::size_t i = order.size(); i > 1; --i)
                    std::swap(order[i - 1], order[static_cast<std::size_t>(rng.index(i))]);
            const std::uint64_t seed = rng.next();
            Fleet f = search.chain(order, kGreed[c % 5], c % 3 == 2, kicks / chains, options.patience, seed,
                                   [&](const Fleet& better) {
                                       if (best.walks.empty() || search.better(better, best)) record(better);
                                   });
            if (best.walks.empty() || search.better(f, best)) best = std::move(f);
            if (search.complete(best)) break;
        }
        // Recombination: the pool's best pack, searched on from, while that gains.
        for (int round = 0; round < kRecombinations && !search.expired() && !search.complete(best); ++round) {
            Fleet packed;
            if (!search.recombine(best, kPackEffort, packed)) break;
            detail::Rng chain_rng(rng.next());
            Fleet f = search.iterate(std::move(packed), options.patience, options.patience, chain_rng, [&](const Fleet& better) {
                if (search.better(better, best)) record(better);
            });
            if (!search.better(f, best)) break;
            best = std::move(f);
        }
        if (options.objective == RouteObjective::ScoreFill) search.lengthen(best);
        const Status status = search.expired() ? Status::TimeLimit : Status::Converged;
        for (std::size_t i = 0; i < contexts.size(); ++i) {
            const std::size_t k = vehicle_of[i];
            Route& route = out.routes[k];
            route.status = RouteStatus::Feasible;
            route.solver_status = status;
            route.nodes = best.walks[i].nodes;
            detail::set_route_legs(graph, request.vehicles[k], route);
            route.score = 0.0;
            for (std::size_t v = 0; v < n; ++v)
                if (best.owner[v] == static_cast<int>(i)) {
                    route.score += scores[v];
                    out.owner[v] = static_cast<int>(k);
                }
            route.cost = -route.score;
        }
        out.score = best.score;
    }
    out.wall_time = elapsed();
    for (auto& route : out.routes) route.wall_time = out.wall_time;
    return out;
}

std::string check_fleet(const OperatingGraph& graph, const FleetRequest& request,
                        const std::vector<std::vector<int>>& routes) {
    request.validate(graph);
    if (routes.size() != request.vehicles.size())
        return std::to_string(routes.size()) + " routes for " + std::to_string(request.vehicles.size()) + " vehicles";
    for (std::size_t k = 0; k < routes.size(); ++k) {
        if (routes[k].empty()) continue;  // the vehicle stays unused
        const std::string why = check_route(graph, request.vehicles[k], routes[k]);
        if (!why.empty()) return "vehicle " + std::to_string(k) + ": " + why;
    }
    return "";
}

double fleet_score(const OperatingGraph& graph, const FleetRequest& request, const std::vector<std::vector<int>>& routes) {
    std::vector<char> counted(static_cast<std::size_t>(graph.n_nodes()), 0);
    auto skip = [&](int v) { counted[static_cast<std::size_t>(v)] = 1; };
    for (int c : request.collected) skip(c);
    for (const auto& v : request.vehicles)
        for (int c : v.collected) skip(c);
    double score = 0.0;
    for (const auto& route : routes)
        for (int v : route) {
            if (v < 0 || v >= graph.n_nodes()) detail::fail_argument("routes", v, "unknown node");
            if (!counted[static_cast<std::size_t>(v)]) {
                counted[static_cast<std::size_t>(v)] = 1;
                score += graph.scores()(v);
            }
        }
    return score;
}

}  // namespace auvplan
