#include "auvplan/route_planner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <functional>
#include <cmath>
#include <limits>
#include <mutex>
#include <string>
#include <thread>

#include "auvplan/detail/check.hpp"
#include "auvplan/detail/random.hpp"
#include "auvplan/obstacles.hpp"
#include "auvplan/units.hpp"
#include "auvplan/reference_planner.hpp"
#include "route_search.hpp"

namespace auvplan {

namespace {
/// Where an edge's straight line is priced: every 100 m, at least 8 points, and at most 20 000 (an
/// edge of 2 000 km; a longer one is read at 1/20 000 of its length, so that the memory and time of
/// an edge do not grow with its length: a 1e10 m graph took 6 GB).
int edge_samples(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return detail::pieces_along((b - a).norm(), 100.0, 8, 20000);
}

/// The least time to change depth from a to b under the pitch limit (0 without one).
double climb_time(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Vehicle& vehicle) {
    if (!(vehicle.pitch_max < units::kPi / 2)) return 0.0;
    return std::abs(b.z() - a.z()) / (vehicle.speed * std::sin(vehicle.pitch_max));
}

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kLargeGraph = 1000;  // reachable nodes
/// Chains' routes, best first, recombined with the best route after the chains.
constexpr std::size_t kRecombined = 4;

/// Priority vectors over the nodes a route can reach, decoded into walks (and improved by local
/// search for "foa+ls"). Keeps the best walk it has seen.
class RouteProblem final : public Problem {
public:
    RouteProblem(const detail::RouteContext& context, int local_search_rounds)
        : context_(context), rounds_(local_search_rounds) {}
    int dimension() const override { return static_cast<int>(context_.reachable().size()); }
    Eigen::VectorXd lower_bounds() const override { return Eigen::VectorXd::Zero(dimension()); }
    Eigen::VectorXd upper_bounds() const override { return Eigen::VectorXd::Ones(dimension()); }
    Evaluation evaluate(const Eigen::VectorXd& x) const override {
        detail::Walk w = context_.decode(x);
        if (rounds_ != 0 && !context_.collects_all(w) && !finished()) context_.improve(w, rounds_);
        if (!has_best_ || context_.better(w, best_)) {
            best_ = w;
            has_best_ = true;
        }
        return context_.cost(w);
    }
    const detail::Walk& best() const { return best_; }
    /// A walk that collects every reachable node has nothing to gain but time. On large graphs,
    /// once one is found no further walk is improved and the FOA stops: each improvement costs
    /// passes over a route of thousands of stops (a survey line of 20 000 waypoints took 12 s,
    /// now under 1 s), for a shorter time at the same score. Small graphs search on for the
    /// shortest.
    bool finished() const { return has_best_ && context_.collects_all(best_) && dimension() >= kLargeGraph; }

private:
    const detail::RouteContext& context_;
    int rounds_;
    mutable detail::Walk best_;
    mutable bool has_best_ = false;
};
}  // namespace

RouteObjective route_objective_from_string(const std::string& name) {
    if (name == "score") return RouteObjective::Score;
    if (name == "score_fill") return RouteObjective::ScoreFill;
    if (name == "time_fit") return RouteObjective::TimeFit;
    detail::fail_argument("objective", "'" + name + "'", "unknown objective; known: 'score', 'score_fill', 'time_fit'");
}

std::string to_string(RouteObjective objective) {
    switch (objective) {
        case RouteObjective::Score: return "score";
        case RouteObjective::ScoreFill: return "score_fill";
        case RouteObjective::TimeFit: return "time_fit";
    }
    return "unknown";
}

std::string to_string(RouteStatus status) { return status == RouteStatus::Feasible ? "feasible" : "infeasible"; }

double route_time_fit_cost(double route_time, double battery_time) {
    detail::require_positive("battery_time", battery_time);
    return std::abs(route_time - battery_time) * std::max(0.0, route_time / battery_time);
}

namespace {
/// The fastest way from a to b round what blocks the straight line: a lattice reference path
/// (inf when there is none within its window).
double detour_time(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const CurrentField& field, double speed) {
    ReferencePlannerOptions o;
    o.grid_cells = 64;
    o.stencil_radius = 3;
    o.relax_sweeps = 10;
    o.window_margin = 0.6;
    if ((b - a).head<2>().norm() == 0.0) return std::numeric_limits<double>::infinity();
    return plan_reference_path(a, b, field, speed, o).travel_time;
}
}  // namespace

Eigen::MatrixX2d expected_edge_times(const OperatingGraph& graph, const Vehicle& vehicle, CostModel model,
                                     const CurrentField* field, const Eigen::VectorXd& delays) {
    vehicle.validate();
    const int m = graph.n_edges();
    if (delays.size() != 0 && delays.size() != m)
        detail::fail_argument("delays.size", delays.size(), "must be 0 or the number of edges (" + std::to_string(m) + ")");
    for (Eigen::Index k = 0; k < delays.size(); ++k)
        if (!(delays(k) >= 0.0) || !std::isfinite(delays(k)))
            detail::fail_argument("delays[" + std::to_string(k) + "]", delays(k), "must be non-negative and finite");
    if (model == CostModel::Physical && field == nullptr)
        detail::fail_argument("field", "None", "the physical model needs a current field");
    Eigen::MatrixX2d times(m, 2);
    for (int k = 0; k < m; ++k) {
        const Eigen::Vector3d a = graph.position(graph.edges()(k, 0)), b = graph.position(graph.edges()(k, 1));
        const double delay = delays.size() ? delays(k) : 0.0;
        if (model == CostModel::Paper) {
            times(k, 0) = times(k, 1) = (b - a).norm() / vehicle.speed + delay;
        } else {
            const int samples = edge_samples(a, b);
            times(k, 0) = straight_leg_time(a, b, *field, vehicle.speed, 0.0, samples) + delay;
            times(k, 1) = straight_leg_time(b, a, *field, vehicle.speed, 0.0, samples) + delay;
            // Land, obstacles or a current the vehicle cannot beat across the straight line: the
            // time of the way around (a lattice search), so that the route planner neither uses
            // an edge through land nor takes a coastal edge or one across a current barrier for
            // impossible. An edge with no way round stays infinite.
            if (!std::isfinite(times(k, 0))) times(k, 0) = detour_time(a, b, *field, vehicle.speed) + delay;
            if (!std::isfinite(times(k, 1))) times(k, 1) = detour_time(b, a, *field, vehicle.speed) + delay;
            // An edge steeper than the pitch limit cannot be flown straight: the vehicle climbs or
            // dives at most speed * sin(pitch_max) (currents are horizontal), so the depth change
            // alone takes this long. On dense graphs (neighbours 100 m apart, 70 m of depth apart)
            // the straight time was a third of the flown one and missions ran out of battery.
            const double climb = climb_time(a, b, vehicle) + delay;
            times(k, 0) = std::max(times(k, 0), climb);
            times(k, 1) = std::max(times(k, 1), climb);
        }
    }
    return times;
}

namespace {
/// Why the point has no water: an obstacle's own reason when the field carries obstacles.
std::string no_water_reason(const CurrentField& field, const Eigen::Vector3d& p) {
    if (const auto* o = dynamic_cast<const ObstructedField*>(&field)) {
        const std::string r = o->obstacles()->reason(p);
        if (!r.empty()) return r;
    }
    return field.sample(p.x(), p.y(), p.z(), 0.0).allFinite() ? "an obstacle" : "land or no current data";
}

std::string at_text(const Eigen::Vector3d& p) {
    char text[96];
    std::snprintf(text, sizeof text, "(x = %.1f, y = %.1f)", p.x(), p.y());
    return text;
}

std::string drop_reason(const OperatingGraph& graph, int from, int to, const Vehicle& vehicle, const CurrentField* field) {
    const Eigen::Vector3d a = graph.position(from), b = graph.position(to);
    if (field == nullptr) return "no current field to price it";
    for (const auto& [node, p] : {std::pair{from, a}, std::pair{to, b}})
        if (!field->sample(p.x(), p.y(), p.z(), 0.0).allFinite())
            return "node " + std::to_string(node) + " at " + at_text(p) + " is not in the water: " + no_water_reason(*field, p);
    const int n = edge_samples(a, b);
    Eigen::Vector3d previous = a;
    for (int k = 1; k <= n; ++k) {
        const Eigen::Vector3d p = a + (b - a) * (static_cast<double>(k) / n);
        if (!field->sample(p.x(), p.y(), p.z(), 0.0).allFinite() || !field->segment_clear(previous, p))
            return "the straight line is blocked near " + at_text(p) + " (" + no_water_reason(*field, p) +
                   ") and no way round was found within the lattice's window";
        previous = p;
    }
    return "the current beats the vehicle (speed " + detail::to_text(vehicle.speed) +
           " m/s) on the straight line and on every way round found within the lattice's window";
}
}  // namespace

std::vector<DroppedEdge> dropped_edges(const OperatingGraph& graph, const Eigen::MatrixX2d& edge_times,
                                       const Vehicle& vehicle, const CurrentField* field) {
    const int m = graph.n_edges();
    if (edge_times.rows() != m)
        detail::fail_argument("edge_times.shape[0]", edge_times.rows(), "must be the number of edges (" + std::to_string(m) + ")");
    std::vector<DroppedEdge> out;
    for (int k = 0; k < m; ++k)
        for (int c = 0; c < 2; ++c) {
            if (std::isfinite(edge_times(k, c))) continue;
            const int from = graph.edges()(k, c), to = graph.edges()(k, 1 - c);
            out.push_back({k, from, to, drop_reason(graph, from, to, vehicle, field)});
        }
    return out;
}

void RouteRequest::validate(const OperatingGraph& graph) const {
    const int n = graph.n_nodes(), m = graph.n_edges();
    if (start < 0 || start >= n) detail::fail_argument("start", start, "unknown node (the graph has " + std::to_string(n) + ")");
    if (target < 0 || target >= n)
        detail::fail_argument("target", target, "unknown node (the graph has " + std::to_string(n) + ")");
    if (!(budget >= 0.0) || !std::isfinite(budget)) detail::fail_argument("budget", budget, "must be non-negative and finite");
    if (edge_times.rows() != m)
        detail::fail_argument("edge_times.shape[0]", edge_times.rows(), "must be the number of edges (" + std::to_string(m) + ")");
    for (int k = 0; k < m; ++k)
        for (int c = 0; c < 2; ++c)
            if (std::isnan(edge_times(k, c)) || edge_times(k, c) < 0.0)
                detail::fail_argument("edge_times[" + std::to_string(k) + "][" + std::to_string(c) + "]", edge_times(k, c),
                                      "must be non-negative (inf: the direction cannot be flown)");
    for (int e : removed_edges)
        if (e < 0 || e >= m) detail::fail_argument("removed_edges", e, "unknown edge (the graph has " + std::to_string(m) + ")");
    for (int c : collected)
        if (c < 0 || c >= n) detail::fail_argument("collected", c, "unknown node (the graph has " + std::to_string(n) + ")");
}

RoutePlannerOptions::RoutePlannerOptions() {
    settings.foa.population = 20;
    settings.foa.iterations = 60;
    settings.nlopt.max_evaluations = static_cast<long>(settings.foa.population) * (settings.foa.iterations + 1);
}

void RoutePlannerOptions::validate() const {
    check_solver(solver, "route");
    make_optimizer(solver == "foa+ls" ? "foa" : solver, settings);  // checks the settings it uses
    if (local_search_rounds < 0)
        detail::fail_argument("local_search_rounds", local_search_rounds, "must be non-negative");
    if (kicks < 0) detail::fail_argument("kicks", kicks, "must be non-negative");
    if (memetic_iterations < 0)
        detail::fail_argument("memetic_iterations", memetic_iterations, "must be non-negative");
    if (restarts < 0) detail::fail_argument("restarts", restarts, "must be non-negative");
    if (threads < 1 || threads > 256) detail::fail_argument("threads", threads, "must lie in [1, 256]");
}

RoutePlanner::RoutePlanner(RoutePlannerOptions options) : options_(std::move(options)) { options_.validate(); }

Route RoutePlanner::plan(const OperatingGraph& graph, const RouteRequest& request) const {
    const auto clock_start = std::chrono::steady_clock::now();
    request.validate(graph);
    const RoutePlannerOptions& o = options_;
    Route out;
    out.budget = request.budget;
    out.solver = o.solver;
    out.seed = o.settings.foa.seed;
    auto finish = [&] {
        out.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_start).count();
        return out;
    };
    detail::RouteContext context(graph, request, o.objective);
    out.shortest_time = context.from_start()[static_cast<std::size_t>(request.target)];
    if (!(out.shortest_time <= request.budget * (1 + 1e-12))) {
        out.message = detail::no_route_message(request, out.shortest_time);
        out.cost = kInf;
        return finish();
    }

    const bool local_search = o.solver == "foa+ls";
    // settings.foa.time_limit bounds the whole call: every phase stops at the deadline with the
    // best route it has, and a later phase only ever replaces a route by a better one.
    const double limit = o.settings.foa.time_limit;
    const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_start).count(); };
    if (std::isfinite(limit)) {
        const auto deadline = clock_start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                std::chrono::duration<double>(limit));
        context.set_deadline(deadline);
    }
    const RouteProblem problem(context, local_search ? std::max(1, o.local_search_rounds) : 0);
    SolverSettings settings = o.settings;
    if (local_search) settings.foa.iterations = o.memetic_iterations;
    settings.foa.time_limit = std::max(limit - elapsed(), 1e-9);  // what is left of the call's
    if (local_search)
        settings.foa.callback = [&problem, user = settings.foa.callback](const IterationLog& log) {
            return !problem.finished() && (!user || user(log));
        };
    const Result r = make_optimizer(local_search ? "foa" : o.solver, settings)->solve(problem);
    detail::Walk best = problem.best();
    std::mutex progress_mutex;
    detail::Walk best_so_far;
    auto record = [&](const detail::Walk& w) {
        const std::lock_guard<std::mutex> lock(progress_mutex);
        if (out.progress.empty() || context.better(w, best_so_far)) {
            best_so_far = w;
            out.progress.push_back({elapsed(), w.score, w.time});
        }
    };
    record(best);
    if (local_search) {
        // Iterated local search: chains from the FOA's best and from the empty route, the kicks
        // shared between them, run by `threads` workers, the best chain's result kept (ties to
        // the first chain, so that the result does not depend on the threads).
        const int chains = std::max(1, std::min(o.restarts + 1, o.kicks));
        detail::Rng rng(o.settings.foa.seed ^ 0x5851f42d4c957f2dULL);
        std::vector<std::uint64_t> seeds(static_cast<std::size_t>(chains));
        for (auto& seed : seeds) seed = rng.next();
        std::vector<detail::Walk> results(static_cast<std::size_t>(chains));
        std::vector<char> done(static_cast<std::size_t>(chains), 0);
        std::atomic<int> next_chain{0};
        // The first chain whose route collects every reachable node ends the search: no later
        // chain starts, and none that ran beside it counts (so that threads do not change the
        // result).
        std::atomic<int> complete{context.collects_all(best) ? -1 : chains};
        auto work = [&](detail::RouteContext& local) {
            for (int c = next_chain++; c < complete && !local.expired(); c = next_chain++) {
                const auto sc = static_cast<std::size_t>(c);
                // Chains start from the FOA's best, then from the fastest walk through a node
                // drawn at random (a region of its own: greedy insertion from the start alone fills
                // the start's neighbourhood, and on clustered points no kick leaves it), filled
                // with a greed of their own (insertion by score / detour^greed: 0 takes the
                // highest scores wherever they are, which is what finds remote clusters of high
                // scores).
                constexpr double kGreed[] = {0.0, 0.5, 0.25, 1.0, 2.0};
                const double greed = c == 0 ? 1.0 : kGreed[(c - 1) % 5];
                detail::Walk w = best;
                if (c > 0) {
                    detail::Rng draw(seeds[sc] ^ 0x9e3779b97f4a7c15ULL);
                    const std::vector<int>& reachable = local.reachable();
                    w = local.walk_through(reachable[static_cast<std::size_t>(draw.index(reachable.size()))]);
                }
                local.perturb_and_improve(w, o.kicks / chains, seeds[sc], record, greed);
                if (local.collects_all(w)) {
                    int seen = complete.load();
                    while (c < seen && !complete.compare_exchange_weak(seen, c)) {}
                }
                results[sc] = std::move(w);
                done[sc] = 1;
            }
        };
        const int workers = std::min(o.threads, chains);
        std::vector<detail::RouteContext> copies(static_cast<std::size_t>(workers - 1), context);
        std::vector<std::thread> pool;
        for (auto& copy : copies) pool.emplace_back(work, std::ref(copy));
        work(context);
        for (auto& t : pool) t.join();
        for (std::size_t c = 0; c < results.size() && static_cast<int>(c) <= complete; ++c)
            if (done[c] && context.better(results[c], best)) best = results[c];
        // Recombination: what the best route shares with each of the best chains' routes (its
        // stops that the other route visits too, in its order) is searched again with a chain's
        // kicks. On OPLib up to 400 nodes (gen1, gen2; seeds 0-2), for 15 % more time, the
        // share at or above EA4OP's score rose from 69 to 72.3 of 90 on average; twice the
        // random chains gave as much for 80 % more time.
        if (!context.collects_all(best) && !context.expired()) {
            std::vector<const detail::Walk*> elite;
            for (std::size_t c = 0; c < results.size(); ++c)
                if (done[c] && !results[c].nodes.empty()) elite.push_back(&results[c]);
            std::stable_sort(elite.begin(), elite.end(),
                             [&](const detail::Walk* a, const detail::Walk* b) { return context.better(*a, *b); });
            elite.resize(std::min(elite.size(), kRecombined));
            std::vector<char> in_other(static_cast<std::size_t>(graph.n_nodes()), 0);
            for (std::size_t i = 0; i < elite.size() && !context.expired(); ++i) {
                const std::vector<int> best_stops = context.stops(best), other = context.stops(*elite[i]);
                for (int v : other) in_other[static_cast<std::size_t>(v)] = 1;
                std::vector<int> shared;
                for (std::size_t p = 0; p < best_stops.size(); ++p)
                    if (p == 0 || p + 1 == best_stops.size() || in_other[static_cast<std::size_t>(best_stops[p])])
                        shared.push_back(best_stops[p]);
                for (int v : other) in_other[static_cast<std::size_t>(v)] = 0;
                detail::Walk w;
                if (shared.size() + 2 >= best_stops.size() || !context.walk_through_stops(shared, w) ||
                    !(w.time <= request.budget * (1 + 1e-12)))
                    continue;  // (nearly) the best route itself, or not a walk (an edge twice)
                context.perturb_and_improve(w, o.kicks / chains, seeds[i] ^ 0x2545f4914f6cdd1dULL, record);
                if (context.better(w, best)) best = std::move(w);
            }
        }
    }

    if (o.objective != RouteObjective::Score) context.lengthen(best);

    out.status = RouteStatus::Feasible;
    out.solver_status = r.status;
    out.evaluations = r.evaluations;
    out.log = r.log;
    out.nodes = best.nodes;
    out.score = best.score;
    detail::set_route_legs(graph, request, out);
    out.cost = o.objective != RouteObjective::TimeFit ? -out.score : route_time_fit_cost(out.time, request.budget);
    return finish();
}

namespace detail {

std::string no_route_message(const RouteRequest& request, double shortest_time) {
    return std::isfinite(shortest_time)
               ? "the fastest path from node " + std::to_string(request.start) + " to node " +
                     std::to_string(request.target) + " takes " + detail::to_text(shortest_time) +
                     " s, more than the budget of " + detail::to_text(request.budget) + " s"
               : "node " + std::to_string(request.target) + " cannot be reached from node " +
                     std::to_string(request.start) + " on the usable edges";
}

void set_route_legs(const OperatingGraph& graph, const RouteRequest& request, Route& route) {
    route.expected_leg_times.clear();
    route.time = 0.0;
    for (std::size_t k = 0; k + 1 < route.nodes.size(); ++k) {
        const int a = route.nodes[k], b = route.nodes[k + 1];
        const int e = graph.edge_index(a, b);
        route.expected_leg_times.push_back(request.edge_times(e, graph.edges()(e, 0) == a ? 0 : 1));
        route.time += route.expected_leg_times.back();
    }
}

}  // namespace detail

Route plan_route(const OperatingGraph& graph, const RouteRequest& request, const RoutePlannerOptions& options) {
    return RoutePlanner(options).plan(graph, request);
}

std::string check_route(const OperatingGraph& graph, const RouteRequest& request, const std::vector<int>& nodes) {
    request.validate(graph);
    if (nodes.empty()) return "the route is empty";
    if (nodes.front() != request.start) return "the route does not start at node " + std::to_string(request.start);
    if (nodes.back() != request.target) return "the route does not end at node " + std::to_string(request.target);
    std::vector<char> used(static_cast<std::size_t>(graph.n_edges()), 0);
    for (int e : request.removed_edges) used[static_cast<std::size_t>(e)] = 2;
    double time = 0.0;
    for (std::size_t k = 0; k + 1 < nodes.size(); ++k) {
        const int a = nodes[k], b = nodes[k + 1];
        if (a < 0 || a >= graph.n_nodes() || b < 0 || b >= graph.n_nodes()) return "unknown node on the route";
        const int e = graph.edge_index(a, b);
        const std::string leg = std::to_string(a) + " -> " + std::to_string(b);
        if (e < 0) return "no edge " + leg;
        if (used[static_cast<std::size_t>(e)] == 2) return "edge " + leg + " is removed";
        if (used[static_cast<std::size_t>(e)] == 1) return "edge " + leg + " is used twice";
        used[static_cast<std::size_t>(e)] = 1;
        time += request.edge_times(e, graph.edges()(e, 0) == a ? 0 : 1);
    }
    if (!(time <= request.budget * (1 + 1e-9))) return "the route takes " + detail::to_text(time) + " s, over the budget";
    return "";
}

}  // namespace auvplan
