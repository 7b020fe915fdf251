#include "auvplan/reference_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <queue>
#include <vector>

#include "auvplan/detail/check.hpp"
#include "auvplan/kinematics.hpp"
#include "auvplan/vehicle.hpp"

namespace auvplan {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

/// Prices straight moves with the ground-speed rule; depth follows the straight leg's slope.
struct MovePricer {
    const CurrentField& field;
    double speed;
    double slope;       // dz per metre of horizontal travel
    double depth;       // the leg's mean depth, where the current is read (m)
    double spacing;     // lattice spacing h (m): sets how finely long moves are sampled
    int samples_per_h;
    bool gaps;          // the field has obstacles or land: moves are checked exactly too
    double clearance;   // and kept this far from them (m), away from the leg's ends
    Eigen::Vector2d start, goal;

    /// Time to go from a to b (horizontal points) leaving at t0; +inf when the current wins.
    /// open: the move is known to lie in open water (no obstacle or land tests needed).
    double time(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double t0, bool open = false) const {
        const Eigen::Vector2d delta = b - a;
        const double l = delta.norm();
        if (l == 0.0) return 0.0;
        const Eigen::Vector3d d = Eigen::Vector3d(delta.x(), delta.y(), slope * l).normalized();
        const double dl3 = std::sqrt(l * l + slope * slope * l * l);
        const int n = std::max(samples_per_h, static_cast<int>(std::ceil(l / spacing)) * samples_per_h);
        const bool check = gaps && !open;
        if (check) {
            const Eigen::Vector3d A(a.x(), a.y(), depth), B(b.x(), b.y(), depth);
            if (!field.segment_clear(A, B)) return kInf;  // through an obstacle
            const double near = 2.0 * clearance;
            if (clearance > 0.0 && (a - start).norm() > near && (a - goal).norm() > near && (b - start).norm() > near &&
                (b - goal).norm() > near) {
                const Eigen::Vector3d n(-delta.y() / l * clearance, delta.x() / l * clearance, 0.0);
                if (!field.segment_clear(A + n, B + n) || !field.segment_clear(A - n, B - n)) return kInf;
            }
        }
        const CurrentField& water = open ? field.unobstructed() : field;
        double t = t0;
        for (int k = 0; k < n; ++k) {
            const Eigen::Vector2d mid = a + delta * ((k + 0.5) / n);
            const double s = ground_speed(d, water.sample(mid.x(), mid.y(), depth, t), speed);
            if (!(s > 0.0)) return kInf;
            t += dl3 / n / s;
            if (check) {  // every piece's end too, as path evaluation reads the samples themselves
                const Eigen::Vector2d end = a + delta * (static_cast<double>(k + 1) / n);
                if (!field.sample(end.x(), end.y(), depth, t).allFinite()) return kInf;
            }
        }
        return t - t0;
    }
};

std::vector<std::pair<int, int>> stencil(int radius) {
    std::vector<std::pair<int, int>> moves;
    for (int i = -radius; i <= radius; ++i)
        for (int j = -radius; j <= radius; ++j)
            if ((i != 0 || j != 0) && std::gcd(std::abs(i), std::abs(j)) == 1) moves.emplace_back(i, j);
    return moves;
}
}  // namespace

namespace {
ReferencePath plan_once(const Eigen::Vector3d& start, const Eigen::Vector3d& goal, const CurrentField& field,
                        double speed, const ReferencePlannerOptions& options);
}  // namespace

void ReferencePlannerOptions::validate() const {
    // (grid_cells + 1)^2 nodes of 12 bytes and more: 4096 cells is about 200 MB.
    constexpr int kMaxCells = 4096;
    if (grid_cells < 4 || grid_cells > kMaxCells)
        detail::fail_argument("grid_cells", grid_cells, "must lie in [4, " + std::to_string(kMaxCells) + "]");
    if (stencil_radius < 1 || stencil_radius > 16)
        detail::fail_argument("stencil_radius", stencil_radius, "must lie in [1, 16]");
    detail::require_non_negative("window_margin", window_margin);
    detail::require_finite("start_time", start_time);
    if (samples_per_move < 1 || samples_per_move > 64)
        detail::fail_argument("samples_per_move", samples_per_move, "must lie in [1, 64]");
    if (relax_sweeps < 0) detail::fail_argument("relax_sweeps", relax_sweeps, "must be non-negative");
    detail::require_non_negative("clearance", clearance);
}

ReferencePath plan_reference_path(const Eigen::Vector3d& start, const Eigen::Vector3d& goal, const CurrentField& field,
                                  double speed, const ReferencePlannerOptions& options) {
    options.validate();
    ReferencePath out = plan_once(start, goal, field, speed, options);
    if (!out.reachable && options.clearance > 0.0 && field.has_gaps()) {  // no path keeps the clearance
        ReferencePlannerOptions tight = options;
        tight.clearance = 0.0;
        const long searched = out.lattice_nodes;
        out = plan_once(start, goal, field, speed, tight);
        out.lattice_nodes += searched;
    }
    return out;
}

namespace {
ReferencePath plan_once(const Eigen::Vector3d& start, const Eigen::Vector3d& goal, const CurrentField& field,
                        double speed, const ReferencePlannerOptions& options) {
    detail::require_positive("speed", speed);
    if (!start.allFinite()) detail::fail_argument("start", "non-finite", "must be finite");
    if (!goal.allFinite()) detail::fail_argument("goal", "non-finite", "must be finite");
    ReferencePath out;
    const Eigen::Vector2d s2 = start.head<2>(), g2 = goal.head<2>();
    const double L = (g2 - s2).norm();
    const Vehicle vehicle = Vehicle::unconstrained(speed);
    PathCostOptions eval_options;
    eval_options.start_time = options.start_time;
    auto finish = [&](Eigen::MatrixX3d points) {
        out.travel_time = evaluate_path(points, field, vehicle, eval_options).travel_time;
        out.reachable = std::isfinite(out.travel_time);
        out.points = std::move(points);
        out.message = out.reachable ? "" : "the current beats the vehicle on the path found";
        return out;
    };
    if (L == 0.0) {  // a purely vertical leg: the current does not change its time
        if ((goal - start).norm() == 0.0) detail::fail_argument("goal", "equal to start", "a leg needs two points");
        Eigen::MatrixX3d p(2, 3);
        p.row(0) = start.transpose();
        p.row(1) = goal.transpose();
        return finish(p);
    }

    // Lattice aligned on the start, covering the window.
    const double m = options.window_margin * L;
    const double xmin = std::min(s2.x(), g2.x()) - m, xmax = std::max(s2.x(), g2.x()) + m;
    const double ymin = std::min(s2.y(), g2.y()) - m, ymax = std::max(s2.y(), g2.y()) + m;
    const double h = std::max({xmax - xmin, ymax - ymin, L}) / options.grid_cells;
    const int i0 = static_cast<int>(std::floor((xmin - s2.x()) / h)), i1 = static_cast<int>(std::ceil((xmax - s2.x()) / h));
    const int j0 = static_cast<int>(std::floor((ymin - s2.y()) / h)), j1 = static_cast<int>(std::ceil((ymax - s2.y()) / h));
    const int nx = i1 - i0 + 1, ny = j1 - j0 + 1;
    out.lattice_nodes = static_cast<long>(nx) * ny;
    auto node_of = [&](int i, int j) { return (j - j0) * nx + (i - i0); };
    auto position = [&](int node) {
        return Eigen::Vector2d(s2.x() + (node % nx + i0) * h, s2.y() + (node / nx + j0) * h);
    };
    const MovePricer pricer{field, speed, (goal.z() - start.z()) / L, 0.5 * (start.z() + goal.z()), h,
                            options.samples_per_move, field.has_gaps(), options.clearance, s2, g2};
    const auto moves = stencil(options.stencil_radius);
    const double goal_reach = (options.stencil_radius + 1) * h;
    // Every move from a node (and its clearance offsets) lies within this box around it: where
    // the field vouches for the box, the node's moves skip the exact obstacle tests.
    const Eigen::Vector2d reach = Eigen::Vector2d::Constant(std::sqrt(2.0) * options.stencil_radius * h + options.clearance);

    std::vector<double> arrival(static_cast<std::size_t>(out.lattice_nodes), kInf);
    std::vector<int> previous(static_cast<std::size_t>(out.lattice_nodes), -1);
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
    const int source = node_of(0, 0);
    arrival[source] = options.start_time;
    queue.push({options.start_time, source});
    double best_goal = kInf;
    int best_last = -1;
    while (!queue.empty()) {
        const auto [t, a] = queue.top();
        queue.pop();
        if (t > arrival[a]) continue;
        if (t >= best_goal) break;  // nothing left can arrive earlier
        const Eigen::Vector2d pa = position(a);
        if ((pa - g2).norm() <= goal_reach) {
            const double tg = t + pricer.time(pa, g2, t);
            if (tg < best_goal) {
                best_goal = tg;
                best_last = a;
            }
        }
        const int ia = a % nx + i0, ja = a / nx + j0;
        const bool open = pricer.gaps && field.region_clear(pa - reach, pa + reach, pricer.depth, pricer.depth);
        for (const auto& [di, dj] : moves) {
            const int ib = ia + di, jb = ja + dj;
            if (ib < i0 || ib > i1 || jb < j0 || jb > j1) continue;
            const int b = node_of(ib, jb);
            const double tb = t + pricer.time(pa, position(b), t, open);
            if (tb < arrival[b]) {
                arrival[b] = tb;
                previous[b] = a;
                queue.push({tb, b});
            }
        }
    }
    if (best_last < 0) {
        out.travel_time = kInf;
        out.points.resize(0, 3);
        out.message = "no path within the window: the current beats the vehicle (speed " + detail::to_text(speed) +
                      " m/s) on every route from start to goal in [" + detail::to_text(xmin) + ", " +
                      detail::to_text(xmax) + "] x [" + detail::to_text(ymin) + ", " + detail::to_text(ymax) + "]";
        return out;
    }

    // Vertices and arrival times along the lattice path, goal last.
    std::vector<Eigen::Vector2d> v;
    std::vector<double> at;
    for (int n = best_last; n != -1; n = previous[n]) {
        v.push_back(position(n));
        at.push_back(arrival[n]);
    }
    std::reverse(v.begin(), v.end());
    std::reverse(at.begin(), at.end());
    v.front() = s2;
    if ((v.back() - g2).norm() > 0.0) {
        v.push_back(g2);
        at.push_back(best_goal);
    }

    const std::vector<Eigen::Vector2d> raw = v;  // kept for the fallback at the end

    // Shortcuts: replace a run of vertices by one straight move when that move reaches the run's
    // end no later (safe in a time-varying field too: arriving earlier never hurts, FIFO).
    const std::size_t lookahead = 48;
    for (int pass = 0; pass < 6; ++pass) {
        std::vector<Eigen::Vector2d> nv{v.front()};
        std::vector<double> nat{at.front()};
        std::size_t i = 0;
        while (i + 1 < v.size()) {
            std::size_t next = i + 1;
            double t_next = nat.back() + pricer.time(v[i], v[i + 1], nat.back());
            for (std::size_t j = std::min(v.size() - 1, i + lookahead); j > i + 1; --j) {
                const double tj = nat.back() + pricer.time(v[i], v[j], nat.back());
                if (tj <= at[j]) {
                    next = j;
                    t_next = tj;
                    break;
                }
            }
            nv.push_back(v[next]);
            nat.push_back(std::min(t_next, at[next]));
            i = next;
        }
        const bool changed = nv.size() != v.size();
        v = std::move(nv);
        at = std::move(nat);
        if (!changed) break;
    }

    const std::vector<Eigen::Vector2d> shortened = v;

    // Densify to about one vertex per lattice spacing, then relax the vertices off the lattice:
    // each interior vertex slides across the track to where its two moves are fastest (golden
    // section within ±h), sweep after sweep. This removes most of the heading quantisation.
    std::vector<Eigen::Vector2d> dv{v.front()};
    for (std::size_t k = 0; k + 1 < v.size(); ++k) {
        const int pieces = std::max(1, static_cast<int>(std::ceil((v[k + 1] - v[k]).norm() / h)));
        for (int q = 1; q <= pieces; ++q) dv.push_back(v[k] + (v[k + 1] - v[k]) * (static_cast<double>(q) / pieces));
    }
    v = std::move(dv);
    std::vector<double> tv(v.size(), options.start_time);
    auto retime = [&] {
        for (std::size_t k = 1; k < v.size(); ++k) tv[k] = tv[k - 1] + pricer.time(v[k - 1], v[k], tv[k - 1]);
    };
    retime();
    constexpr double kGolden = 0.6180339887498949;
    for (int sweep = 0; sweep < options.relax_sweeps && v.size() > 2; ++sweep) {
        double gained = 0.0;
        for (std::size_t k = 1; k + 1 < v.size(); ++k) {
            const Eigen::Vector2d chord = v[k + 1] - v[k - 1];
            if (chord.norm() == 0.0) continue;
            const Eigen::Vector2d normal = Eigen::Vector2d(-chord.y(), chord.x()).normalized();
            auto cost = [&](double delta) {
                const Eigen::Vector2d p = v[k] + delta * normal;
                const double t1 = pricer.time(v[k - 1], p, tv[k - 1]);
                return std::isfinite(t1) ? t1 + pricer.time(p, v[k + 1], tv[k - 1] + t1) : kInf;
            };
            const double current = cost(0.0);
            double a = -h, b = h;
            double c = b - kGolden * (b - a), d = a + kGolden * (b - a);
            double fc = cost(c), fd = cost(d);
            for (int it = 0; it < 16; ++it) {
                if (fc < fd) { b = d; d = c; fd = fc; c = b - kGolden * (b - a); fc = cost(c); }
                else { a = c; c = d; fc = fd; d = a + kGolden * (b - a); fd = cost(d); }
            }
            const double delta = fc < fd ? c : d, best = std::min(fc, fd);
            if (best < current) {
                v[k] += delta * normal;
                tv[k + 1] = tv[k - 1] + best;  // keeps later retiming consistent within the sweep
                tv[k] = tv[k - 1] + pricer.time(v[k - 1], v[k], tv[k - 1]);
                gained += current - best;
            }
        }
        retime();
        if (gained <= 1e-9 * (tv.back() - tv.front())) break;
    }

    // Depth in proportion to horizontal distance; samples_per_move points per vertex gap.
    auto to_points = [&](const std::vector<Eigen::Vector2d>& verts) {
        std::vector<double> cum{0.0};
        for (std::size_t k = 1; k < verts.size(); ++k) cum.push_back(cum.back() + (verts[k] - verts[k - 1]).norm());
        std::vector<Eigen::Vector3d> pts;
        for (std::size_t k = 0; k + 1 < verts.size(); ++k) {
            const int pieces = options.samples_per_move;
            for (int q = 0; q < pieces; ++q) {
                const double f = static_cast<double>(q) / pieces;
                const Eigen::Vector2d p = verts[k] + (verts[k + 1] - verts[k]) * f;
                const double along = cum[k] + (cum[k + 1] - cum[k]) * f;
                pts.emplace_back(p.x(), p.y(), start.z() + (goal.z() - start.z()) * along / cum.back());
            }
        }
        pts.push_back(goal);
        Eigen::MatrixX3d points(static_cast<Eigen::Index>(pts.size()), 3);
        for (std::size_t k = 0; k < pts.size(); ++k) points.row(static_cast<Eigen::Index>(k)) = pts[k].transpose();
        points.row(0) = start.transpose();
        return points;
    };
    // The moves were priced at the leg's mean depth, and the seabed is checked at points along
    // them: the path as sampled here (its own depths, other points) can still touch what a
    // move's test passed. Then the path before the relaxation, or before the shortcuts, serves.
    const ReferencePath relaxed = finish(to_points(v));
    if (relaxed.reachable || !field.has_gaps()) return relaxed;
    for (const auto* fallback : {&shortened, &raw}) {
        ReferencePath r = finish(to_points(*fallback));
        if (r.reachable) return r;
    }
    return relaxed;
}

}  // namespace

}  // namespace auvplan
