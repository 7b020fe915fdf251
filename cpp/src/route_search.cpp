#include "route_search.hpp"

#include "auvplan/detail/random.hpp"

#include <algorithm>
#include <functional>
#include <numeric>
#include <cmath>
#include <limits>
#include <queue>
#include <utility>

namespace auvplan::detail {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
/// Budget round-off: sums of edge times may exceed an exactly fitting budget by a few ulps.
constexpr double kSlack = 1e-12;
/// Up to this many reachable nodes the local search tries every node at every position; above
/// it, each node only next to its kNear nearest by time (a full scan costs O(nodes x stops) per
/// move).
constexpr std::size_t kFullScan = 120;
constexpr std::size_t kNear = 16;
/// Relocation tries a run next to the kRelocationNear nearest of its ends: half the gaps of
/// kNear, 16 % less time, and as many OPLib instances (up to 400 nodes, seeds 0-4) at or above
/// EA4OP's score; the time went to more chains.
constexpr std::size_t kRelocationNear = 8;
/// Routes of this many stops insert a batch of nodes (one per gap) at a time.
constexpr std::size_t kBatchStops = 256;
/// Routes of this many stops take a pass's 2-opt reversals at once.
constexpr std::size_t kBatchReversals = 4096;
/// Insertion tries every node at every gap up to this many (node, gap) pairs.
constexpr std::size_t kEveryGap = 1 << 13;
/// Legs searched for on their own (neither near nor an edge) kept per context, at most.
constexpr std::size_t kSearchedLegs = 1 << 16;
/// The iterated local search stops after this many kicks without a better route.
constexpr int kPatience = 120;
/// The share of kicks that remove a long run of stops, on routes of kRegionKickStops to
/// kRegionKickScale stops; on longer routes the share falls as 1 / stops, so that their cost
/// (each refills 20-60 % of the route) stays that of a route of kRegionKickScale stops.
constexpr double kRegionKicks = 0.03;
constexpr std::size_t kRegionKickStops = 8;
constexpr std::size_t kRegionKickScale = 200;
/// The share of the other kicks that also jump: a node off the route, drawn at random, goes in
/// at its cheapest gap, and the refill grows the route around it. Insertion offers a node only
/// next to the stops it is near on large graphs, so without a jump a route never reaches a
/// cluster it has no stop near (pr226: the score of a route depended on the seed by 10 %).
constexpr double kJumps = 0.1;

}  // namespace

RouteContext::RouteContext(const OperatingGraph& graph, const RouteRequest& request, RouteObjective objective)
    : n_(graph.n_nodes()),
      start_(request.start),
      target_(request.target),
      budget_(request.budget),
      objective_(objective),
      score_(graph.scores().data(), graph.scores().data() + graph.n_nodes()),
      n_edges_(graph.n_edges()) {
    for (int c : request.collected) score_[static_cast<std::size_t>(c)] = 0.0;
    own_score_ = score_;
    std::vector<char> removed(static_cast<std::size_t>(n_edges_), 0);
    for (int e : request.removed_edges) removed[static_cast<std::size_t>(e)] = 1;
    auto out = std::make_shared<Adjacency>(static_cast<std::size_t>(n_));
    auto in = std::make_shared<Adjacency>(static_cast<std::size_t>(n_));
    const Eigen::MatrixX2i& edges = graph.edges();
    for (int k = 0; k < n_edges_; ++k) {
        if (removed[static_cast<std::size_t>(k)]) continue;
        const int a = edges(k, 0), b = edges(k, 1);
        const double ab = request.edge_times(k, 0), ba = request.edge_times(k, 1);
        if (std::isfinite(ab)) {
            (*out)[static_cast<std::size_t>(a)].push_back({b, k, ab});
            (*in)[static_cast<std::size_t>(b)].push_back({a, k, ab});
        }
        if (std::isfinite(ba)) {
            (*out)[static_cast<std::size_t>(b)].push_back({a, k, ba});
            (*in)[static_cast<std::size_t>(a)].push_back({b, k, ba});
        }
    }
    out_ = std::move(out);
    in_ = std::move(in);
    Row row;
    dijkstra(start_, false, row);
    from_start_ = row.time;
    dijkstra(target_, true, row);
    to_target_ = row.time;
    position_.assign(static_cast<std::size_t>(n_), -1);
    double smallest = kInf;
    for (int v = 0; v < n_; ++v) {
        const auto sv = static_cast<std::size_t>(v);
        if (from_start_[sv] + to_target_[sv] <= budget_ * (1 + kSlack)) {
            position_[sv] = static_cast<int>(reachable_.size());
            reachable_.push_back(v);
            reachable_score_ += score_[sv];
        }
        if (score_[sv] > 0.0) smallest = std::min(smallest, score_[sv]);
    }
    // Ties (equal scores or equal time fits) are broken by a term too small to outweigh any
    // difference in the primary objective.
    tie_weight_ = 1e-6 * (std::isfinite(smallest) ? smallest : 1.0);
    full_scan_ = reachable_.size() <= kFullScan;
    // Small graphs: every leg is near (exact fastest paths between all nodes).
    legs_ = std::make_shared<const LegTimes>(*out_, reachable_, position_, full_scan_ ? reachable_.size() : kNear);
    table_ = legs_->by_node();
    node_marks_.assign(static_cast<std::size_t>(n_), 0);
    scratch_marks_.assign(static_cast<std::size_t>(n_), 0);
    taken_marks_.assign(static_cast<std::size_t>(n_), 0);
    edge_marks_.assign(static_cast<std::size_t>(n_edges_), 0);
    best_detour_.assign(static_cast<std::size_t>(n_), kInf);
    best_position_.assign(static_cast<std::size_t>(n_), 0);
    stop_index_.assign(static_cast<std::size_t>(n_), -1);
    active_marks_.assign(static_cast<std::size_t>(n_), 0);
    close_time_.assign(static_cast<std::size_t>(n_), kInf);
    close_previous_.assign(static_cast<std::size_t>(n_), -1);
    close_via_.assign(static_cast<std::size_t>(n_), -1);
}

void RouteContext::dijkstra(int source, bool backwards, Row& row) const {
    const auto& adjacency = backwards ? *in_ : *out_;
    row.time.assign(static_cast<std::size_t>(n_), kInf);
    row.previous.assign(static_cast<std::size_t>(n_), -1);
    row.edge.assign(static_cast<std::size_t>(n_), -1);
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
    row.time[static_cast<std::size_t>(source)] = 0.0;
    queue.push({0.0, source});
    while (!queue.empty()) {
        const auto [t, u] = queue.top();
        queue.pop();
        if (t > row.time[static_cast<std::size_t>(u)]) continue;
        for (const Arc& a : adjacency[static_cast<std::size_t>(u)]) {
            const double ta = t + a.time;
            if (ta < row.time[static_cast<std::size_t>(a.to)]) {
                row.time[static_cast<std::size_t>(a.to)] = ta;
                row.previous[static_cast<std::size_t>(a.to)] = u;
                row.edge[static_cast<std::size_t>(a.to)] = a.edge;
                queue.push({ta, a.to});
            }
        }
    }
}

const RouteContext::SearchedLeg& RouteContext::searched_leg(int a, int b) const {
    const std::uint64_t key = (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
    if (const auto it = searched_.find(key); it != searched_.end()) return it->second;
    if (searched_.size() >= kSearchedLegs) searched_.clear();
    // Dijkstra from a over the reachable nodes (no route passes through another) until b.
    std::unordered_map<int, std::pair<double, std::pair<int, int>>> seen;  // node -> time, (previous, edge)
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
    seen[a] = {0.0, {-1, -1}};
    queue.push({0.0, a});
    SearchedLeg leg{kInf, {}, {}};
    while (!queue.empty()) {
        const auto [t, u] = queue.top();
        queue.pop();
        if (t > seen[u].first) continue;
        if (u == b) {
            leg.time = t;
            for (int v = b; v != a; v = seen[v].second.first) {
                leg.nodes.push_back(v);
                leg.edges.push_back(seen[v].second.second);
            }
            std::reverse(leg.nodes.begin(), leg.nodes.end());
            std::reverse(leg.edges.begin(), leg.edges.end());
            break;
        }
        for (const Arc& arc : (*out_)[static_cast<std::size_t>(u)]) {
            if (position_[static_cast<std::size_t>(arc.to)] < 0) continue;
            const double ta = t + arc.time;
            const auto it = seen.find(arc.to);
            if (it != seen.end() && !(ta < it->second.first)) continue;
            seen[arc.to] = {ta, {u, arc.edge}};
            queue.push({ta, arc.to});
        }
    }
    return searched_.emplace(key, std::move(leg)).first->second;
}

bool RouteContext::leg_path(int a, int b, std::vector<int>& nodes, std::vector<int>& edges) const {
    if (legs_->path(a, b, nodes, edges)) return true;
    const SearchedLeg& leg = searched_leg(a, b);
    if (!std::isfinite(leg.time)) return false;
    nodes.insert(nodes.end(), leg.nodes.begin(), leg.nodes.end());
    edges.insert(edges.end(), leg.edges.begin(), leg.edges.end());
    return true;
}

bool RouteContext::expired() const {
    if (expired_) return true;
    if (deadline_ == std::chrono::steady_clock::time_point::max()) return false;
    expired_ = std::chrono::steady_clock::now() >= deadline_;  // latched: every later question says so too
    return expired_;
}

int RouteContext::next_mark(std::vector<int>& marks, int& value) {
    if (++value == std::numeric_limits<int>::max()) {
        std::fill(marks.begin(), marks.end(), 0);
        value = 1;
    }
    return value;
}

double RouteContext::walk_score(const std::vector<int>& nodes) const {
    const int mark = next_mark(node_marks_, node_mark_);
    double s = 0.0;
    for (int v : nodes) {
        int& m = node_marks_[static_cast<std::size_t>(v)];
        if (m != mark) {
            m = mark;
            s += score_[static_cast<std::size_t>(v)];
        }
    }
    return s;
}

bool RouteContext::collects_all(const Walk& walk) const {
    return objective_ != RouteObjective::TimeFit && walk.score >= reachable_score_;
}

bool RouteContext::better(const Walk& a, const Walk& b) const { return cost(a) < cost(b); }

double RouteContext::cost(const Walk& w) const {
    if (objective_ == RouteObjective::Score) return -w.score + tie_weight_ * w.time / budget_;
    if (objective_ == RouteObjective::ScoreFill) return -w.score - tie_weight_ * w.time / budget_;
    return (budget_ - w.time) / budget_ - 1e-9 * w.score / (1.0 + w.score);
}

bool RouteContext::close(Walk& walk, std::vector<int>& edges, std::vector<char>& used) const {
    // Fastest path on unused edges from the walk's end to the target: A* guided by the fastest
    // time to the target on all edges (never more than on the unused ones), which stops as soon
    // as the target cannot be reached within the budget. A decode backs up a step at a time
    // until its walk closes, and a full search per step made long survey lines quadratic.
    const int from = walk.nodes.back();
    if (from == target_) return true;
    const double limit = budget_ * (1 + kSlack);
    for (int v : close_touched_) close_time_[static_cast<std::size_t>(v)] = kInf;
    close_touched_.clear();
    using Item = std::pair<double, int>;  // (time so far + fastest time left, node)
    std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
    close_time_[static_cast<std::size_t>(from)] = 0.0;
    close_touched_.push_back(from);
    queue.push({to_target_[static_cast<std::size_t>(from)], from});
    bool reached = false;
    while (!queue.empty()) {
        const auto [f, u] = queue.top();
        queue.pop();
        const double t = close_time_[static_cast<std::size_t>(u)];
        if (f > t + to_target_[static_cast<std::size_t>(u)]) continue;  // a stale entry
        if (!(walk.time + f <= limit)) break;  // nothing left fits
        if (u == target_) {
            reached = true;
            break;
        }
        for (const Arc& a : (*out_)[static_cast<std::size_t>(u)]) {
            if (used[static_cast<std::size_t>(a.edge)]) continue;
            const auto sv = static_cast<std::size_t>(a.to);
            const double ta = t + a.time;
            if (!(ta < close_time_[sv]) || !std::isfinite(to_target_[sv])) continue;
            if (close_time_[sv] == kInf) close_touched_.push_back(a.to);
            close_time_[sv] = ta;
            close_previous_[sv] = u;
            close_via_[sv] = a.edge;
            queue.push({ta + to_target_[sv], a.to});
        }
    }
    if (!reached) return false;
    std::vector<int> tail;
    for (int v = target_; v != from; v = close_previous_[static_cast<std::size_t>(v)]) tail.push_back(v);
    std::reverse(tail.begin(), tail.end());
    for (int v : tail) {
        const int e = close_via_[static_cast<std::size_t>(v)];
        used[static_cast<std::size_t>(e)] = 1;
        edges.push_back(e);
        walk.nodes.push_back(v);
    }
    walk.time += close_time_[static_cast<std::size_t>(target_)];
    return true;
}

Walk RouteContext::fastest_walk() const {
    Walk w;
    w.nodes.push_back(start_);
    std::vector<int> edges;
    std::vector<char> used(static_cast<std::size_t>(n_edges_), 0);
    close(w, edges, used);  // fits: the request is feasible
    w.score = walk_score(w.nodes);
    return w;
}

Walk RouteContext::walk_through(int via) const {
    Walk w;
    if (expand({start_, via, target_}, w) && w.time <= budget_ * (1 + kSlack)) return w;
    for (int u : near(via))  // a round trip cannot go and come back on one edge
        if (expand({start_, via, u, target_}, w) && w.time <= budget_ * (1 + kSlack)) return w;
    return fastest_walk();
}

Walk RouteContext::decode(const Eigen::VectorXd& priority) const {
    Walk w;
    w.nodes.push_back(start_);
    std::vector<char> used(static_cast<std::size_t>(n_edges_), 0);
    std::vector<int> edges;               // the edge of each step
    std::vector<double> step_times;       // and its time
    int cur = start_;
    const double limit = budget_ * (1 + kSlack);
    std::vector<char> seen(static_cast<std::size_t>(n_), 0);
    seen[static_cast<std::size_t>(start_)] = 1;
    for (;;) {
        // A step's value is its head's priority per second of travel, a hundredth of that when
        // the head has nothing (left) to collect, so that a priority vector orders the visits
        // and the walk does not wander.
        int best = -1;
        double best_value = -kInf;
        const Arc* best_arc = nullptr;
        for (const Arc& a : (*out_)[static_cast<std::size_t>(cur)]) {
            if (used[static_cast<std::size_t>(a.edge)]) continue;
            const int p = position_[static_cast<std::size_t>(a.to)];
            if (p < 0 || w.time + a.time + to_target_[static_cast<std::size_t>(a.to)] > limit) continue;
            // The target is passed through like any node; the walk ends there only when no step is left.
            const bool fresh = !seen[static_cast<std::size_t>(a.to)] && score_[static_cast<std::size_t>(a.to)] > 0.0 &&
                               a.to != target_;
            const double value = (fresh ? 1.0 : 0.01) * (0.1 + priority(p)) / std::max(a.time, 1e-12 * budget_);
            if (value > best_value) {
                best_value = value;
                best = a.to;
                best_arc = &a;
            }
        }
        if (best < 0) break;
        used[static_cast<std::size_t>(best_arc->edge)] = 1;
        edges.push_back(best_arc->edge);
        step_times.push_back(best_arc->time);
        w.time += best_arc->time;
        w.nodes.push_back(best);
        seen[static_cast<std::size_t>(best)] = 1;
        cur = best;
    }
    // A dead end away from the target: close it, backing up a step at a time if need be. From
    // the start with no edge used the fastest path fits, since the request is feasible.
    while (!close(w, edges, used)) {
        used[static_cast<std::size_t>(edges.back())] = 0;
        edges.pop_back();
        w.time -= step_times.back();
        step_times.pop_back();
        w.nodes.pop_back();
        if (w.nodes.size() == 1) w.time = 0.0;  // no drift from the subtractions
    }
    w.score = walk_score(w.nodes);
    return w;
}

std::vector<int> RouteContext::stops_of(const Walk& walk) const {
    const int mark = next_mark(node_marks_, node_mark_);
    std::vector<int> stops{start_};
    node_marks_[static_cast<std::size_t>(start_)] = mark;
    node_marks_[static_cast<std::size_t>(target_)] = mark;
    for (int v : walk.nodes) {
        int& m = node_marks_[static_cast<std::size_t>(v)];
        if (m != mark) {
            m = mark;
            stops.push_back(v);
        }
    }
    stops.push_back(target_);
    return stops;
}

bool RouteContext::expand(const std::vector<int>& stops, Walk& out) const {
    const int mark = next_mark(edge_marks_, edge_mark_);
    out.nodes.assign(1, stops.front());
    out.time = 0.0;
    std::vector<int> edges;
    for (std::size_t k = 0; k + 1 < stops.size(); ++k) {
        const int a = stops[k], b = stops[k + 1];
        if (a == b) continue;
        edges.clear();
        if (!leg_path(a, b, out.nodes, edges)) return false;
        for (int e : edges) {
            int& m = edge_marks_[static_cast<std::size_t>(e)];
            if (m == mark) return false;  // an edge twice
            m = mark;
        }
        out.time += leg(a, b);
    }
    out.score = walk_score(out.nodes);
    return true;
}

void RouteContext::lengthen(Walk& walk, int expansions) const {
    if (walk.nodes.size() < 2) return;
    const double limit = budget_ * (1 + kSlack);
    std::vector<char> used(static_cast<std::size_t>(n_edges_), 0);
    // The edge of each step (the cheapest arc a -> b when the graph has parallel edges).
    auto step_arc = [&](int a, int b) -> const Arc* {
        const Arc* best = nullptr;
        for (const Arc& arc : (*out_)[static_cast<std::size_t>(a)])
            if (arc.to == b && !used[static_cast<std::size_t>(arc.edge)] && (!best || arc.time < best->time)) best = &arc;
        return best;
    };
    std::vector<int> step_edges;
    std::vector<double> step_times;
    for (std::size_t k = 0; k + 1 < walk.nodes.size(); ++k) {
        const Arc* arc = step_arc(walk.nodes[k], walk.nodes[k + 1]);
        if (!arc) return;  // not a walk on this request's edges: leave it alone
        used[static_cast<std::size_t>(arc->edge)] = 1;
        step_edges.push_back(arc->edge);
        step_times.push_back(arc->time);
    }
    std::vector<int> path, best_path;
    std::unordered_map<int, Row> to_node;  // fastest times to a node on all usable edges
    auto reverse = [&](int b) -> const Row& {
        auto it = to_node.find(b);
        if (it == to_node.end()) {
            it = to_node.emplace(b, Row{}).first;
            dijkstra(b, true, it->second);
        }
        return it->second;
    };
    for (;;) {
        if (expired()) return;
        const double slack = limit - walk.time;
        if (!(slack > 0.0)) return;
        double best_gain = 0.0;
        std::size_t best_step = 0;
        for (std::size_t k = 0; k + 1 < walk.nodes.size() && best_gain < slack; ++k) {
            const int a = walk.nodes[k], b = walk.nodes[k + 1];
            const auto e = static_cast<std::size_t>(step_edges[k]);
            const double step_time = step_times[k];
            const double most = step_time + slack;
            const Row& to_b = reverse(b);  // fastest times to b on all usable edges: a lower bound
            used[e] = 0;                   // the step itself may end a loop through a
            int budget = expansions;
            // Depth-first over unused edges, pruned by the fastest remaining time to b.
            std::function<void(int, double)> search = [&](int u, double t) {
                if (--budget < 0 || best_gain >= slack) return;
                for (const Arc& arc : (*out_)[static_cast<std::size_t>(u)]) {
                    if (used[static_cast<std::size_t>(arc.edge)]) continue;
                    const double next = t + arc.time;
                    if (next + to_b.time[static_cast<std::size_t>(arc.to)] > most) continue;
                    used[static_cast<std::size_t>(arc.edge)] = 1;
                    path.push_back(arc.to);
                    if (arc.to == b && next - step_time > best_gain) {
                        best_gain = next - step_time;
                        best_step = k;
                        best_path = path;
                    }
                    search(arc.to, next);
                    path.pop_back();
                    used[static_cast<std::size_t>(arc.edge)] = 0;
                    if (best_gain >= slack) return;
                }
            };
            path.clear();
            search(a, 0.0);
            used[e] = 1;
        }
        if (!(best_gain > 0.0)) return;
        // Splice the longer path in place of the step and mark its edges.
        used[static_cast<std::size_t>(step_edges[best_step])] = 0;
        const auto at = static_cast<std::ptrdiff_t>(best_step);
        std::vector<int> nodes(walk.nodes.begin(), walk.nodes.begin() + at + 1);
        std::vector<int> edges(step_edges.begin(), step_edges.begin() + at);
        std::vector<double> times(step_times.begin(), step_times.begin() + at);
        for (int v : best_path) {
            const Arc* arc = step_arc(nodes.back(), v);
            used[static_cast<std::size_t>(arc->edge)] = 1;
            edges.push_back(arc->edge);
            times.push_back(arc->time);
            nodes.push_back(v);
        }
        nodes.insert(nodes.end(), walk.nodes.begin() + at + 2, walk.nodes.end());
        edges.insert(edges.end(), step_edges.begin() + at + 1, step_edges.end());
        times.insert(times.end(), step_times.begin() + at + 1, step_times.end());
        walk.nodes = std::move(nodes);
        step_edges = std::move(edges);
        step_times = std::move(times);
        walk.time += best_gain;
        walk.score = walk_score(walk.nodes);
    }
}

void RouteContext::improve(Walk& walk, int rounds, double detour_exponent, const std::vector<int>& tabu,
                           const std::vector<int>* focus) const {
    std::vector<int> stops = stops_of(walk);
    Walk cur;
    const double limit = budget_ * (1 + kSlack);
    if (!expand(stops, cur) || cur.time > limit || better(walk, cur)) return;
    Walk trial;
    // Where each stop is in `stops` (interior stops and the ends; -1 elsewhere).
    auto index_stops = [&] {
        for (std::size_t p = 0; p < stops.size(); ++p) stop_index_[static_cast<std::size_t>(stops[p])] = static_cast<int>(p);
    };
    auto forget_stops = [&] {
        for (int v : stops) stop_index_[static_cast<std::size_t>(v)] = -1;
    };
    index_stops();
    // "Don't look" marks: a move is tried only next to an active node.
    const bool everywhere = focus == nullptr;
    const int act = next_mark(active_marks_, active_mark_);
    if (!everywhere)
        for (int v : *focus) active_marks_[static_cast<std::size_t>(v)] = act;
    auto active = [&](std::initializer_list<int> nodes) {
        if (everywhere) return true;
        for (int v : nodes)
            if (active_marks_[static_cast<std::size_t>(v)] == act) return true;
        return false;
    };
    // The operators are deterministic in the route (stops, cur) and, but for insertion, in the
    // don't-look marks, which change only with the moves kept: one that found nothing finds
    // nothing again until those change, and is not run again (each round ran every operator
    // once more after the last change). A change takes a fresh id.
    std::uint64_t ids = 0, route_id = 0, marks_id = 0;
    auto changed = [&] { route_id = marks_id = ++ids; };
    auto try_stops = [&](const std::vector<int>& candidate) {
        if (expand(candidate, trial) && trial.time <= limit && better(trial, cur)) {
            changed();
            std::swap(cur, trial);
            if (!everywhere)  // the ends of every new step become active
                for (std::size_t p = 0; p + 1 < candidate.size(); ++p) {
                    const int a = candidate[p], b = candidate[p + 1];
                    const int q = stop_index_[static_cast<std::size_t>(a)];
                    const bool kept = q >= 0 && ((static_cast<std::size_t>(q) + 1 < stops.size() && stops[static_cast<std::size_t>(q) + 1] == b) ||
                                                 (q > 0 && stops[static_cast<std::size_t>(q) - 1] == b));
                    if (!kept) active_marks_[static_cast<std::size_t>(a)] = active_marks_[static_cast<std::size_t>(b)] = act;
                }
            forget_stops();
            stops = candidate;
            index_stops();
            return true;
        }
        return false;
    };
    const bool by_score = objective_ != RouteObjective::TimeFit;
    const bool fill = objective_ == RouteObjective::ScoreFill;  // equal-score moves that lengthen the route help
    const double tiny = 1e-12 * budget_;

    // Insertion: the unvisited node whose cheapest detour fits and is the best value (score per
    // second; for time_fit the longest detour that fits), until none fits. Small graphs try every
    // node at every position; large ones a node only next to the stops it is near. The detours
    // are kept between insertions: one changes only the detours at its own position.
    bool first_insertion = true, kept_out = false;  // kept_out: the last pass left the tabu nodes out
    std::vector<int> touched;
    auto insertion = [&] {
        bool any = false;
        const bool keep_out = first_insertion;  // the tabu nodes wait for the second pass
        first_insertion = false;
        kept_out = keep_out && !tabu.empty();
        const int mark = next_mark(taken_marks_, taken_mark_);  // walk_score uses node_marks_
        auto mark_walk = [&] {
            for (int v : cur.nodes) taken_marks_[static_cast<std::size_t>(v)] = mark;
        };
        mark_walk();
        if (keep_out)
            for (int v : tabu) taken_marks_[static_cast<std::size_t>(v)] = mark;
        auto wanted = [&](int v) {
            return taken_marks_[static_cast<std::size_t>(v)] != mark && (!by_score || score_[static_cast<std::size_t>(v)] > 0.0);
        };
        // Every node at every gap while that is cheap (small graphs, short routes): near lists
        // alone never offer a node far from the route (another cluster).
        const bool every = full_scan_ || (legs_->dense() && stops.size() * reachable_.size() <= kEveryGap);
        int seen = next_mark(scratch_marks_, scratch_mark_);
        touched.clear();
        // ab: leg(stops[p], stops[p + 1]), read once per gap by the scans.
        auto offer_at = [&](int v, std::size_t p, double ab) {
            const double d = leg(stops[p], v) + leg(v, stops[p + 1]) - ab;
            const auto sv = static_cast<std::size_t>(v);
            if (scratch_marks_[sv] != seen) {
                scratch_marks_[sv] = seen;
                touched.push_back(v);
                best_detour_[sv] = kInf;
            }
            if (d < best_detour_[sv] || (d == best_detour_[sv] && p < best_position_[sv])) {
                best_detour_[sv] = d;
                best_position_[sv] = p;
            }
        };
        auto offer = [&](int v, std::size_t p) { offer_at(v, p, leg(stops[p], stops[p + 1])); };
        auto scan = [&](std::size_t p) {  // the gap between stops p and p + 1
            if (p + 1 >= stops.size() || (stops[p] == stops[p + 1] && stops.size() > 2)) return;
            const int a = stops[p], b = stops[p + 1];
            const double ab = leg(a, b);
            // A detour is at least leg(a, v) - leg(a, b): nodes past the slack cannot fit (and
            // the slack only shrinks while this insertion runs). near(a) is by leg(a, v), and
            // on small graphs it holds every node a reaches.
            const double reach = limit - cur.time + ab;
            if (every && !full_scan_) {
                for (int v : reachable_)
                    if (wanted(v)) offer_at(v, p, ab);
                return;
            }
            for (int v : near(a)) {
                if (leg(a, v) > reach) break;
                if (wanted(v)) offer_at(v, p, ab);
            }
            if (full_scan_) return;
            for (int v : near(b))
                if (wanted(v) && leg(a, v) <= reach) offer_at(v, p, ab);
        };
        // A node's cheapest gap again, after the one it had was used by another node.
        auto rescan = [&](int v) {
            best_detour_[static_cast<std::size_t>(v)] = kInf;
            if (every) {
                for (std::size_t p = 0; p + 1 < stops.size(); ++p)
                    if (!(stops[p] == stops[p + 1] && stops.size() > 2)) offer(v, p);
                return;
            }
            for (int c : near(v)) {
                const int q = stop_index_[static_cast<std::size_t>(c)];
                if (q < 0) continue;
                if (q + 1 < static_cast<int>(stops.size())) offer(v, static_cast<std::size_t>(q));
                if (q > 0) offer(v, static_cast<std::size_t>(q) - 1);
            }
        };
        for (std::size_t p = 0; p + 1 < stops.size(); ++p) scan(p);
        // Long routes: the best node of each gap at once, best first while they fit (a gap's
        // detour does not depend on the others), checked as one walk; the gaps then afresh. One
        // at a time, each insertion re-checked the whole walk: quadratic on long survey lines.
        auto insert_batch = [&] {
            std::vector<std::pair<double, int>> order;
            for (int v : touched) {
                const auto sv = static_cast<std::size_t>(v);
                if (!wanted(v) || !(cur.time + best_detour_[sv] <= limit)) continue;
                order.push_back({by_score ? score_[sv] / std::pow(std::max(best_detour_[sv], tiny), detour_exponent)
                                          : best_detour_[sv], -v});
            }
            std::sort(order.begin(), order.end(), std::greater<>());
            std::vector<char> gap_used(stops.size(), 0);
            std::vector<std::pair<std::size_t, int>> batch;  // (gap, node)
            double time = cur.time;
            for (const auto& [rank, minus_v] : order) {
                const auto sv = static_cast<std::size_t>(-minus_v);
                const std::size_t gap = best_position_[sv];
                if (gap_used[gap] || !(time + best_detour_[sv] <= limit)) continue;
                gap_used[gap] = 1;
                time += best_detour_[sv];
                batch.push_back({gap, -minus_v});
            }
            if (batch.size() < 2) return false;
            std::sort(batch.begin(), batch.end(), std::greater<>());  // from the back: positions hold
            std::vector<int> candidate = stops;
            for (const auto& [gap, v] : batch) candidate.insert(candidate.begin() + static_cast<std::ptrdiff_t>(gap) + 1, v);
            if (!try_stops(candidate)) return false;
            mark_walk();
            seen = next_mark(scratch_marks_, scratch_mark_);
            touched.clear();
            for (std::size_t p = 0; p + 1 < stops.size(); ++p) scan(p);
            return true;
        };
        for (;;) {
            if (expired()) return any;
            int pick = -1;
            double pick_rank = -kInf;
            for (int v : touched) {
                const auto sv = static_cast<std::size_t>(v);
                if (!wanted(v) || !(cur.time + best_detour_[sv] <= limit)) continue;
                const double rank = by_score ? score_[sv] / std::pow(std::max(best_detour_[sv], tiny), detour_exponent)
                                             : best_detour_[sv];
                if (rank > pick_rank || (rank == pick_rank && v < pick)) {
                    pick_rank = rank;
                    pick = v;
                }
            }
            if (pick < 0) return any;
            if (stops.size() >= kBatchStops && insert_batch()) {
                any = true;
                continue;
            }
            const std::size_t at = best_position_[static_cast<std::size_t>(pick)];
            std::vector<int> candidate = stops;
            candidate.insert(candidate.begin() + static_cast<std::ptrdiff_t>(at) + 1, pick);
            if (!try_stops(candidate)) {
                // An empty round trip: out and back on one edge is not a route (an edge twice);
                // the nearest second node that fits closes a loop.
                if (stops.size() == 2 && stops[0] == stops[1]) {
                    const int home = stops[0];
                    int second = -1;
                    double best_time = kInf;
                    for (int u : near(pick)) {
                        const double t = leg(home, pick) + leg(pick, u) + leg(u, home);
                        if (u != home && wanted(u) && t <= limit && t < best_time) best_time = t, second = u;
                    }
                    if (second >= 0 && try_stops({home, pick, second, home})) return true;
                }
                taken_marks_[static_cast<std::size_t>(pick)] = mark;  // not here: not in this pass
                continue;
            }
            any = true;
            mark_walk();
            // Gaps after `at` moved one on; the gap at `at` is now two, offered afresh.
            std::vector<int> lost;
            for (int v : touched) {
                std::size_t& q = best_position_[static_cast<std::size_t>(v)];
                if (q > at) ++q;
                else if (q == at && wanted(v)) lost.push_back(v);
            }
            for (int v : lost) rescan(v);
            scan(at);
            scan(at + 1);
        }
    };

    // 2-opt on the stops: reverse stops i..j when it saves time (directed times: the reversed
    // legs are priced in their new direction). Small graphs try every pair; large ones the
    // pairs where a new leg joins near nodes.
    auto two_opt = [&] {
        bool any = false;
        const std::size_t k = stops.size();
        if (k < 4) return false;
        std::vector<double> fwd(k - 1), bwd(k - 1), fwd_sum(k, 0.0), bwd_sum(k, 0.0);
        auto prices = [&] {
            for (std::size_t p = 0; p + 1 < k; ++p) {
                fwd[p] = leg(stops[p], stops[p + 1]);
                bwd[p] = leg(stops[p + 1], stops[p]);
                fwd_sum[p + 1] = fwd_sum[p] + fwd[p];
                bwd_sum[p + 1] = bwd_sum[p] + bwd[p];
            }
        };
        // Very long routes (survey lines) take every saving reversal of a pass at once (disjoint
        // ones: their savings add up), checked as one walk: one at a time, each kept reversal
        // re-checked the whole walk, quadratic in the route's length. Shorter routes search better
        // one at a time (taken together, a 1 094-stop OPLib route lost 16 % of its score).
        const bool batch = k >= kBatchReversals;
        std::vector<std::pair<std::size_t, std::size_t>> reversals;
        std::size_t free_from = 0;  // the first i whose legs no reversal taken changes
        // Reverses stops i..j (1 <= i < j <= k - 2) when that saves time.
        auto attempt = [&](std::size_t i, std::size_t j) {
            if (i < free_from) return false;
            const double before = fwd[i - 1] + fwd[j] + (fwd_sum[j] - fwd_sum[i]);
            const double after = leg(stops[i - 1], stops[j]) + leg(stops[i], stops[j + 1]) + (bwd_sum[j] - bwd_sum[i]);
            if (!(after < before - tiny)) return false;
            if (batch) {
                reversals.push_back({i, j});
                free_from = j + 2;
                return false;
            }
            std::vector<int> candidate = stops;
            std::reverse(candidate.begin() + static_cast<std::ptrdiff_t>(i), candidate.begin() + static_cast<std::ptrdiff_t>(j) + 1);
            if (!try_stops(candidate)) return false;
            prices();  // same length: the scan goes on from here
            return true;
        };
        prices();
        for (std::size_t i = 1; i + 2 < k; ++i) {
            if (expired()) break;
            if (!active({stops[i - 1], stops[i]})) continue;
            if (full_scan_) {
                for (std::size_t j = i + 1; j + 1 < k; ++j) any = attempt(i, j) || any;
                continue;
            }
            // New leg stops[i - 1] -> stops[j] with stops[j] near stops[i - 1], and new leg
            // stops[i] -> stops[j + 1] with stops[i] near... seen from stops[j + 1]'s side.
            for (int c : near(stops[i - 1])) {
                const int j = stop_index_[static_cast<std::size_t>(c)];
                if (j > static_cast<int>(i) && j + 1 < static_cast<int>(k)) any = attempt(i, static_cast<std::size_t>(j)) || any;
            }
            for (int c : near(stops[i])) {
                const int j1 = stop_index_[static_cast<std::size_t>(c)];  // stops[j + 1]
                if (j1 > static_cast<int>(i) + 1 && j1 < static_cast<int>(k)) any = attempt(i, static_cast<std::size_t>(j1 - 1)) || any;
            }
        }
        if (reversals.empty()) return any;
        auto reverse = [](std::vector<int>& v, std::pair<std::size_t, std::size_t> r) {
            std::reverse(v.begin() + static_cast<std::ptrdiff_t>(r.first), v.begin() + static_cast<std::ptrdiff_t>(r.second) + 1);
        };
        std::vector<int> candidate = stops;
        for (const auto& r : reversals) reverse(candidate, r);
        if (try_stops(candidate)) return true;
        for (const auto& r : reversals) {  // together they use an edge twice: one at a time
            candidate = stops;
            reverse(candidate, r);
            any = try_stops(candidate) || any;
        }
        return any;
    };

    // Exchange: replace an interior stop by an unvisited node in its place when that is better.
    auto exchange = [&] {
        bool any = false;
        const int mark = next_mark(taken_marks_, taken_mark_);  // walk_score uses node_marks_
        for (int v : cur.nodes) taken_marks_[static_cast<std::size_t>(v)] = mark;
        for (std::size_t p = 1; p + 1 < stops.size(); ++p) {
            if (expired()) break;
            const int a = stops[p - 1], u = stops[p], b = stops[p + 1];
            if (!active({a, u, b})) continue;
            const double here = leg(a, u) + leg(u, b);
            int best = -1;
            double best_key = 0.0;
            const std::vector<int>& pool = full_scan_ ? reachable_ : near(u);
            for (int v : pool) {
                if (taken_marks_[static_cast<std::size_t>(v)] == mark) continue;
                const double t = cur.time - here + leg(a, v) + leg(v, b);
                if (!(t <= limit)) continue;
                const double gain = by_score ? score_[static_cast<std::size_t>(v)] - score_[static_cast<std::size_t>(u)] : 0.0;
                const double key = by_score ? (gain > 0.0 ? gain : (gain == 0.0 && (fill ? t > cur.time : t < cur.time) ? 1e-9 : 0.0))
                                            : t - cur.time;
                if (key > best_key) { best_key = key; best = v; }
            }
            if (best >= 0) {
                std::vector<int> candidate = stops;
                candidate[p] = best;
                if (try_stops(candidate)) {
                    any = true;
                    for (int v : cur.nodes) taken_marks_[static_cast<std::size_t>(v)] = mark;
                }
            }
        }
        return any;
    };

    // Relocation (or-opt): move a run of one to three stops, either way round, to the gap where it
    // costs least, when that saves time. Small graphs try every gap; large ones the gaps next to
    // the near nodes of the run's ends.
    auto relocate = [&] {
        bool any = false;
        // Runs of two and three only where legs are one read (their sums cost the most).
        const std::size_t longest = legs_->dense() ? 3 : 1;
        const double* table = table_;
        const auto n = static_cast<std::size_t>(n_);
        // Small graphs: every gap is tried, its leg read once per route (only then: on large ones
        // a run tries a few gaps, and pricing all of them cost more than it saved).
        std::vector<double> gap_leg;  // leg(stops[q], stops[q + 1])
        auto price_gaps = [&] {
            if (!full_scan_) return;
            gap_leg.resize(stops.size() - 1);
            for (std::size_t q = 0; q + 1 < stops.size(); ++q) gap_leg[q] = leg(stops[q], stops[q + 1]);
        };
        price_gaps();
        for (std::size_t length = 1; length <= longest; ++length)
            for (std::size_t p = 1; p + length < stops.size(); ++p) {
                if (expired()) return any;
                const std::size_t last = p + length - 1;  // the run is stops[p..last]
                const int first_stop = stops[p], last_stop = stops[last];
                if (!active({stops[p - 1], first_stop, last_stop, stops[last + 1]})) continue;
                double inside = 0.0, inside_back = 0.0;
                for (std::size_t q = p; q < last; ++q) {
                    inside += leg(stops[q], stops[q + 1]);
                    inside_back += leg(stops[q + 1], stops[q]);
                }
                const double saving = leg(stops[p - 1], first_stop) + inside + leg(last_stop, stops[last + 1]) -
                                      leg(stops[p - 1], stops[last + 1]);
                double best = saving - tiny;
                std::size_t at = 0;  // the gap after stops[at - 1], in the current stops
                bool backwards = false;
                if (full_scan_ && table != nullptr) {
                    // Every gap outside the run, the legs read from the table directly (a third of
                    // the local search's time on small graphs went here).
                    const double* into_first = table + first_stop;  // leg(a, first_stop) at a * n
                    const double* from_last = table + static_cast<std::size_t>(last_stop) * n;
                    const double* into_last = table + last_stop;
                    const double* from_first = table + static_cast<std::size_t>(first_stop) * n;
                    auto gaps = [&](std::size_t from, std::size_t to) {  // gaps from .. to - 1
                        for (std::size_t q = from; q < to; ++q) {
                            const auto a = static_cast<std::size_t>(stops[q]) * n;
                            const auto b = static_cast<std::size_t>(stops[q + 1]);
                            const double ahead = into_first[a] + inside + from_last[b] - gap_leg[q];
                            if (ahead < best) best = ahead, at = q + 1, backwards = false;
                            if (length == 1) continue;
                            const double back = into_last[a] + inside_back + from_first[b] - gap_leg[q];
                            if (back < best) best = back, at = q + 1, backwards = true;
                        }
                    };
                    gaps(0, p - 1);
                    gaps(last + 1, stops.size() - 1);
                } else {
                    // Between stops q and q + 1, both outside the run.
                    auto gap = [&](std::size_t q) {
                        if (q + 1 >= stops.size() || (q + 1 >= p && q <= last)) return;
                        const int a = stops[q], b = stops[q + 1];
                        const double ab = leg(a, b);
                        const double ahead = leg(a, first_stop) + inside + leg(last_stop, b) - ab;
                        if (ahead < best) best = ahead, at = q + 1, backwards = false;
                        if (length == 1) return;
                        const double back = leg(a, last_stop) + inside_back + leg(first_stop, b) - ab;
                        if (back < best) best = back, at = q + 1, backwards = true;
                    };
                    if (full_scan_) {
                        for (std::size_t q = 0; q + 1 < stops.size(); ++q) gap(q);
                    } else {
                        for (int end : {first_stop, last_stop})
                            for (std::size_t k = 0; k < std::min(kRelocationNear, near(end).size()); ++k) {
                                const int c = near(end)[k];
                                const int q = stop_index_[static_cast<std::size_t>(c)];
                                if (q < 0) continue;
                                gap(static_cast<std::size_t>(q));
                                if (q > 0) gap(static_cast<std::size_t>(q) - 1);
                            }
                    }
                }
                if (at == 0) continue;
                std::vector<int> run(stops.begin() + static_cast<std::ptrdiff_t>(p),
                                     stops.begin() + static_cast<std::ptrdiff_t>(last) + 1);
                if (backwards) std::reverse(run.begin(), run.end());
                std::vector<int> moved = stops;
                moved.erase(moved.begin() + static_cast<std::ptrdiff_t>(p), moved.begin() + static_cast<std::ptrdiff_t>(last) + 1);
                const std::size_t where = at > last ? at - length : at;
                moved.insert(moved.begin() + static_cast<std::ptrdiff_t>(where), run.begin(), run.end());
                if (try_stops(moved)) {
                    any = true;
                    price_gaps();
                }
            }
        return any;
    };

    // Removal and re-insertion: drop the stop that buys least (score per second saved) and
    // refill; kept only when the result is better.
    auto remove_reinsert = [&] {
        if (stops.size() < 3) return false;
        std::size_t worst = 0;
        double worst_rank = kInf;
        for (std::size_t p = 1; p + 1 < stops.size(); ++p) {
            const double saving = leg(stops[p - 1], stops[p]) + leg(stops[p], stops[p + 1]) - leg(stops[p - 1], stops[p + 1]);
            const double rank = by_score ? score_[static_cast<std::size_t>(stops[p])] / std::max(saving, tiny) : -saving;
            if (rank < worst_rank) { worst_rank = rank; worst = p; }
        }
        if (worst == 0) return false;
        const std::vector<int> saved_stops = stops;
        const Walk saved = cur;
        const std::uint64_t saved_id = route_id;
        std::vector<int> candidate = stops;
        candidate.erase(candidate.begin() + static_cast<std::ptrdiff_t>(worst));
        if (!expand(candidate, trial) || trial.time > limit) return false;
        changed();
        std::swap(cur, trial);
        forget_stops();
        stops = candidate;
        index_stops();
        insertion();
        if (better(cur, saved)) return true;
        cur = saved;
        forget_stops();
        stops = saved_stops;
        index_stops();
        route_id = saved_id;  // the route as it was; the marks the refill set stay
        return false;
    };

    constexpr std::uint64_t kNever = std::numeric_limits<std::uint64_t>::max();
    std::uint64_t idle_insertion = kNever, idle_two_opt = kNever, idle_relocate = kNever, idle_exchange = kNever,
                  idle_remove = kNever;
    // Runs an operator unless it found nothing in this same state (id); remembers when it does.
    auto run = [&](std::uint64_t& idle, const std::uint64_t& id, auto&& op) {
        if (idle == id) return false;
        const bool any = op();
        if (!any && !expired()) idle = id;
        return any;
    };
    auto insert_nodes = [&] {
        if (idle_insertion == route_id) return false;
        const bool any = insertion();
        if (!any && !expired() && !kept_out) idle_insertion = route_id;
        return any;
    };
    for (int round = 0; rounds < 0 || round < rounds; ++round) {
        if (expired()) break;
        bool improved = insert_nodes();
        improved = run(idle_two_opt, marks_id, two_opt) || improved;
        improved = run(idle_relocate, marks_id, relocate) || improved;
        improved = run(idle_exchange, marks_id, exchange) || improved;
        improved = insert_nodes() || improved;
        improved = run(idle_remove, route_id, remove_reinsert) || improved;
        if (!improved) break;
    }
    forget_stops();
    walk = cur;
}

bool RouteContext::kick(const Walk& current, Rng& rng, Walk& kicked, std::vector<int>& removed,
                        std::vector<int>& focus, bool jumps) const {
    std::vector<int> stops = stops_of(current);
    const std::vector<int> before = stops;
    const std::size_t interior = stops.size() - 2;
    if (interior == 0) return false;
    // Remove 1 .. max(3, 15 %, at most 12) of the stops, as a run or scattered; now and then
    // a run of 20-60 % of them, so that the route can leave a region for another (on
    // clustered points no small kick moves a route from one cluster to the next).
    const std::size_t most = std::max<std::size_t>(3, std::min<std::size_t>(12, interior * 15 / 100));
    const double region_share =
        kRegionKicks * std::min(1.0, static_cast<double>(kRegionKickScale) / static_cast<double>(interior));
    const bool region = interior >= kRegionKickStops && rng.uniform01() < region_share;
    const std::size_t drop =
        region ? static_cast<std::size_t>(static_cast<double>(interior) * (0.2 + 0.4 * rng.uniform01())) + 1
               : 1 + static_cast<std::size_t>(rng.index(std::min<std::uint64_t>(most, interior)));
    if (region || rng.uniform01() < 0.5) {
        const std::size_t first = 1 + static_cast<std::size_t>(rng.index(interior - drop + 1));
        stops.erase(stops.begin() + static_cast<std::ptrdiff_t>(first),
                    stops.begin() + static_cast<std::ptrdiff_t>(first + drop));
    } else {
        for (std::size_t d = 0; d < drop && stops.size() > 2; ++d)
            stops.erase(stops.begin() + 1 + static_cast<std::ptrdiff_t>(rng.index(stops.size() - 2)));
    }
    if (!expand(stops, kicked) || kicked.time > budget_ * (1 + kSlack)) return false;
    if (jumps && (region || rng.uniform01() < kJumps)) jump(stops, before, rng, kicked);
    removed.clear();
    const int kept = next_mark(taken_marks_, taken_mark_);
    for (int v : stops) taken_marks_[static_cast<std::size_t>(v)] = kept;
    for (int v : before)
        if (taken_marks_[static_cast<std::size_t>(v)] != kept) removed.push_back(v);
    // The kick's places: the ends of the steps it made (the neighbours of what it removed).
    focus.clear();
    for (std::size_t p = 0; p < before.size(); ++p) stop_index_[static_cast<std::size_t>(before[p])] = static_cast<int>(p);
    for (std::size_t p = 0; p + 1 < stops.size(); ++p) {
        const int q = stop_index_[static_cast<std::size_t>(stops[p])];  // -1: the jump's node
        if (q < 0 || static_cast<std::size_t>(q) + 1 >= before.size() || before[static_cast<std::size_t>(q) + 1] != stops[p + 1]) {
            focus.push_back(stops[p]);
            focus.push_back(stops[p + 1]);
        }
    }
    for (int v : before) stop_index_[static_cast<std::size_t>(v)] = -1;
    return true;
}

void RouteContext::jump(std::vector<int>& stops, const std::vector<int>& before, Rng& rng, Walk& kicked) const {
    const int on_route = next_mark(taken_marks_, taken_mark_);
    for (int v : before) taken_marks_[static_cast<std::size_t>(v)] = on_route;
    const double limit = budget_ * (1 + kSlack);
    Walk trial;
    for (int attempt = 0; attempt < 4; ++attempt) {
        const int v = reachable_[static_cast<std::size_t>(rng.index(reachable_.size()))];
        if (taken_marks_[static_cast<std::size_t>(v)] == on_route || !(score_[static_cast<std::size_t>(v)] > 0.0)) continue;
        std::size_t at = 0;
        double cheapest = kInf;
        auto gap = [&](std::size_t p) {  // between stops p and p + 1
            if (p + 1 >= stops.size()) return;
            const double d = leg(stops[p], v) + leg(v, stops[p + 1]) - leg(stops[p], stops[p + 1]);
            if (d < cheapest) cheapest = d, at = p + 1;
        };
        if (legs_->dense()) {
            for (std::size_t p = 0; p + 1 < stops.size(); ++p) gap(p);
        } else {  // the gaps next to v's near nodes (any other leg would need a search of its own)
            for (std::size_t p = 0; p < stops.size(); ++p) stop_index_[static_cast<std::size_t>(stops[p])] = static_cast<int>(p);
            for (int c : near(v)) {
                const int q = stop_index_[static_cast<std::size_t>(c)];
                if (q < 0) continue;
                gap(static_cast<std::size_t>(q));
                if (q > 0) gap(static_cast<std::size_t>(q) - 1);
            }
            for (int u : stops) stop_index_[static_cast<std::size_t>(u)] = -1;
        }
        if (!(kicked.time + cheapest <= limit)) continue;
        stops.insert(stops.begin() + static_cast<std::ptrdiff_t>(at), v);
        if (expand(stops, trial) && trial.time <= limit) {
            std::swap(kicked, trial);
            return;
        }
        stops.erase(stops.begin() + static_cast<std::ptrdiff_t>(at));
    }
}

double RouteContext::refill_greed(Rng& rng) {
    // Score per second, score alone (the highest first, wherever), per root second, per square
    // second.
    constexpr double kExponents[] = {1.0, 0.0, 0.5, 2.0};
    return kExponents[rng.index(4)];
}

void RouteContext::perturb_and_improve(Walk& walk, int kicks, std::uint64_t seed,
                                       const std::function<void(const Walk&)>& on_better, double greed) const {
    const Walk given = walk;
    improve(walk, -1, greed);
    if (on_better && better(walk, given)) on_better(walk);
    Rng rng(seed);
    Walk current = walk, trial;
    std::vector<int> removed, focus;
    int last_gain = 0;
    for (int kick_number = 0; kick_number < kicks; ++kick_number) {
        if (expired() || collects_all(walk)) break;
        const std::size_t stops = stops_of(current).size();
        if (stops <= 2) break;
        if (!kick(current, rng, trial, removed, focus)) continue;
        // Refill with a randomly chosen greed; the removed nodes are kept out of the first
        // refill, so that it explores.
        improve(trial, -1, refill_greed(rng), removed, &focus);
        // Walk on from a result that is better than the current one, or now and then from any
        // result (so the search leaves a local optimum); fall back to the best after a streak.
        if (better(trial, current) || rng.uniform01() < 0.1) current = trial;
        if (better(current, walk)) {
            walk = current;
            last_gain = kick_number;
            if (on_better) on_better(walk);
        } else if (kick_number % 20 == 19) {
            current = walk;
        }
        const int patience = std::max<int>(kPatience, static_cast<int>(stops - removed.size()));  // the kicked route's
        if (kick_number - last_gain >= patience) break;  // stagnant: more kicks rarely pay
    }
}

void RouteContext::exclude(const std::vector<char>& excluded) {
    reachable_score_ = 0.0;
    for (int v = 0; v < n_; ++v) {
        const auto sv = static_cast<std::size_t>(v);
        score_[sv] = excluded[sv] ? 0.0 : own_score_[sv];
        if (position_[sv] >= 0) reachable_score_ += score_[sv];
    }
}

}  // namespace auvplan::detail
