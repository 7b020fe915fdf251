#pragma once
// Where the vehicle may not go: land, islands and no-go zones as polygons (with an optional
// depth range: a shipping lane near the surface, an exclusion box on the seabed), the seabed
// with a minimum altitude above it, and a maximum operating depth; and a current field that
// carries them, so that every planner (the local planner, the lattice reference, the expected
// edge times) treats an obstacle as it treats land in the data: forbidden.
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "auvplan/bathymetry.hpp"
#include "auvplan/current.hpp"
#include "auvplan/detail/polygon_index.hpp"

namespace auvplan {

/// A polygon area (an outer ring and its holes, or several rings: filled by the even-odd rule),
/// in metres of the local frame, forbidden between two depths (m, positive down; the whole
/// water column by default).
struct NoGoZone {
    std::vector<Eigen::MatrixX2d> rings;
    double min_depth = -std::numeric_limits<double>::infinity();
    double max_depth = std::numeric_limits<double>::infinity();
    std::string name;
};

class Obstacles {
public:
    /// zones; the seabed (may be null) with the minimum altitude above it (m); the deepest the
    /// vehicle may go (m; inf: no limit).
    Obstacles(std::vector<NoGoZone> zones = {}, std::shared_ptr<const Bathymetry> seabed = nullptr,
              double min_altitude = 0.0, double max_depth = std::numeric_limits<double>::infinity());

    /// True when the point (x, y, depth z) is forbidden.
    bool blocked(const Eigen::Vector3d& p) const {
        double seabed;
        return cause(p, seabed) != kFree;
    }
    /// Why the point is forbidden ("" when it is not): the zone, the seabed, or the depth limit.
    std::string reason(const Eigen::Vector3d& p) const;
    /// True when some point of the straight segment a -> b (depth linear along it) is forbidden:
    /// exact against the zones (segment-polygon tests within each zone's depth range), the seabed
    /// checked at a quarter of its grid spacing.
    bool segment_blocked(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
        return blocked(a) || blocked(b) || crossed(a, b);
    }
    /// segment_blocked for a segment whose ends are known to be free (the planners' case: they
    /// read every sample on its own), so the ends are not tested again.
    bool crossed(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const;
    /// True when every point of the box [lo, hi] (x, y) between depths z_lo and z_hi is surely
    /// free (conservative: false when unsure; always false with a seabed, not located here).
    bool region_clear(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, double z_lo, double z_hi) const;

    const std::vector<NoGoZone>& zones() const { return zones_; }
    const std::shared_ptr<const Bathymetry>& seabed() const { return seabed_; }
    double min_altitude() const { return min_altitude_; }
    double max_depth() const { return max_depth_; }

private:
    // What forbids a point: a zone's index (>= 0), or one of these.
    static constexpr int kFree = -1, kNotFinite = -2, kTooDeep = -3, kNoBathymetry = -4, kLand = -5, kSeabed = -6;
    int cause(const Eigen::Vector3d& p, double& seabed) const;

    std::vector<NoGoZone> zones_;
    std::vector<detail::PolygonIndex> index_;
    std::shared_ptr<const Bathymetry> seabed_;
    double min_altitude_, max_depth_;
};

/// A current field with obstacles: the field's current where the vehicle may go, NaN (no water:
/// forbidden to the planners) where it may not; straight segments are checked exactly.
class ObstructedField final : public CurrentField {
public:
    ObstructedField(std::shared_ptr<const CurrentField> field, std::shared_ptr<const Obstacles> obstacles);

    using CurrentField::velocity;
    Velocity2 velocity(double x, double y, double z, double t) const override;
    Velocity2 sample(double x, double y, double z, double t) const override;
    bool segment_clear(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const override;
    bool region_clear(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, double z_lo, double z_hi) const override {
        return obstacles_->region_clear(lo, hi, z_lo, z_hi) && field_->region_clear(lo, hi, z_lo, z_hi);
    }
    const CurrentField& unobstructed() const override { return field_->unobstructed(); }
    bool is_steady() const override { return field_->is_steady(); }
    bool has_gaps() const override { return true; }
    OutOfDomain policy() const override { return field_->policy(); }
    double time_begin() const override { return field_->time_begin(); }
    double time_end() const override { return field_->time_end(); }

    const std::shared_ptr<const CurrentField>& field() const { return field_; }
    const std::shared_ptr<const Obstacles>& obstacles() const { return obstacles_; }

private:
    std::shared_ptr<const CurrentField> field_;
    std::shared_ptr<const Obstacles> obstacles_;
};

}  // namespace auvplan
