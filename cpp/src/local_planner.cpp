#include "auvplan/local_planner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "auvplan/detail/check.hpp"
#include "auvplan/detail/random.hpp"
#include "auvplan/error.hpp"
#include "auvplan/units.hpp"

namespace auvplan {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

/// A candidate decision vector with its evaluation on the output samples.
struct Candidate {
    Eigen::VectorXd x;
    PathEvaluation evaluation;
};

/// Ranks outcomes: reachable and within limits first (by time), then reachable (by cost), then
/// the rest (by cost). The penalised cost alone could prefer a slightly violating path.
bool better(const PathEvaluation& a, const PathEvaluation& b) {
    auto rank = [](const PathEvaluation& e) { return e.feasible ? 0 : (std::isfinite(e.travel_time) ? 1 : 2); };
    if (rank(a) != rank(b)) return rank(a) < rank(b);
    return rank(a) == 0 ? a.travel_time < b.travel_time : a.cost < b.cost;
}

bool better(const LocalPath& a, const LocalPath& b) {
    auto rank = [](const LocalPath& p) { return p.feasible ? 0 : (std::isfinite(p.travel_time) ? 1 : 2); };
    if (rank(a) != rank(b)) return rank(a) < rank(b);
    return rank(a) == 0 ? a.travel_time < b.travel_time : a.cost < b.cost;
}

/// Fields with land or obstacles: the lattice's cells along the window's longer side, and how
/// far (relative) the spline may trail the lattice path before more control points are tried.
constexpr int kObstacleGridCells = 128;
constexpr double kObstacleSlack = 0.003;

/// The lattice spacing the reference planner will use for this leg (its window over its cells).
double obstacle_spacing(const Eigen::Vector3d& start, const Eigen::Vector3d& goal, const ReferencePlannerOptions& r) {
    const Eigen::Vector2d d = (goal - start).head<2>().cwiseAbs();
    const double L = d.norm(), m = r.window_margin * L;
    return std::max({d.x() + 2 * m, d.y() + 2 * m, L}) / r.grid_cells;
}

/// A steady field with gaps as the lattice reference sees it: its current sampled on a regular
/// grid over the lattice's window (half the lattice spacing; NaN nodes are land, by the grid's
/// land rule), its obstacles' exact segment tests kept. Cheap to read where the field is dear
/// (analytic vortices under polygons); the fitted seed is then evaluated in the field itself.
class LatticeCopy final : public CurrentField {
public:
    LatticeCopy(const CurrentField& field, const Eigen::Vector3d& start, const Eigen::Vector3d& goal,
                const ReferencePlannerOptions& r)
        : field_(field), grid_(sample(field, start, goal, r)) {}
    using CurrentField::velocity;
    Velocity2 velocity(double x, double y, double z, double t) const override { return grid_.sample(x, y, z, t); }
    bool segment_clear(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const override {
        return field_.segment_clear(a, b);
    }
    bool has_gaps() const override { return true; }

private:
    static GridCurrentField sample(const CurrentField& f, const Eigen::Vector3d& start, const Eigen::Vector3d& goal,
                                   const ReferencePlannerOptions& r) {
        const Eigen::Vector2d s = start.head<2>(), g = goal.head<2>();
        const double L = (g - s).norm(), m = r.window_margin * L + 4.0 * obstacle_spacing(start, goal, r);
        const double h = 0.5 * obstacle_spacing(start, goal, r), depth = 0.5 * (start.z() + goal.z());
        const double x0 = std::min(s.x(), g.x()) - m, y0 = std::min(s.y(), g.y()) - m;
        const int nx = static_cast<int>(std::ceil((std::max(s.x(), g.x()) + m - x0) / h)) + 1;
        const int ny = static_cast<int>(std::ceil((std::max(s.y(), g.y()) + m - y0) / h)) + 1;
        Eigen::VectorXd xs(nx), ys(ny);
        for (int i = 0; i < nx; ++i) xs(i) = x0 + h * i;
        for (int j = 0; j < ny; ++j) ys(j) = y0 + h * j;
        Eigen::MatrixXd u(ny, nx), v(ny, nx);
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i) {
                const Velocity2 c = f.sample(xs(i), ys(j), depth, r.start_time);
                u(j, i) = c.x();
                v(j, i) = c.y();
            }
        return GridCurrentField(xs, ys, u, v, OutOfDomain::Error);
    }
    const CurrentField& field_;
    GridCurrentField grid_;
};

std::string describe_violations(const Violations& v) {
    std::string s;
    auto add = [&](const char* name, double value, const char* unit) {
        if (value > 0.0) s += std::string(s.empty() ? "" : ", ") + name + " by " + detail::to_text(value) + " " + unit;
    };
    add("surge v_x", v.surge, "m/s");
    add("sway v_y", v.sway, "m/s");
    add("pitch", v.pitch, "rad");
    add("yaw rate", v.yaw_rate, "rad/s");
    add("crab angle", v.crab, "rad");
    return s;
}

/// The per-iteration log of the search, with each best-so-far point's violations.
LocalPathLog make_log(const IterationLog& log, const LocalPathProblem& problem) {
    LocalPathLog out;
    out.iteration = log.iteration;
    out.evaluations = log.evaluations;
    out.best = log.best;
    out.mean = log.mean;
    out.q25 = log.q25;
    out.median = log.median;
    out.q75 = log.q75;
    out.worst = log.worst;
    PathCost c;
    for (std::size_t i = 0; i < log.size(); ++i) {
        if (i == 0 || !(log.best_x[i].size() == log.best_x[i - 1].size() && log.best_x[i] == log.best_x[i - 1]))
            c = problem.evaluate_cost(log.best_x[i]);
        out.travel_time.push_back(c.travel_time);
        out.surge.push_back(c.violations.surge);
        out.sway.push_back(c.violations.sway);
        out.pitch.push_back(c.violations.pitch);
        out.yaw_rate.push_back(c.violations.yaw_rate);
        out.crab.push_back(c.violations.crab);
        out.current.push_back(c.violations.current);
    }
    return out;
}
}  // namespace

std::string to_string(LocalPathStatus status) {
    switch (status) {
        case LocalPathStatus::Feasible: return "feasible";
        case LocalPathStatus::LimitsViolated: return "limits_violated";
        case LocalPathStatus::Unreachable: return "unreachable";
    }
    return "unknown";
}

LocalPathOptions::LocalPathOptions() {
    settings.foa.iterations = 100;  // the paper's Fig. 3
    settings.nlopt.max_evaluations = static_cast<long>(settings.foa.population) * (settings.foa.iterations + 1);
    // A coarse lattice: the seed needs the right side of each vortex, not the last second.
    reference.grid_cells = 32;
    reference.stencil_radius = 2;
    reference.relax_sweeps = 4;
    reference.window_margin = 0.6;
}

void LocalPathOptions::validate() const {
    make_optimizer(solver, settings);  // checks the name and the settings it uses
    problem.validate();
    if (reference_seed) reference.validate();
    if (!polish.empty()) {
        if (polish.rfind("nlopt:", 0) != 0)
            detail::fail_argument("polish", "'" + polish + "'", "must be '' or an 'nlopt:<ALGORITHM>' solver name");
        make_optimizer(polish, settings);
        if (polish_evaluations < 1)
            detail::fail_argument("polish_evaluations", polish_evaluations, "must be at least 1 (or polish = '')");
    }
    if (spread_candidates < 0) detail::fail_argument("spread_candidates", spread_candidates, "must be non-negative");
    if (initial_path.rows() == 1) detail::fail_argument("initial_path.shape[0]", 1, "needs 0 (none) or at least 2 points");
    if (!initial_path.allFinite()) detail::fail_argument("initial_path", "non-finite entry", "must be finite");
    if (output_samples < 2) detail::fail_argument("output_samples", output_samples, "must be at least 2");
}

LocalPathPlanner::LocalPathPlanner(LocalPathOptions options) : options_(std::move(options)) { options_.validate(); }

LocalPath LocalPathPlanner::plan(const Eigen::Vector3d& start, const Eigen::Vector3d& goal, const CurrentField& field,
                                 const Vehicle& vehicle) const {
    const auto clock_start = std::chrono::steady_clock::now();
    const LocalPathOptions& o = options_;
    const double t0 = o.problem.cost.start_time;
    if (field.policy() == OutOfDomain::Error && (t0 < field.time_begin() || t0 > field.time_end()))
        throw DomainError("the leg starts at t = " + detail::to_text(t0) + " s, outside the current data's times [" +
                          detail::to_text(field.time_begin()) + ", " + detail::to_text(field.time_end()) +
                          "] s (out_of_domain = 'clamp' holds the nearest snapshot instead)");
    LocalPath first = search(o, start, goal, field, vehicle);
    // Open water (the straight leg is clear and the search found a feasible path): done, as fast
    // as ever.
    if (!field.has_gaps() || !o.reference_seed || (std::isfinite(first.straight_time) && first.feasible)) {
        first.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_start).count();
        return first;
    }
    // Land or obstacles in the way: the way around comes from the lattice, searched finely enough
    // for the passages and kept clear of the obstacles by about a cell, so that the smoother
    // B-spline fitted to it does not cut a corner into them. A spline of 8 control points may
    // still be too stiff for a winding passage: more are tried while the result trails the
    // lattice path. The first search's answer stays in the running.
    LocalPathOptions g = o;
    g.reference.grid_cells = std::max(o.reference.grid_cells, kObstacleGridCells);
    g.reference.stencil_radius = std::max(o.reference.stencil_radius, 3);
    g.reference.relax_sweeps = std::max(o.reference.relax_sweeps, 10);
    g.reference.clearance = std::max(o.reference.clearance, 0.75 * obstacle_spacing(start, goal, g.reference));
    // The lattice reads the current many times over: on a steady field it reads a copy sampled
    // on a grid of half its spacing instead (the obstacles themselves stay exact).
    std::unique_ptr<LatticeCopy> copy;
    if (field.is_steady()) copy = std::make_unique<LatticeCopy>(field, start, goal, g.reference);
    LocalPath best = search(g, start, goal, field, vehicle, copy.get());
    long evaluations = first.evaluations + best.evaluations;
    if (better(first, best)) best = std::move(first);
    for (int factor : {2, 3}) {
        const bool trails = !best.feasible || !(best.travel_time <= best.reference_time * (1.0 + kObstacleSlack));
        if (!trails || !std::isfinite(best.reference_time)) break;
        LocalPathOptions more = g;
        more.problem.control_points = o.problem.control_points * factor;
        if (std::isfinite(best.travel_time)) more.initial_path = best.points;
        LocalPath next = search(more, start, goal, field, vehicle, copy.get());
        evaluations += next.evaluations;
        if (better(next, best)) best = std::move(next);
    }
    best.evaluations = evaluations;
    best.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_start).count();
    return best;
}

LocalPath LocalPathPlanner::search(const LocalPathOptions& o, const Eigen::Vector3d& start, const Eigen::Vector3d& goal,
                                   const CurrentField& field, const Vehicle& vehicle, const CurrentField* lattice_field) {
    const CurrentField& lattice = lattice_field ? *lattice_field : field;
    const LocalPathProblem problem(start, goal, field, vehicle, o.problem);
    const int d = problem.dimension();
    LocalPath out;
    out.seed = o.settings.foa.seed;
    out.solver = o.solver;
    out.reference_time = std::nan("");

    auto evaluate = [&](const Eigen::VectorXd& x) {
        ++out.evaluations;
        return evaluate_path(problem.path(x, o.output_samples), field, vehicle, o.problem.cost);
    };

    // Seeds: the straight leg, the previous path and the reference path.
    std::vector<Candidate> finalists;
    const Eigen::VectorXd straight = problem.straight();
    finalists.push_back({straight, evaluate(straight)});
    out.straight_time = finalists.back().evaluation.travel_time;
    if (o.initial_path.rows() >= 2) {
        const Eigen::VectorXd warm = problem.fit(o.initial_path);
        finalists.push_back({warm, evaluate(warm)});
    }
    auto reachable_seed = [&] {
        return std::any_of(finalists.begin(), finalists.end(),
                           [](const Candidate& c) { return std::isfinite(c.evaluation.travel_time); });
    };
    std::string reference_message;
    if (o.reference_seed) {
        // Where the current beats the vehicle, a coarse lattice may miss the narrow cone of
        // headings that gets through, or its path may not survive the fit: refine the lattice
        // (up to twice) while no seed is reachable. Elsewhere the coarse one is enough.
        ReferencePlannerOptions ro = o.reference;
        ro.start_time = o.problem.cost.start_time;
        const bool had_reachable = reachable_seed();
        // Refined lattices are dear where every move is checked against obstacles: one level there.
        const int levels = field.has_gaps() ? 2 : 3;
        for (int level = 0; level < levels; ++level) {
            ReferencePath ref = plan_reference_path(start, goal, lattice, vehicle.speed, ro);
            if (lattice_field && ref.reachable) {  // its time in the exact field, not the lattice's copy
                PathCostOptions exact;
                exact.start_time = ro.start_time;
                ref.travel_time = evaluate_path(ref.points, field, Vehicle::unconstrained(vehicle.speed), exact).travel_time;
                ref.reachable = std::isfinite(ref.travel_time);
            }
            out.reference_time = ref.travel_time;
            reference_message = ref.reachable ? "" : ref.message;
            if (ref.reachable) {
                const Eigen::VectorXd fitted = problem.fit(ref.points);
                finalists.push_back({fitted, evaluate(fitted)});
            }
            if (had_reachable || reachable_seed()) break;
            ro.grid_cells *= 2;
            ro.stencil_radius = std::min(ro.stencil_radius + 1, 4);
            ro.relax_sweeps *= 2;
        }
    }

    // Blends between the straight leg and each curved seed: where the vehicle's limits forbid
    // the seed's turns, a milder version of its shape often keeps most of its gain.
    for (std::size_t k = 1, seeds = finalists.size(); k < seeds; ++k) {
        if (!std::isfinite(finalists[k].evaluation.travel_time)) continue;
        for (double f : {0.25, 0.5, 0.75}) {
            const Eigen::VectorXd blend = straight + f * (finalists[k].x - straight);
            finalists.push_back({blend, evaluate(blend)});
        }
    }

    // The best seed leads; then the other seeds, cross-track bulges of the straight leg and
    // jittered copies of the best seed. The FOA draws the rest of its population uniformly.
    std::stable_sort(finalists.begin(), finalists.end(),
                     [](const Candidate& a, const Candidate& b) { return better(a.evaluation, b.evaluation); });
    std::vector<Eigen::VectorXd> initial;
    for (const auto& c : finalists) initial.push_back(c.x);
    const Eigen::VectorXd lb = problem.lower_bounds(), ub = problem.upper_bounds();
    const int n = o.problem.control_points, per_point = d / n;
    for (int k = 0; k < o.spread_candidates; ++k) {
        // Amplitudes ±1/3, ±2/3, ±1 of the window's half-width, ...
        const double amplitude = (k % 2 == 0 ? 1.0 : -1.0) * ((k / 2) % 3 + 1) / 3.0 * ub(1);
        Eigen::VectorXd x = straight;
        for (int i = 0; i < n; ++i) x(per_point * i + 1) = amplitude * std::sin(units::kPi * (i + 1.0) / (n + 1.0));
        initial.push_back(x.cwiseMax(lb).cwiseMin(ub));
    }
    detail::Rng jitter(o.settings.foa.seed ^ 0x9e3779b97f4a7c15ULL);
    for (int k = 0; k < o.spread_candidates; ++k) {
        Eigen::VectorXd x = initial.front();
        for (int j = 0; j < d; ++j) x(j) += 0.05 * (ub(j) - lb(j)) * (jitter.uniform01() - 0.5);
        initial.push_back(x.cwiseMax(lb).cwiseMin(ub));
    }

    SolverSettings settings = o.settings;
    const int rows = std::min<int>(static_cast<int>(initial.size()), settings.foa.population);
    settings.foa.initial_population.resize(rows, d);
    for (int r = 0; r < rows; ++r) settings.foa.initial_population.row(r) = initial[static_cast<std::size_t>(r)].transpose();
    settings.nlopt.initial_point = initial.front();
    const Result result = make_optimizer(o.solver, settings)->solve(problem);
    out.solver_status = result.status;
    out.evaluations += result.evaluations;
    out.log = make_log(result.log, problem);
    finalists.push_back({result.x, evaluate(result.x)});

    if (!o.polish.empty() && result.status != Status::TimeLimit) {
        SolverSettings polish = o.settings;
        polish.nlopt.max_evaluations = o.polish_evaluations;
        polish.nlopt.initial_point = result.x;
        polish.nlopt.callback = nullptr;
        const Result polished = make_optimizer(o.polish, polish)->solve(problem);
        out.evaluations += polished.evaluations;
        finalists.push_back({polished.x, evaluate(polished.x)});
    }

    const auto best = std::min_element(finalists.begin(), finalists.end(), [](const Candidate& a, const Candidate& b) {
        return better(a.evaluation, b.evaluation);
    });
    PathEvaluation& e = best->evaluation;
    out.x = best->x;
    out.control_points = problem.control_points(best->x);
    out.points = e.states.position;
    out.travel_time = e.travel_time;
    out.cost = e.cost;
    out.length = e.length;
    out.violations = e.violations;
    out.feasible = e.feasible;
    out.states = std::move(e.states);
    if (out.feasible) {
        out.status = LocalPathStatus::Feasible;
    } else if (std::isfinite(out.travel_time)) {
        out.status = LocalPathStatus::LimitsViolated;
        out.message = "the best path found breaks the vehicle's limits: " + describe_violations(out.violations);
    } else if (e.crosses_no_data()) {
        out.status = LocalPathStatus::Unreachable;
        const bool past_times = e.no_data_time > field.time_end() || e.no_data_time < field.time_begin();
        if (past_times && field.policy() == OutOfDomain::Error)
            throw DomainError("the leg runs past the current data's times: its best path reaches t = " +
                              detail::to_text(e.no_data_time) + " s at (x = " + detail::to_text(e.no_data_at.x()) +
                              ", y = " + detail::to_text(e.no_data_at.y()) + ") but the data cover t in [" +
                              detail::to_text(field.time_begin()) + ", " + detail::to_text(field.time_end()) +
                              "] s (out_of_domain = 'clamp' holds the nearest snapshot instead)");
        out.message = "no path found that stays in the water: the best one crosses land or has no data at (x = " +
                      detail::to_text(e.no_data_at.x()) + ", y = " + detail::to_text(e.no_data_at.y()) + ")";
    } else {
        out.status = LocalPathStatus::Unreachable;
        out.message = reference_message.empty()
                          ? "no reachable path found: on every candidate the current beats the vehicle (speed " +
                                detail::to_text(vehicle.speed) + " m/s) somewhere, by up to " +
                                detail::to_text(out.violations.current) + " m/s on the best one"
                          : reference_message;
    }
    return out;
}

LocalPath plan_local_path(const Eigen::Vector3d& start, const Eigen::Vector3d& goal, const CurrentField& field,
                          const Vehicle& vehicle, const LocalPathOptions& options) {
    return LocalPathPlanner(options).plan(start, goal, field, vehicle);
}

}  // namespace auvplan
