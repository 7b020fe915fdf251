#include "auvplan/kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "auvplan/detail/check.hpp"
#include "auvplan/units.hpp"

namespace auvplan {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

/// Speed floor (fraction of V) standing in for the ground speed on unreachable segments, so
/// that the cost stays finite and ordered for the optimisers.
constexpr double kUnreachableSpeedFraction = 0.05;

/// How far the current beats the vehicle on track direction d: 0 when reachable.
double current_shortfall(const Eigen::Vector3d& d, const Velocity2& c, double speed) {
    const double cd = c.x() * d.x() + c.y() * d.y();
    const double cperp2 = std::max(0.0, c.squaredNorm() - cd * cd);
    const double disc = speed * speed - cperp2;
    if (disc < 0.0) return std::sqrt(cperp2) - speed + std::max(0.0, -cd);
    return std::max(0.0, -(cd + std::sqrt(disc)));
}

[[noreturn, gnu::cold, gnu::noinline]] void fail_repeated_sample(Eigen::Index k) {
    detail::fail_argument("points[" + std::to_string(k + 1) + "]", "a repeat of points[" + std::to_string(k) + "]",
                          "consecutive samples must differ");
}

/// The signed angle from horizontal unit vector a to b (rad, in [-π, π]).
double turn_angle(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
}

/// Horizontal unit heading of w; east when w has no horizontal part (a vertical move).
Eigen::Vector2d heading_of(const Eigen::Vector3d& w) {
    const double h = std::sqrt(w.x() * w.x() + w.y() * w.y());
    return h > 0.0 ? Eigen::Vector2d(w.x() / h, w.y() / h) : Eigen::Vector2d::UnitX();
}

}  // namespace

CostModel cost_model_from_string(const std::string& name) {
    if (name == "physical") return CostModel::Physical;
    if (name == "paper") return CostModel::Paper;
    detail::fail_argument("cost_model", "'" + name + "'", "unknown cost model; known: 'physical', 'paper'");
}

std::string to_string(CostModel model) { return model == CostModel::Physical ? "physical" : "paper"; }

void PathCostOptions::validate() const {
    detail::require_finite("start_time", start_time);
    detail::require_non_negative("weight_surge", weight_surge);
    detail::require_non_negative("weight_sway", weight_sway);
    detail::require_non_negative("weight_pitch", weight_pitch);
    detail::require_non_negative("weight_yaw_rate", weight_yaw_rate);
    detail::require_non_negative("weight_crab", weight_crab);
    detail::require_non_negative("weight_current", weight_current);
}

double ground_speed(const Eigen::Vector3d& d, const Velocity2& c, double speed) {
    // |s d - c|² = V² with c horizontal and |d| = 1  =>  s² - 2 s (c·d) + |c|² - V² = 0.
    const double cd = c.x() * d.x() + c.y() * d.y();
    const double disc = speed * speed - c.squaredNorm() + cd * cd;
    if (disc < 0.0) return std::numeric_limits<double>::quiet_NaN();
    return cd + std::sqrt(disc);
}

namespace {
/// One pass over the path. With `states` the per-sample states are stored as well; without,
/// the current is read at the samples only when a checked limit needs the heading there.
PathCost evaluate(const Eigen::Ref<const Eigen::MatrixX3d>& points, const CurrentField& field, const Vehicle& vehicle,
                  const PathCostOptions& options, PathStates* states) {
    vehicle.validate();
    options.validate();
    const Eigen::Index m = points.rows();
    if (m < 2) detail::fail_argument("points.shape[0]", m, "a path needs at least 2 samples");
    if (!points.allFinite()) detail::fail_argument("points", "non-finite entry", "must be finite");
    const double V = vehicle.speed;
    const bool physical = options.model == CostModel::Physical;

    // Segment geometry.
    Eigen::VectorXd seg_length(m - 1);
    Eigen::MatrixX3d seg_dir(m - 1, 3);
    for (Eigen::Index k = 0; k + 1 < m; ++k) {
        const Eigen::Vector3d delta = (points.row(k + 1) - points.row(k)).transpose();
        seg_length(k) = delta.norm();
        if (!(seg_length(k) > 0.0)) fail_repeated_sample(k);
        seg_dir.row(k) = (delta / seg_length(k)).transpose();
    }

    PathCost out;
    Eigen::VectorXd time(m), effective_time(m);  // effective_time equals time while reachable; finite always
    out.length = seg_length.sum();

    // Times: physical integrates dl/s with the current at each segment's midpoint, read at the
    // time the vehicle gets there (estimated with the previous segment's ground speed); paper
    // uses length / V.
    bool reachable = true;
    const bool steady = field.is_steady();
    // Fields with land or no-data gaps are read at every sample too, not only at the segments'
    // midpoints, so that no sample of a feasible path is on land (under either cost model).
    const bool check_samples = field.has_gaps();
    auto note_no_data = [&](const Eigen::Vector3d& p, double when) {
        reachable = false;
        out.violations.current = std::max(out.violations.current, V);  // forbidden: as if beaten by V
        if (!out.crosses_no_data()) {
            out.no_data_at = p;
            out.no_data_time = when;
        }
    };
    auto check_sample = [&](Eigen::Index k, double when) {
        const Eigen::Vector3d p = points.row(k).transpose();
        if (!field.sample(p.x(), p.y(), p.z(), when).allFinite()) note_no_data(p, when);
    };
    double t = options.start_time, t_eff = options.start_time, s_prev = V;
    time(0) = effective_time(0) = t;
    if (check_samples) check_sample(0, t_eff);
    for (Eigen::Index k = 0; k + 1 < m; ++k) {
        const double dl = seg_length(k);
        if (!physical) {
            if (check_samples) {
                const Eigen::Vector3d mid = 0.5 * (points.row(k) + points.row(k + 1)).transpose();
                const double t_mid = t_eff + 0.5 * dl / V;
                if (!field.sample(mid.x(), mid.y(), mid.z(), t_mid).allFinite()) note_no_data(mid, t_mid);
            }
            t += dl / V;
            t_eff += dl / V;
        } else {
            const Eigen::Vector3d mid = 0.5 * (points.row(k) + points.row(k + 1)).transpose();
            const double t_mid = steady ? t_eff : t_eff + 0.5 * dl / s_prev;
            const Velocity2 c = field.sample(mid.x(), mid.y(), mid.z(), t_mid);
            const Eigen::Vector3d d = seg_dir.row(k).transpose();
            const double s = ground_speed(d, c, V);
            if (s > 0.0) {
                t += dl / s;
                t_eff += dl / s;
                s_prev = s;
            } else {
                reachable = false;
                // A non-finite current is land or missing data: forbidden, as if it beat the
                // vehicle by its own speed.
                if (c.allFinite()) out.violations.current = std::max(out.violations.current, current_shortfall(d, c, V));
                else note_no_data(mid, t_mid);
                t = kInf;
                t_eff += dl / (kUnreachableSpeedFraction * V);
                s_prev = kUnreachableSpeedFraction * V;
            }
        }
        if (check_samples) {
            check_sample(k + 1, t_eff);
            const Eigen::Vector3d a = points.row(k).transpose(), b = points.row(k + 1).transpose();
            if (!field.segment_clear(a, b)) note_no_data(0.5 * (a + b), t_eff);
        }
        time(k + 1) = reachable ? t : kInf;
        effective_time(k + 1) = t_eff;
    }

    // Which per-sample quantities the checked limits need.
    const bool check_pitch = std::isfinite(vehicle.pitch_max), check_yaw = std::isfinite(vehicle.yaw_rate_max);
    const bool check_crab = physical && std::isfinite(vehicle.crab_angle_max);
    const bool check_surge = !physical && std::isfinite(vehicle.surge_max);
    const bool check_sway = !physical && std::isfinite(vehicle.sway_max);
    const bool read_current = states || check_surge || check_sway || (physical && (check_pitch || check_yaw || check_crab));
    if (states) {
        states->position = points;
        states->time = time;
        states->yaw.resize(m);
        states->pitch.resize(m);
        states->ground_velocity.resize(m, 3);
        states->water_velocity.resize(m, 3);
        states->current.resize(m, 2);
    }

    // Per-sample states, with the track direction at a sample the mean of its two segments'.
    // Without states, an angle is computed only where a cheap bound says the limit may be
    // broken, so the violations are the same (to round-off) at a fraction of the cost.
    Violations& viol = out.violations;
    const double tan_pitch_max = vehicle.pitch_max < units::kPi / 2 ? std::tan(vehicle.pitch_max) : kInf;
    std::vector<Eigen::Vector2d> heading(check_yaw || states ? static_cast<std::size_t>(m) : 0);
    double max_surge = -kInf, max_sway = 0.0;
    for (Eigen::Index k = 0; k < m && (read_current || check_pitch || check_yaw); ++k) {
        Eigen::Vector3d d;
        if (k == 0) d = seg_dir.row(0).transpose();
        else if (k == m - 1) d = seg_dir.row(m - 2).transpose();
        else {
            d = (seg_dir.row(k - 1) + seg_dir.row(k)).transpose();
            d = d.norm() > 1e-12 ? Eigen::Vector3d(d.normalized()) : Eigen::Vector3d(seg_dir.row(k).transpose());
        }
        const Velocity2 c = read_current ? field.sample(points(k, 0), points(k, 1), points(k, 2), effective_time(k))
                                         : Velocity2::Zero();
        const Eigen::Vector3d c3(c.x(), c.y(), 0.0);
        Eigen::Vector3d ground, water, body;  // body: the vector whose yaw and pitch are checked
        if (physical) {
            // The heading through the water, along s·d - c.
            const double s = ground_speed(d, c, V);
            water = (s > 0.0) ? Eigen::Vector3d(s * d - c3) : Eigen::Vector3d(V * d);
            ground = (s > 0.0) ? Eigen::Vector3d(s * d) : Eigen::Vector3d(water + c3);
            body = water;
            if (check_crab) {
                const double denom = water.norm() * ground.norm();
                const double crab = denom > 0.0 ? std::acos(std::clamp(water.dot(ground) / denom, -1.0, 1.0)) : 0.0;
                viol.crab = std::max(viol.crab, crab - vehicle.crab_angle_max);
            }
        } else {
            // Eq. 6 as written: ψ and θ of the path tangent, the current added to the
            // horizontal components. Its v_z = V sinθ points up; stored here in the z-down frame.
            ground = V * d + c3;
            water = V * d;
            body = d;
            max_surge = std::max(max_surge, ground.x());
            max_sway = std::max(max_sway, std::abs(ground.y()));
        }
        const double horizontal = std::sqrt(body.x() * body.x() + body.y() * body.y());
        if (states || (check_pitch && std::abs(body.z()) > tan_pitch_max * horizontal)) {
            const double pitch = std::atan2(-body.z(), horizontal);  // nose-up positive, z down
            if (check_pitch) viol.pitch = std::max(viol.pitch, std::abs(pitch) - vehicle.pitch_max);
            if (states) states->pitch(k) = pitch;
        }
        if (!heading.empty()) heading[static_cast<std::size_t>(k)] = heading_of(body);
        if (states) {
            states->yaw(k) = std::atan2(body.y(), body.x());
            states->current.row(k) = c.transpose();
            states->ground_velocity.row(k) = ground.transpose();
            states->water_velocity.row(k) = water.transpose();
        }
    }

    // ψ̇ by central differences over the times (one-sided at the ends). The angle between two
    // unit headings is at most π/2 times their distance, which settles most samples unseen.
    if (states) states->yaw_rate = Eigen::VectorXd::Zero(m);
    for (Eigen::Index k = 0; k < m && !heading.empty(); ++k) {
        const Eigen::Index a = std::max<Eigen::Index>(k - 1, 0), b = std::min<Eigen::Index>(k + 1, m - 1);
        const double dt = effective_time(b) - effective_time(a);
        if (!(b > a && dt > 0.0)) continue;
        const Eigen::Vector2d& ha = heading[static_cast<std::size_t>(a)];
        const Eigen::Vector2d& hb = heading[static_cast<std::size_t>(b)];
        if (!states && 0.5 * units::kPi * (hb - ha).norm() <= vehicle.yaw_rate_max * dt) continue;
        const double rate = turn_angle(ha, hb) / dt;
        if (states) states->yaw_rate(k) = rate;
        if (check_yaw) viol.yaw_rate = std::max(viol.yaw_rate, std::abs(rate) - vehicle.yaw_rate_max);
    }

    double penalty = options.weight_pitch * viol.pitch + options.weight_yaw_rate * viol.yaw_rate;
    if (physical) {
        penalty += options.weight_crab * viol.crab + options.weight_current * viol.current;
    } else {
        if (check_surge) viol.surge = std::max(0.0, max_surge - vehicle.surge_max);
        if (check_sway) viol.sway = std::max(0.0, max_sway - vehicle.sway_max);
        // Land and no data are forbidden under either model.
        penalty += options.weight_surge * viol.surge + options.weight_sway * viol.sway +
                   options.weight_current * viol.current;
    }
    out.travel_time = reachable ? t - options.start_time : kInf;
    out.cost = (t_eff - options.start_time) + penalty;
    out.feasible = reachable && viol.total() == 0.0;
    return out;
}
}  // namespace

PathEvaluation evaluate_path(const Eigen::Ref<const Eigen::MatrixX3d>& points, const CurrentField& field,
                             const Vehicle& vehicle, const PathCostOptions& options) {
    PathEvaluation out;
    static_cast<PathCost&>(out) = evaluate(points, field, vehicle, options, &out.states);
    return out;
}

PathCost path_cost(const Eigen::Ref<const Eigen::MatrixX3d>& points, const CurrentField& field, const Vehicle& vehicle,
                   const PathCostOptions& options) {
    return evaluate(points, field, vehicle, options, nullptr);
}

double straight_leg_time(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const CurrentField& field,
                         double speed, double start_time, int samples) {
    if (samples < 1) detail::fail_argument("samples", samples, "must be at least 1");
    Eigen::MatrixX3d points(samples + 1, 3);
    for (int i = 0; i <= samples; ++i) points.row(i) = (a + (b - a) * (static_cast<double>(i) / samples)).transpose();
    PathCostOptions options;
    options.start_time = start_time;
    return evaluate_path(points, field, Vehicle::unconstrained(speed), options).travel_time;
}

}  // namespace auvplan
