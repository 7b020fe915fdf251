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
#include "auvplan/obstacles.hpp"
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

/// A steady field with gaps as the lattice sees it: its current (NaN where it has none) sampled
/// on a regular grid, its obstacles' exact segment tests kept.
class LatticeCopy final : public CurrentField {
public:
    LatticeCopy(const CurrentField& field, std::shared_ptr<const GridCurrentField> grid)
        : field_(field), grid_(std::move(grid)) {}
    using CurrentField::velocity;
    Velocity2 velocity(double x, double y, double z, double t) const override { return grid_->sample(x, y, z, t); }
    bool segment_clear(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const override {
        return field_.segment_clear(a, b);
    }
    bool has_gaps() const override { return true; }

private:
    const CurrentField& field_;
    std::shared_ptr<const GridCurrentField> grid_;
};

/// The global stage (land, obstacles, or a first search that trails its coarse lattice): the
/// lattice's cells along the window's longer side; how far (relative) the spline may trail the
/// lattice path before more control points are tried; and how far the first search may trail
/// its coarse lattice path in open water before the global stage is run (the coarse path's
/// heading error costs it a few per cent, so a spline behind it is in the wrong place).
constexpr int kGlobalGridCells = 128;
constexpr double kGlobalSlack = 0.003;
constexpr double kTrappedSlack = 0.002;

/// The lattice spacing the reference planner will use for this leg (its window over its cells).
double lattice_spacing(const Eigen::Vector3d& start, const Eigen::Vector3d& goal, const ReferencePlannerOptions& r) {
    const Eigen::Vector2d d = (goal - start).head<2>().cwiseAbs();
    const double L = d.norm(), m = r.window_margin * L;
    return std::max({d.x() + 2 * m, d.y() + 2 * m, L}) / r.grid_cells;
}

/// The current of `f` sampled on a regular grid of spacing h over [lo, hi] at depth z (clamped
/// beyond it: only the final, exact timing of a path decides).
std::shared_ptr<const GridCurrentField> sampled_copy(const CurrentField& f, const Eigen::Vector2d& lo,
                                                     const Eigen::Vector2d& hi, double h, double z, double t,
                                                     OutOfDomain policy) {
    const int nx = static_cast<int>(std::ceil((hi.x() - lo.x()) / h)) + 1;
    const int ny = static_cast<int>(std::ceil((hi.y() - lo.y()) / h)) + 1;
    Eigen::VectorXd xs(nx), ys(ny);
    for (int i = 0; i < nx; ++i) xs(i) = lo.x() + h * i;
    for (int j = 0; j < ny; ++j) ys(j) = lo.y() + h * j;
    Eigen::MatrixXd u(ny, nx), v(ny, nx);
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            const Velocity2 c = f.sample(xs(i), ys(j), z, t);
            u(j, i) = c.x();
            v(j, i) = c.y();
        }
    return std::make_shared<GridCurrentField>(xs, ys, u, v, policy);
}

/// A lattice path searched on a copy of the field, with its time in the field itself (which decides).
ReferencePath timed_in(const CurrentField& field, const CurrentField& lattice, ReferencePath ref, double speed,
                       double start_time) {
    if (&lattice != &field && ref.reachable) {
        PathCostOptions exact;
        exact.start_time = start_time;
        ref.travel_time = evaluate_path(ref.points, field, Vehicle::unconstrained(speed), exact).travel_time;
        ref.reachable = std::isfinite(ref.travel_time);
    }
    return ref;
}

/// The box holding both the optimiser's window and the global lattice's, with a margin.
void search_window(const Eigen::Vector3d& start, const Eigen::Vector3d& goal, const LocalPathProblemOptions& p,
                   const ReferencePlannerOptions& r, Eigen::Vector2d& lo, Eigen::Vector2d& hi) {
    const Eigen::Vector2d s = start.head<2>(), g = goal.head<2>();
    const double L = (g - s).norm(), pad = 4.0 * lattice_spacing(start, goal, r);
    const Eigen::Vector2d e = (g - s) / L, n(-e.y(), e.x());
    lo = s.cwiseMin(g) - Eigen::Vector2d::Constant(r.window_margin * L + pad);
    hi = s.cwiseMax(g) + Eigen::Vector2d::Constant(r.window_margin * L + pad);
    for (double a : {-p.along_margin, 1.0 + p.along_margin})
        for (double c : {-p.cross_margin, p.cross_margin}) {
            const Eigen::Vector2d corner = s + a * L * e + c * L * n;
            lo = lo.cwiseMin(corner - Eigen::Vector2d::Constant(pad));
            hi = hi.cwiseMax(corner + Eigen::Vector2d::Constant(pad));
        }
}

/// True for fields whose lookup is cheap already (a copy would only add an approximation).
bool cheap_to_read(const CurrentField* f) {
    return dynamic_cast<const GridCurrentField*>(f) || dynamic_cast<const UniformCurrentField*>(f);
}

/// What the searches read. A steady current that is dear to read (analytic vortices: most of a
/// search's time), with or without obstacles over it, becomes a copy of the current sampled at
/// half the global lattice's spacing (the obstacles kept, exact): the lattice and the optimiser
/// read that model, and every finalist is then timed in the field itself, which decides. Other
/// steady fields with gaps give the lattice a sampled copy of themselves (land as NaN nodes,
/// obstacle segments exact); everything else is read as it is. Without gaps, only the global
/// stage reads a model: the first search reads the field as it always did.
struct SearchFields {
    std::shared_ptr<const CurrentField> model;    ///< null: the field itself
    std::shared_ptr<const CurrentField> lattice;  ///< null: the model

    SearchFields(const CurrentField& field, const Eigen::Vector3d& start, const Eigen::Vector3d& goal,
                 const LocalPathProblemOptions& p, ReferencePlannerOptions r, bool global_stage) {
        if (!field.is_steady() || (goal - start).head<2>().norm() == 0.0) return;
        if (!field.has_gaps() && (!global_stage || cheap_to_read(&field))) return;
        r.grid_cells = std::max(r.grid_cells, kGlobalGridCells);
        Eigen::Vector2d lo, hi;
        search_window(start, goal, p, r, lo, hi);
        const double h = 0.5 * lattice_spacing(start, goal, r), z = 0.5 * (start.z() + goal.z());
        auto copy = [&](const CurrentField& f, OutOfDomain policy) {
            return sampled_copy(f, lo, hi, h, z, p.cost.start_time, policy);
        };
        const auto* obstructed = dynamic_cast<const ObstructedField*>(&field);
        const CurrentField* current = obstructed ? obstructed->field().get() : nullptr;
        if (!field.has_gaps()) {
            model = copy(field, OutOfDomain::Clamp);
        } else if (current && current->is_steady() && !current->has_gaps() && !cheap_to_read(current)) {
            model = std::make_shared<ObstructedField>(copy(*current, OutOfDomain::Clamp), obstructed->obstacles());
        } else {
            lattice = std::make_shared<LatticeCopy>(field, copy(field, OutOfDomain::Error));
        }
    }
};

/// The path with each vertex slid across the track away from the obstacles: to `clearance` from
/// the nearer side where the passage is wide enough, to its middle where it is narrower (as
/// seen along the vertex's normal, tested at points every clearance / 8). Segments that the
/// slide would make cross something keep their original ends. A seed that the smoother spline
/// can follow through a narrow passage and round a corner without cutting into the obstacle.
Eigen::MatrixX3d pushed_off(const Eigen::MatrixX3d& path, const CurrentField& field, double clearance, double t) {
    const Eigen::Index n = path.rows();
    Eigen::MatrixX3d out = path;
    if (n < 3 || !(clearance > 0.0)) return out;
    auto free_at = [&](const Eigen::Vector3d& p) { return field.sample(p.x(), p.y(), p.z(), t).allFinite(); };
    const double step = clearance / 8.0;
    // Free distance from p along direction d, up to `reach` (the last free step, then bisected).
    auto free_run = [&](const Eigen::Vector3d& p, const Eigen::Vector3d& d, double reach) {
        double s = 0.0;
        while (s < reach && free_at(p + (s + step) * d)) s += step;
        if (s >= reach) return reach;
        double lo = s, hi = s + step;
        for (int it = 0; it < 6; ++it) {
            const double mid = 0.5 * (lo + hi);
            (free_at(p + mid * d) ? lo : hi) = mid;
        }
        return lo;
    };
    for (Eigen::Index k = 1; k + 1 < n; ++k) {
        const Eigen::Vector3d v = path.row(k).transpose();
        const Eigen::Vector2d chord = (path.row(k + 1) - path.row(k - 1)).head<2>().transpose();
        if (chord.norm() == 0.0) continue;
        const Eigen::Vector3d normal(-chord.y() / chord.norm(), chord.x() / chord.norm(), 0.0);
        const double up = free_run(v, normal, 2.0 * clearance), down = free_run(v, -normal, 2.0 * clearance);
        double shift = 0.0;
        if (up + down < 2.0 * clearance) shift = 0.5 * (up - down);  // a narrow passage: its middle
        else if (down < clearance) shift = clearance - down;
        else if (up < clearance) shift = -(clearance - up);
        out.row(k) = (v + shift * normal).transpose();
    }
    // Where a slid segment crosses something, both its ends go back (the original path is clear).
    for (int pass = 0; pass < 4; ++pass) {
        bool reverted = false;
        for (Eigen::Index k = 0; k + 1 < n; ++k) {
            const Eigen::Vector3d a = out.row(k).transpose(), b = out.row(k + 1).transpose();
            if (free_at(a) && free_at(b) && field.segment_clear(a, b)) continue;
            if (out.row(k) == path.row(k) && out.row(k + 1) == path.row(k + 1)) continue;
            out.row(k) = path.row(k);
            out.row(k + 1) = path.row(k + 1);
            reverted = true;
        }
        if (!reverted) break;
    }
    return out;
}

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
    check_solver(solver, "local_path");
    make_optimizer(solver, settings);  // checks the settings it uses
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
    if (output_samples < 2 || output_samples > 1000000)
        detail::fail_argument("output_samples", output_samples, "must lie in [2, 1000000]");
}

LocalPathPlanner::LocalPathPlanner(LocalPathOptions options) : options_(std::move(options)) { options_.validate(); }

namespace {
/// Where one search reads the current (see SearchFields) and the global stage's paths, if any.
struct SearchInput {
    const CurrentField* model = nullptr;    ///< what the optimiser reads (null: the field)
    const CurrentField* lattice = nullptr;  ///< what the coarse lattice seed reads (null: the model)
    const std::vector<ReferencePath>* global = nullptr;  ///< seeds instead of the coarse lattice
};

/// One search with these options: seeds (the straight leg, the previous path, the coarse lattice
/// path or the global stage's), the solver, the polish; every finalist timed in the field.
LocalPath search(const LocalPathOptions& o, const Eigen::Vector3d& start, const Eigen::Vector3d& goal,
                 const CurrentField& field, const Vehicle& vehicle, const SearchInput& in) {
    const CurrentField& model = in.model ? *in.model : field;
    const CurrentField& lattice = in.lattice ? *in.lattice : model;
    const LocalPathProblem problem(start, goal, model, vehicle, o.problem);
    const int d = problem.dimension();
    LocalPath out;
    out.seed = o.settings.foa.seed;
    out.solver = o.solver;
    out.reference_time = std::nan("");

    auto evaluate_in = [&](const Eigen::VectorXd& x, const CurrentField& f) {
        ++out.evaluations;
        return evaluate_path(problem.path(x, o.output_samples), f, vehicle, o.problem.cost);
    };
    auto evaluate = [&](const Eigen::VectorXd& x) { return evaluate_in(x, model); };

    // Seeds: the straight leg, the previous path and the reference path(s).
    std::vector<Candidate> finalists;
    const Eigen::VectorXd straight = problem.straight();
    finalists.push_back({straight, evaluate(straight)});
    if (o.initial_path.rows() >= 2) {
        const Eigen::VectorXd warm = problem.fit(o.initial_path);
        finalists.push_back({warm, evaluate(warm)});
    }
    auto reachable_seed = [&] {
        return std::any_of(finalists.begin(), finalists.end(),
                           [](const Candidate& c) { return std::isfinite(c.evaluation.travel_time); });
    };
    std::string reference_message;
    if (in.global) {
        for (const ReferencePath& ref : *in.global) {
            if (!ref.reachable) continue;
            if (!(ref.travel_time >= out.reference_time)) out.reference_time = ref.travel_time;
            const Eigen::VectorXd fitted = problem.fit(ref.points);
            finalists.push_back({fitted, evaluate(fitted)});
        }
    } else if (o.reference_seed) {
        // Where the current beats the vehicle, a coarse lattice may miss the narrow cone of
        // headings that gets through, or its path may not survive the fit: refine the lattice
        // (up to twice) while no seed is reachable. Elsewhere the coarse one is enough. Where
        // land or obstacles may be in the way the global stage follows instead.
        ReferencePlannerOptions ro = o.reference;
        ro.start_time = o.problem.cost.start_time;
        const bool had_reachable = reachable_seed();
        const int levels = field.has_gaps() ? 1 : 3;
        for (int level = 0; level < levels; ++level) {
            const ReferencePath ref = timed_in(field, lattice, plan_reference_path(start, goal, lattice, vehicle.speed, ro),
                                               vehicle.speed, ro.start_time);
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

    // The field decides: on a model, every finalist (the straight leg first) is timed again.
    if (&model != &field)
        for (Candidate& c : finalists) c.evaluation = evaluate_in(c.x, field);
    for (const Candidate& c : finalists)
        if (c.x == straight) {
            out.straight_time = c.evaluation.travel_time;
            break;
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
            throw DataTimesError("the leg runs past the current data's times: its best path reaches t = " +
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
}  // namespace

LocalPath LocalPathPlanner::plan(const Eigen::Vector3d& start, const Eigen::Vector3d& goal, const CurrentField& field,
                                 const Vehicle& vehicle) const {
    const auto clock_start = std::chrono::steady_clock::now();
    const LocalPathOptions& o = options_;
    const double t0 = o.problem.cost.start_time;
    if (field.policy() == OutOfDomain::Error && (t0 < field.time_begin() || t0 > field.time_end()))
        throw DomainError("the leg starts at t = " + detail::to_text(t0) + " s, outside the current data's times [" +
                          detail::to_text(field.time_begin()) + ", " + detail::to_text(field.time_end()) +
                          "] s (out_of_domain = 'clamp' holds the nearest snapshot instead)");
    auto finish = [&](LocalPath p) {
        p.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_start).count();
        return p;
    };
    const SearchFields fields(field, start, goal, o.problem, o.reference, false);
    SearchInput in{fields.model.get(), fields.lattice.get(), nullptr};
    // Where the straight leg itself crosses land or an obstacle the first search (the straight
    // leg and the coarse lattice) cannot be the answer: the global stage starts at once, with
    // the straight leg still in its population.
    bool straight_blocked = false;
    if (field.has_gaps() && o.reference_seed) {
        const LocalPathProblem problem(start, goal, field, vehicle, o.problem);
        straight_blocked = !std::isfinite(
            evaluate_path(problem.path(problem.straight(), o.output_samples), field, vehicle, o.problem.cost).travel_time);
    }
    LocalPath first;
    if (!straight_blocked) {
        first = search(o, start, goal, field, vehicle, in);
        // Done when the straight leg can be flown and the search found a feasible path no slower
        // than its coarse lattice path: open water, as fast as ever. Otherwise obstacles or a
        // current barrier may be in the way, and the global stage looks for the right way around.
        if (!o.reference_seed || (first.feasible && std::isfinite(first.straight_time) &&
                                  !(first.travel_time > first.reference_time * (1.0 + kTrappedSlack))))
            return finish(std::move(first));
    }

    // The global stage: a lattice fine enough for the passages finds the way around, hugging
    // the obstacles (the fastest way, through the narrowest passages); the same path slid away
    // from them by three clearances (pushed_off) gives seeds whose smoother B-spline does not cut
    // a corner into them. All seed the optimiser; a spline of 8 control points may still be too
    // stiff for a winding passage, so 16 and then 32 are tried while the result trails the
    // lattice. The first search's answer stays in the running.
    LocalPathOptions g = o;
    ReferencePlannerOptions& r = g.reference;
    r.grid_cells = std::max(r.grid_cells, kGlobalGridCells);
    r.stencil_radius = std::max(r.stencil_radius, 3);
    r.relax_sweeps = std::max(r.relax_sweeps, 10);
    r.start_time = t0;
    std::unique_ptr<SearchFields> open_water;  // the model of a field without gaps, for this stage only
    if (!field.has_gaps()) open_water = std::make_unique<SearchFields>(field, start, goal, o.problem, o.reference, true);
    const SearchFields& global_fields = open_water ? *open_water : fields;
    in = {global_fields.model.get(), global_fields.lattice.get(), nullptr};
    const CurrentField& lattice = in.lattice ? *in.lattice : in.model ? *in.model : field;
    auto timed = [&](ReferencePath ref) { return timed_in(field, lattice, std::move(ref), vehicle.speed, t0); };
    std::vector<ReferencePath> global;
    r.clearance = o.reference.clearance;
    global.push_back(timed(plan_reference_path(start, goal, lattice, vehicle.speed, r)));
    if (field.has_gaps() && global.front().reachable) {
        for (double c : {0.75, 0.3, 0.1}) {
            ReferencePath pushed = global.front();
            pushed.points = pushed_off(pushed.points, lattice, c * lattice_spacing(start, goal, r), t0);
            global.push_back(timed(std::move(pushed)));
        }
    }
    in.global = &global;
    LocalPath best = search(g, start, goal, field, vehicle, in);
    const double global_time = best.reference_time;
    long evaluations = first.evaluations + best.evaluations;
    if (!straight_blocked && better(first, best)) best = std::move(first);
    best.reference_time = global_time;
    for (int factor : {2, 4}) {
        const bool trails = !best.feasible || !(best.travel_time <= best.reference_time * (1.0 + kGlobalSlack));
        if (!trails || !std::isfinite(best.reference_time)) break;
        LocalPathOptions more = g;
        more.problem.control_points = o.problem.control_points * factor;
        if (std::isfinite(best.travel_time)) more.initial_path = best.points;
        LocalPath next = search(more, start, goal, field, vehicle, in);
        evaluations += next.evaluations;
        if (better(next, best)) best = std::move(next);
    }
    best.evaluations = evaluations;
    return finish(std::move(best));
}

LocalPath plan_local_path(const Eigen::Vector3d& start, const Eigen::Vector3d& goal, const CurrentField& field,
                          const Vehicle& vehicle, const LocalPathOptions& options) {
    return LocalPathPlanner(options).plan(start, goal, field, vehicle);
}

}  // namespace auvplan
