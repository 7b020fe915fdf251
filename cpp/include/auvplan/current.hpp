#pragma once
// Ocean current fields: horizontal water velocity (u east, v north) in m/s as a function of
// position and time. Fields are immutable after construction and safe to share across threads.
#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "auvplan/detail/gridded_values.hpp"

namespace auvplan {

/// Horizontal current (u, v) in m/s.
using Velocity2 = Eigen::Vector2d;

/// What a gridded field does outside its data (space and time alike; depth is always clamped).
enum class OutOfDomain {
    Clamp,  ///< the value at the nearest point of the domain
    Zero,   ///< no current
    /// No data: velocity() throws auvplan::DomainError naming the point, its time and the
    /// domain; the planners' sample() reads it as NaN, so a path that leaves the data is
    /// forbidden like land, and a leg or mission that runs past the data's times is an error.
    Error,
};

/// A 2D (depth-independent) current field, possibly time-varying.
class CurrentField {
public:
    virtual ~CurrentField() = default;

    /// The current at (x, y, z) and time t (s). z is accepted for a uniform interface.
    virtual Velocity2 velocity(double x, double y, double z, double t) const = 0;

    /// True when the field does not depend on time (lets callers skip time bookkeeping).
    virtual bool is_steady() const { return true; }

    /// The planners' lookup: velocity(), except that where the field has no data (outside it
    /// under OutOfDomain::Error) it is NaN instead of an exception. NaN means land or no data,
    /// which the planners treat as forbidden, never as still water.
    virtual Velocity2 sample(double x, double y, double z, double t) const { return velocity(x, y, z, t); }
    /// True when sample() can be NaN somewhere (land, missing data, no data outside the field):
    /// path evaluation then checks every sample as well as every segment.
    virtual bool has_gaps() const { return false; }
    /// False when the straight segment a -> b (x, y, depth) crosses something forbidden that
    /// sample() at points might miss (a thin obstacle between two samples); true by default.
    virtual bool segment_clear(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
        (void)a;
        (void)b;
        return true;
    }
    /// True when no point of the box [lo, hi] (x, y) between depths z_lo and z_hi can be
    /// forbidden (land, an obstacle, no data), at any of the field's times; false when it may
    /// be, or when the field cannot tell cheaply. Lets a planner skip the exact tests of moves
    /// that lie in open water. By default: true exactly when the field has no gaps.
    virtual bool region_clear(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, double z_lo, double z_hi) const {
        (void)lo;
        (void)hi;
        (void)z_lo;
        (void)z_hi;
        return !has_gaps();
    }
    /// The field as it reads where region_clear() holds: a field that adds obstacles to a current
    /// returns that current (cheaper to read); other fields return themselves.
    virtual const CurrentField& unobstructed() const { return *this; }
    /// What the field does outside its data (analytic fields have data everywhere: Clamp).
    virtual OutOfDomain policy() const { return OutOfDomain::Clamp; }
    /// The first and last time the field has data for (s): ±inf for steady or analytic fields.
    virtual double time_begin() const;
    virtual double time_end() const;

    /// Batch form: points (m,2) or (m,3), one time for all; returns (m,2) rows (u, v).
    Eigen::MatrixX2d velocity(const Eigen::Ref<const Eigen::MatrixXd>& points, double t = 0.0) const;
    /// Batch form with a time per point: times has m entries.
    Eigen::MatrixX2d velocity(const Eigen::Ref<const Eigen::MatrixXd>& points,
                              const Eigen::Ref<const Eigen::VectorXd>& times) const;
};

/// The same current everywhere and always.
class UniformCurrentField final : public CurrentField {
public:
    UniformCurrentField(double u, double v);
    using CurrentField::velocity;
    Velocity2 velocity(double x, double y, double z, double t) const override;

    double u() const { return u_; }
    double v() const { return v_; }

private:
    double u_, v_;
};

/// Options of LambVortexField::random.
struct LambVortexOptions {
    int n_vortices = 11;                   ///< number of vortices (paper: 11)
    double extent_x = 10000.0;             ///< centres uniform in [0, extent_x] (m)
    double extent_y = 10000.0;             ///< centres uniform in [0, extent_y] (m)
    double radius_min = 500.0;             ///< vortex radius ρ range (m)
    double radius_max = 1500.0;
    double vehicle_speed = 5.5 * 1852.0 / 3600.0;  ///< the vehicle speed the peak refers to (m/s)
    double peak_speed_ratio = 0.5;         ///< the field's peak speed / vehicle_speed
    std::uint64_t seed = 0;

    void validate() const;
};

/// A superposition of Lamb vortices (eq. 4; Garau et al. 2006). One vortex at (x0, y0) with
/// radius ρ and circulation Γ gives, at r² = (x-x0)² + (y-y0)²,
///   u = -Γ (y-y0) / (2π r²) (1 - exp(-r²/ρ²)),  v = Γ (x-x0) / (2π r²) (1 - exp(-r²/ρ²)),
/// and exactly 0 at its centre. Its peak speed is ≈ 0.101568 Γ/ρ at r ≈ 1.12091 ρ.
class LambVortexField final : public CurrentField {
public:
    /// centers (n,2) in m, radii (n) in m (> 0), circulations (n) in m²/s (any sign).
    LambVortexField(Eigen::MatrixX2d centers, Eigen::VectorXd radii, Eigen::VectorXd circulations);

    /// A seeded random field: centres uniform in the extent, radii uniform in the range, random
    /// signs; the circulations are then scaled together so that the largest speed on a 100 x 100
    /// grid over the extent (the paper's sampling) equals peak_speed_ratio * vehicle_speed.
    static LambVortexField random(const LambVortexOptions& options);

    using CurrentField::velocity;
    Velocity2 velocity(double x, double y, double z, double t) const override;

    const Eigen::MatrixX2d& centers() const { return centers_; }
    const Eigen::VectorXd& radii() const { return radii_; }
    const Eigen::VectorXd& circulations() const { return circulations_; }

    /// Peak speed of a single vortex: max over r of |Γ|/(2π r) (1 - exp(-r²/ρ²)).
    static double single_vortex_peak_speed(double radius, double circulation);
    /// The radius r/ρ at which a single vortex is fastest (≈ 1.12091).
    static double peak_radius_ratio();

private:
    Eigen::MatrixX2d centers_;
    Eigen::VectorXd radii_, circulations_;
};

/// A current map on rectilinear axes: bilinear in (x, y), linear in depth z between levels and
/// in t between snapshots. Axes must be strictly increasing and finite. Values are finite, or NaN
/// where there is no water (land, below the sea floor) or no data. Near NaN nodes the field
/// follows the data's own land (detail/gridded_values.hpp): a point is land (NaN) exactly when
/// its nearest grid node is, and otherwise its current comes from the wet corners of its cell
/// only; the planners treat NaN as forbidden, never as still water. With one snapshot the
/// field is steady; with one level it is the same at every depth. Above the first level and
/// below the last the nearest level is used (whatever the out-of-domain policy, which applies
/// to x, y and t). u and v are stored as snapshots of (ny, nx) matrices: row j is y[j], column
/// i is x[i]; snapshot k * nz + l is time t[k] at depth z[l].
class GridCurrentField final : public CurrentField {
public:
    /// Steady: u, v are (ny, nx).
    GridCurrentField(Eigen::VectorXd x, Eigen::VectorXd y, Eigen::MatrixXd u, Eigen::MatrixXd v,
                     OutOfDomain policy = OutOfDomain::Clamp);
    /// Time-varying: t has nt entries and u, v hold nt snapshots of (ny, nx).
    GridCurrentField(Eigen::VectorXd x, Eigen::VectorXd y, Eigen::VectorXd t,
                     std::vector<Eigen::MatrixXd> u, std::vector<Eigen::MatrixXd> v,
                     OutOfDomain policy = OutOfDomain::Clamp);
    /// Depth- and time-varying: z (nz, depth in m, positive down), t (nt); u, v hold nt * nz
    /// snapshots of (ny, nx), snapshot k * nz + l at t[k] and z[l].
    GridCurrentField(Eigen::VectorXd x, Eigen::VectorXd y, Eigen::VectorXd z, Eigen::VectorXd t,
                     std::vector<Eigen::MatrixXd> u, std::vector<Eigen::MatrixXd> v,
                     OutOfDomain policy = OutOfDomain::Clamp);

    using CurrentField::velocity;
    Velocity2 velocity(double x, double y, double z, double t) const override;
    Velocity2 sample(double x, double y, double z, double t) const override;
    bool is_steady() const override { return values_.is_steady(); }
    bool has_gaps() const override { return values_.has_nan() || policy_ == OutOfDomain::Error; }
    bool region_clear(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, double z_lo, double z_hi) const override;
    OutOfDomain policy() const override { return policy_; }
    double time_begin() const override { return values_.time_begin(); }
    double time_end() const override { return values_.time_end(); }

    const Eigen::VectorXd& x() const { return x_; }
    const Eigen::VectorXd& y() const { return y_; }
    const Eigen::VectorXd& z() const { return values_.z(); }
    const Eigen::VectorXd& t() const { return values_.t(); }

private:
    Velocity2 lookup(double x, double y, double z, double t, bool raise) const;
    /// The OutOfDomain::Error exception, out of the lookup's hot path.
    [[noreturn, gnu::cold, gnu::noinline]] void throw_outside(double x, double y, double t) const;

    Eigen::VectorXd x_, y_;
    OutOfDomain policy_;
    double x_step_ = 0.0, y_step_ = 0.0;  ///< the spacing of an evenly spaced axis, 0 otherwise
    detail::GriddedValues values_;        ///< the lookup's layout and its land rule
};

}  // namespace auvplan
