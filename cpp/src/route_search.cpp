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
/// it, each node only next to its kNear nearest (a full scan costs O(nodes x stops) per move).
constexpr std::size_t kFullScan = 120;
constexpr std::size_t kNear = 16;
/// The iterated local search stops after this many kicks without a better route.
constexpr int kPatience = 120;

/// The k nearest other points (by horizontal distance) of each point, nearest first (ties by
/// index): a 2-d tree split at medians, so any point set works in O(n log n) — collinear survey
/// lines, duplicated points, huge or tiny extents alike (a grid sized by area does not).
std::vector<std::vector<int>> nearest(const std::vector<Eigen::Vector2d>& pts, std::size_t k) {
    const std::size_t n = pts.size();
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    // order[lo, hi) is a subtree: its median at mid splits it on the wider axis of its box.
    std::vector<signed char> axis(n, 0);
    std::function<void(std::size_t, std::size_t)> build = [&](std::size_t lo, std::size_t hi) {
        if (hi - lo <= 1) return;
        Eigen::Vector2d a = pts[static_cast<std::size_t>(order[lo])], b = a;
        for (std::size_t i = lo; i < hi; ++i) {
            a = a.cwiseMin(pts[static_cast<std::size_t>(order[i])]);
            b = b.cwiseMax(pts[static_cast<std::size_t>(order[i])]);
        }
        const int ax = (b.x() - a.x()) >= (b.y() - a.y()) ? 0 : 1;
        const std::size_t mid = lo + (hi - lo) / 2;
        std::nth_element(order.begin() + static_cast<std::ptrdiff_t>(lo), order.begin() + static_cast<std::ptrdiff_t>(mid),
                         order.begin() + static_cast<std::ptrdiff_t>(hi), [&](int u, int v) {
                             const double pu = pts[static_cast<std::size_t>(u)][ax], pv = pts[static_cast<std::size_t>(v)][ax];
                             return pu < pv || (pu == pv && u < v);
                         });
        axis[mid] = static_cast<signed char>(ax);
        build(lo, mid);
        build(mid + 1, hi);
    };
    build(0, n);
    std::vector<std::vector<int>> out(n);
    std::vector<std::pair<double, int>> best;  // a max-heap of the k nearest so far
    for (std::size_t i = 0; i < n; ++i) {
        best.clear();
        const Eigen::Vector2d q = pts[i];
        std::function<void(std::size_t, std::size_t)> visit = [&](std::size_t lo, std::size_t hi) {
            if (lo >= hi) return;
            const std::size_t mid = lo + (hi - lo) / 2;
            const int j = order[mid];
            if (static_cast<std::size_t>(j) != i) {
                const std::pair<double, int> c{(pts[static_cast<std::size_t>(j)] - q).squaredNorm(), j};
                if (best.size() < k) {
                    best.push_back(c);
                    std::push_heap(best.begin(), best.end());
                } else if (c < best.front()) {
                    std::pop_heap(best.begin(), best.end());
                    best.back() = c;
                    std::push_heap(best.begin(), best.end());
                }
            }
            if (hi - lo == 1) return;
            const int ax = axis[mid];
            const double d = q[ax] - pts[static_cast<std::size_t>(j)][ax];
            const auto near = d < 0.0 ? std::pair{lo, mid} : std::pair{mid + 1, hi};
            const auto far = d < 0.0 ? std::pair{mid + 1, hi} : std::pair{lo, mid};
            visit(near.first, near.second);
            // The far side can hold a nearer point (or an equal one with a smaller index).
            if (best.size() < k || d * d <= best.front().first) visit(far.first, far.second);
        };
        visit(0, n);
        std::sort(best.begin(), best.end());
        for (const auto& c : best) out[i].push_back(c.second);
    }
    return out;
}
}  // namespace

RouteContext::RouteContext(const OperatingGraph& graph, const RouteRequest& request, RouteObjective objective)
    : n_(graph.n_nodes()),
      start_(request.start),
      target_(request.target),
      budget_(request.budget),
      objective_(objective),
      score_(graph.scores().data(), graph.scores().data() + graph.n_nodes()),
      out_(static_cast<std::size_t>(n_)),
      in_(static_cast<std::size_t>(n_)),
      n_edges_(graph.n_edges()),
      forward_(static_cast<std::size_t>(n_)),
      reverse_(static_cast<std::size_t>(n_)) {
    for (int c : request.collected) score_[static_cast<std::size_t>(c)] = 0.0;
    std::vector<char> removed(static_cast<std::size_t>(n_edges_), 0);
    for (int e : request.removed_edges) removed[static_cast<std::size_t>(e)] = 1;
    const Eigen::MatrixX2i& edges = graph.edges();
    for (int k = 0; k < n_edges_; ++k) {
        if (removed[static_cast<std::size_t>(k)]) continue;
        const int a = edges(k, 0), b = edges(k, 1);
        const double ab = request.edge_times(k, 0), ba = request.edge_times(k, 1);
        if (std::isfinite(ab)) {
            out_[static_cast<std::size_t>(a)].push_back({b, k, ab});
            in_[static_cast<std::size_t>(b)].push_back({a, k, ab});
        }
        if (std::isfinite(ba)) {
            out_[static_cast<std::size_t>(b)].push_back({a, k, ba});
            in_[static_cast<std::size_t>(a)].push_back({b, k, ba});
        }
    }
    from_start_ = forward(start_).time;
    to_target_ = reverse(target_).time;
    position_.assign(static_cast<std::size_t>(n_), -1);
    double smallest = kInf;
    for (int v = 0; v < n_; ++v) {
        const auto sv = static_cast<std::size_t>(v);
        if (from_start_[sv] + to_target_[sv] <= budget_ * (1 + kSlack)) {
            position_[sv] = static_cast<int>(reachable_.size());
            reachable_.push_back(v);
        }
        if (score_[sv] > 0.0) smallest = std::min(smallest, score_[sv]);
    }
    // Ties (equal scores or equal time fits) are broken by a term too small to outweigh any
    // difference in the primary objective.
    tie_weight_ = 1e-6 * (std::isfinite(smallest) ? smallest : 1.0);
    node_marks_.assign(static_cast<std::size_t>(n_), 0);
    scratch_marks_.assign(static_cast<std::size_t>(n_), 0);
    edge_marks_.assign(static_cast<std::size_t>(n_edges_), 0);
    best_detour_.assign(static_cast<std::size_t>(n_), kInf);
    best_position_.assign(static_cast<std::size_t>(n_), 0);
    if (reachable_.size() > kFullScan) {
        std::vector<Eigen::Vector2d> pts;
        for (int v : reachable_) pts.push_back(graph.position(v).head<2>());
        const auto local = nearest(pts, kNear);
        near_.resize(static_cast<std::size_t>(n_));
        for (std::size_t i = 0; i < reachable_.size(); ++i)
            for (int j : local[i]) near_[static_cast<std::size_t>(reachable_[i])].push_back(reachable_[static_cast<std::size_t>(j)]);
    }
}

void RouteContext::dijkstra(int source, bool backwards, Row& row) const {
    const auto& adjacency = backwards ? in_ : out_;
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

const RouteContext::Row& RouteContext::forward(int u) const {
    auto& slot = forward_[static_cast<std::size_t>(u)];
    if (!slot) {
        slot = std::make_unique<Row>();
        dijkstra(u, false, *slot);
    }
    return *slot;
}

const RouteContext::Row& RouteContext::reverse(int u) const {
    auto& slot = reverse_[static_cast<std::size_t>(u)];
    if (!slot) {
        slot = std::make_unique<Row>();
        dijkstra(u, true, *slot);
    }
    return *slot;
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

bool RouteContext::better(const Walk& a, const Walk& b) const { return cost(a) < cost(b); }

double RouteContext::cost(const Walk& w) const {
    if (objective_ == RouteObjective::Score) return -w.score + tie_weight_ * w.time / budget_;
    if (objective_ == RouteObjective::ScoreFill) return -w.score - tie_weight_ * w.time / budget_;
    return (budget_ - w.time) / budget_ - 1e-9 * w.score / (1.0 + w.score);
}

bool RouteContext::close(Walk& walk, std::vector<int>& edges, std::vector<char>& used) const {
    // Fastest path on unused edges from the walk's end to the target.
    const int from = walk.nodes.back();
    if (from == target_) return true;
    std::vector<double> time(static_cast<std::size_t>(n_), kInf);
    std::vector<int> previous(static_cast<std::size_t>(n_), -1), via(static_cast<std::size_t>(n_), -1);
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
    time[static_cast<std::size_t>(from)] = 0.0;
    queue.push({0.0, from});
    while (!queue.empty()) {
        const auto [t, u] = queue.top();
        queue.pop();
        if (t > time[static_cast<std::size_t>(u)]) continue;
        if (u == target_) break;
        for (const Arc& a : out_[static_cast<std::size_t>(u)]) {
            if (used[static_cast<std::size_t>(a.edge)]) continue;
            const double ta = t + a.time;
            if (ta < time[static_cast<std::size_t>(a.to)]) {
                time[static_cast<std::size_t>(a.to)] = ta;
                previous[static_cast<std::size_t>(a.to)] = u;
                via[static_cast<std::size_t>(a.to)] = a.edge;
                queue.push({ta, a.to});
            }
        }
    }
    if (walk.time + time[static_cast<std::size_t>(target_)] > budget_ * (1 + kSlack)) return false;
    std::vector<int> tail;
    for (int v = target_; v != from; v = previous[static_cast<std::size_t>(v)]) tail.push_back(v);
    std::reverse(tail.begin(), tail.end());
    for (int v : tail) {
        const int e = via[static_cast<std::size_t>(v)];
        used[static_cast<std::size_t>(e)] = 1;
        edges.push_back(e);
        walk.nodes.push_back(v);
    }
    walk.time += time[static_cast<std::size_t>(target_)];
    return true;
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
        for (const Arc& a : out_[static_cast<std::size_t>(cur)]) {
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
    std::vector<int> leg;
    for (std::size_t k = 0; k + 1 < stops.size(); ++k) {
        const int a = stops[k], b = stops[k + 1];
        if (a == b) continue;
        const Row& row = forward(a);
        if (!std::isfinite(row.time[static_cast<std::size_t>(b)])) return false;
        leg.clear();
        for (int v = b; v != a; v = row.previous[static_cast<std::size_t>(v)]) {
            int& m = edge_marks_[static_cast<std::size_t>(row.edge[static_cast<std::size_t>(v)])];
            if (m == mark) return false;  // an edge twice
            m = mark;
            leg.push_back(v);
        }
        out.nodes.insert(out.nodes.end(), leg.rbegin(), leg.rend());
        out.time += row.time[static_cast<std::size_t>(b)];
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
        for (const Arc& arc : out_[static_cast<std::size_t>(a)])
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
    for (;;) {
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
                for (const Arc& arc : out_[static_cast<std::size_t>(u)]) {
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

void RouteContext::improve(Walk& walk, int rounds, double detour_exponent, const std::vector<int>& tabu) const {
    std::vector<int> stops = stops_of(walk);
    Walk cur;
    const double limit = budget_ * (1 + kSlack);
    if (!expand(stops, cur) || cur.time > limit || better(walk, cur)) return;
    Walk trial;
    auto try_stops = [&](const std::vector<int>& candidate) {
        if (expand(candidate, trial) && trial.time <= limit && better(trial, cur)) {
            std::swap(cur, trial);
            stops = candidate;
            return true;
        }
        return false;
    };
    auto leg_time = [&](int a, int b) { return a == b ? 0.0 : forward(a).time[static_cast<std::size_t>(b)]; };
    auto detour = [&](int a, int v, int b) {
        return leg_time(a, v) + reverse(b).time[static_cast<std::size_t>(v)] - leg_time(a, b);
    };
    const bool by_score = objective_ != RouteObjective::TimeFit;
    const bool fill = objective_ == RouteObjective::ScoreFill;  // equal-score moves that lengthen the route help

    // Insertion: the unvisited node whose cheapest detour fits and is the best value (score per
    // second; for time_fit the longest detour that fits), until none fits.
    bool first_insertion = true;
    auto insertion = [&] {
        bool any = false;
        const bool keep_out = first_insertion;  // the tabu nodes wait for the second pass
        first_insertion = false;
        for (;;) {
            const int mark = next_mark(node_marks_, node_mark_);
            for (int v : cur.nodes) node_marks_[static_cast<std::size_t>(v)] = mark;
            if (keep_out)
                for (int v : tabu) node_marks_[static_cast<std::size_t>(v)] = mark;
            struct Option { double rank; int node; std::size_t at; };
            std::vector<Option> options;
            auto consider = [&](int v, double best, std::size_t at) {
                if (!(cur.time + best <= limit)) return;
                const double rank = by_score ? score_[static_cast<std::size_t>(v)] /
                                                   std::pow(std::max(best, 1e-12 * budget_), detour_exponent)
                                             : best;
                options.push_back({rank, v, at});
            };
            auto wanted = [&](int v) {
                return node_marks_[static_cast<std::size_t>(v)] != mark && (!by_score || score_[static_cast<std::size_t>(v)] > 0.0);
            };
            if (near_.empty()) {
                // Every node at every position: position by position over the rows, which are
                // looked up once per position.
                std::vector<int> pool;
                for (int v : reachable_)
                    if (wanted(v)) {
                        pool.push_back(v);
                        best_detour_[static_cast<std::size_t>(v)] = kInf;
                    }
                for (std::size_t p = 0; p + 1 < stops.size(); ++p) {
                    if (stops[p] == stops[p + 1]) continue;
                    const double* from = forward(stops[p]).time.data();
                    const double* to = reverse(stops[p + 1]).time.data();
                    const double direct = from[stops[p + 1]];
                    for (int v : pool) {
                        const auto sv = static_cast<std::size_t>(v);
                        const double d = from[sv] + to[sv] - direct;
                        if (d < best_detour_[sv]) {
                            best_detour_[sv] = d;
                            best_position_[sv] = p;
                        }
                    }
                }
                if (stops.size() == 2 && stops[0] == stops[1])  // an empty round trip: out and back
                    for (int v : pool)
                        best_detour_[static_cast<std::size_t>(v)] = detour(stops[0], v, stops[1]), best_position_[static_cast<std::size_t>(v)] = 0;
                for (int v : pool)
                    consider(v, best_detour_[static_cast<std::size_t>(v)], best_position_[static_cast<std::size_t>(v)]);
            } else {
                // Large graphs: a node is tried only next to the stops it is among the nearest of.
                const int seen = next_mark(scratch_marks_, scratch_mark_);
                std::vector<int> touched;
                for (std::size_t p = 0; p + 1 < stops.size(); ++p)
                    for (int end : {stops[p], stops[p + 1]})
                        for (int v : near_[static_cast<std::size_t>(end)]) {
                            if (!wanted(v)) continue;
                            const double d = detour(stops[p], v, stops[p + 1]);
                            const auto sv = static_cast<std::size_t>(v);
                            if (scratch_marks_[sv] != seen) {
                                scratch_marks_[sv] = seen;
                                touched.push_back(v);
                                best_detour_[sv] = kInf;
                            }
                            if (d < best_detour_[sv]) {
                                best_detour_[sv] = d;
                                best_position_[sv] = p;
                            }
                        }
                for (int v : touched)
                    consider(v, best_detour_[static_cast<std::size_t>(v)], best_position_[static_cast<std::size_t>(v)]);
            }
            std::sort(options.begin(), options.end(), [](const Option& a, const Option& b) { return a.rank > b.rank; });
            bool inserted = false;
            for (std::size_t i = 0; i < options.size() && i < 8 && !inserted; ++i) {
                std::vector<int> candidate = stops;
                candidate.insert(candidate.begin() + static_cast<std::ptrdiff_t>(options[i].at) + 1, options[i].node);
                inserted = try_stops(candidate);
            }
            if (!inserted) return any;
            any = true;
        }
    };

    // 2-opt on the stops: reverse stops i..j when it saves time (directed times: the reversed
    // legs are priced in their new direction).
    auto two_opt = [&] {
        bool any = false;
        const std::size_t k = stops.size();
        if (k < 4) return false;
        std::vector<double> fwd(k - 1), bwd(k - 1), fwd_sum(k, 0.0), bwd_sum(k, 0.0);
        std::vector<const double*> row(k);  // forward rows of the stops, looked up once
        auto prices = [&] {
            for (std::size_t p = 0; p < k; ++p) row[p] = forward(stops[p]).time.data();
            for (std::size_t p = 0; p + 1 < k; ++p) {
                fwd[p] = leg_time(stops[p], stops[p + 1]);
                bwd[p] = leg_time(stops[p + 1], stops[p]);
                fwd_sum[p + 1] = fwd_sum[p] + fwd[p];
                bwd_sum[p + 1] = bwd_sum[p] + bwd[p];
            }
        };
        auto leg = [&](std::size_t a, std::size_t b) { return stops[a] == stops[b] ? 0.0 : row[a][stops[b]]; };
        prices();
        for (std::size_t i = 1; i + 2 < k; ++i)
            for (std::size_t j = i + 1; j + 1 < k; ++j) {
                const double before = fwd[i - 1] + fwd[j] + (fwd_sum[j] - fwd_sum[i]);
                const double after = leg(i - 1, j) + leg(i, j + 1) + (bwd_sum[j] - bwd_sum[i]);
                if (after < before - 1e-12 * budget_) {
                    std::vector<int> candidate = stops;
                    std::reverse(candidate.begin() + static_cast<std::ptrdiff_t>(i),
                                 candidate.begin() + static_cast<std::ptrdiff_t>(j) + 1);
                    if (try_stops(candidate)) {
                        any = true;
                        prices();  // same length: the scan goes on from here
                    }
                }
            }
        return any;
    };

    // Exchange: replace an interior stop by an unvisited node in its place when that is better.
    auto exchange = [&] {
        bool any = false;
        const int mark = next_mark(node_marks_, node_mark_);
        for (int v : cur.nodes) node_marks_[static_cast<std::size_t>(v)] = mark;
        for (std::size_t p = 1; p + 1 < stops.size(); ++p) {
            const int a = stops[p - 1], u = stops[p], b = stops[p + 1];
            const double here = leg_time(a, u) + leg_time(u, b);
            int best = -1;
            double best_key = 0.0;
            const std::vector<int>& pool = near_.empty() ? reachable_ : near_[static_cast<std::size_t>(u)];
            for (int v : pool) {
                if (node_marks_[static_cast<std::size_t>(v)] == mark) continue;
                const double t = cur.time - here + leg_time(a, v) + reverse(b).time[static_cast<std::size_t>(v)];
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
                    node_marks_[static_cast<std::size_t>(best)] = mark;
                }
            }
        }
        return any;
    };

    // Relocation (or-opt): move one stop to where it costs least, when that saves time.
    auto relocate = [&] {
        bool any = false;
        if (!near_.empty()) return false;  // O(stops²) per pass: large graphs rely on 2-opt and refills
        for (std::size_t p = 1; p + 1 < stops.size(); ++p) {
            const int u = stops[p];
            const double saving = leg_time(stops[p - 1], u) + leg_time(u, stops[p + 1]) -
                                  leg_time(stops[p - 1], stops[p + 1]);
            // Positions between stops q and q + 1 of the route without u (neither of them u).
            const double* to_u = reverse(u).time.data();
            const double* from_u = forward(u).time.data();
            double best = saving - 1e-12 * budget_;
            std::size_t at = 0;  // insert before stops[at] of the current stops
            for (std::size_t q = 0; q + 1 < stops.size(); ++q) {
                if (q + 1 == p || q == p) continue;
                const int a = stops[q], b = stops[q + 1];
                const double d = to_u[a] + from_u[b] - leg_time(a, b);
                if (d < best) { best = d; at = q + 1; }
            }
            if (at == 0) continue;
            std::vector<int> moved = stops;
            moved.erase(moved.begin() + static_cast<std::ptrdiff_t>(p));
            moved.insert(moved.begin() + static_cast<std::ptrdiff_t>(at > p ? at - 1 : at), u);
            if (try_stops(moved)) any = true;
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
            const double saving = leg_time(stops[p - 1], stops[p]) + leg_time(stops[p], stops[p + 1]) -
                                  leg_time(stops[p - 1], stops[p + 1]);
            const double rank = by_score ? score_[static_cast<std::size_t>(stops[p])] / std::max(saving, 1e-12 * budget_)
                                         : -saving;
            if (rank < worst_rank) { worst_rank = rank; worst = p; }
        }
        if (worst == 0) return false;
        const std::vector<int> saved_stops = stops;
        const Walk saved = cur;
        std::vector<int> candidate = stops;
        candidate.erase(candidate.begin() + static_cast<std::ptrdiff_t>(worst));
        if (!expand(candidate, trial) || trial.time > limit) return false;
        std::swap(cur, trial);
        stops = candidate;
        insertion();
        if (better(cur, saved)) return true;
        cur = saved;
        stops = saved_stops;
        return false;
    };

    for (int round = 0; rounds < 0 || round < rounds; ++round) {
        bool improved = insertion();
        improved = two_opt() || improved;
        improved = relocate() || improved;
        improved = exchange() || improved;
        improved = insertion() || improved;
        improved = remove_reinsert() || improved;
        if (!improved) break;
    }
    walk = cur;
}

void RouteContext::perturb_and_improve(Walk& walk, int kicks, std::uint64_t seed,
                                       const std::function<bool()>& out_of_time) const {
    improve(walk, -1);
    Rng rng(seed);
    Walk current = walk, trial;
    int last_gain = 0;
    for (int kick = 0; kick < kicks; ++kick) {
        if (out_of_time && out_of_time()) break;
        std::vector<int> stops = stops_of(current);
        const std::vector<int> before = stops;
        const std::size_t interior = stops.size() - 2;
        if (interior == 0) break;
        // Remove 1 .. max(3, 15 %, at most 12) of the stops, as a run or scattered.
        const std::size_t most = std::max<std::size_t>(3, std::min<std::size_t>(12, interior * 15 / 100));
        const std::size_t drop = 1 + static_cast<std::size_t>(rng.index(std::min<std::uint64_t>(most, interior)));
        if (rng.uniform01() < 0.5) {
            const std::size_t first = 1 + static_cast<std::size_t>(rng.index(interior - drop + 1));
            stops.erase(stops.begin() + static_cast<std::ptrdiff_t>(first),
                        stops.begin() + static_cast<std::ptrdiff_t>(first + drop));
        } else {
            for (std::size_t d = 0; d < drop && stops.size() > 2; ++d)
                stops.erase(stops.begin() + 1 + static_cast<std::ptrdiff_t>(rng.index(stops.size() - 2)));
        }
        if (!expand(stops, trial) || trial.time > budget_ * (1 + kSlack)) continue;
        // Refill with a randomly chosen greed: score per second, per square second, per root.
        constexpr double kExponents[] = {1.0, 1.0, 0.5, 2.0};
        std::vector<int> removed;  // kept out of the first refill, so that it explores
        for (int v : before)
            if (std::find(stops.begin(), stops.end(), v) == stops.end()) removed.push_back(v);
        improve(trial, -1, kExponents[rng.index(4)], removed);
        // Walk on from a result that is better than the current one, or now and then from any
        // result (so the search leaves a local optimum); fall back to the best after a streak.
        if (better(trial, current) || rng.uniform01() < 0.1) current = trial;
        if (better(current, walk)) {
            walk = current;
            last_gain = kick;
        } else if (kick % 20 == 19) {
            current = walk;
        }
        if (kick - last_gain >= kPatience) break;  // stagnant: more kicks rarely pay
    }
}

}  // namespace auvplan::detail
