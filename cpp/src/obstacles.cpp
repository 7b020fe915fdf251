#include "auvplan/obstacles.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "auvplan/detail/check.hpp"

namespace auvplan {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

Obstacles::Obstacles(std::vector<NoGoZone> zones, std::shared_ptr<const Bathymetry> seabed, double min_altitude,
                     double max_depth)
    : zones_(std::move(zones)), seabed_(std::move(seabed)), min_altitude_(min_altitude), max_depth_(max_depth) {
    detail::require_non_negative("min_altitude", min_altitude_);
    if (!(max_depth_ > 0.0)) detail::fail_argument("max_depth", max_depth_, "must be positive (inf for no limit)");
    for (std::size_t k = 0; k < zones_.size(); ++k) {
        const NoGoZone& z = zones_[k];
        const std::string name = "zones[" + std::to_string(k) + "]";
        if (std::isnan(z.min_depth) || std::isnan(z.max_depth) || !(z.max_depth >= z.min_depth))
            detail::fail_argument(name + ".max_depth", z.max_depth,
                                  "must be at least min_depth = " + detail::to_text(z.min_depth));
        if (z.rings.empty()) detail::fail_argument(name + ".rings", "none", "a zone needs at least one ring");
        index_.emplace_back(z.rings);
    }
}

int Obstacles::cause(const Eigen::Vector3d& p, double& seabed) const {
    seabed = kNaN;
    if (!p.allFinite()) return kNotFinite;
    for (std::size_t k = 0; k < zones_.size(); ++k) {
        const NoGoZone& z = zones_[k];
        if (p.z() >= z.min_depth && p.z() <= z.max_depth && index_[k].contains(p.x(), p.y()))
            return static_cast<int>(k);
    }
    if (p.z() > max_depth_) return kTooDeep;
    if (seabed_) {
        seabed = seabed_->depth(p.x(), p.y());
        if (std::isnan(seabed)) return kNoBathymetry;
        if (seabed <= 0.0) return kLand;
        if (p.z() > seabed - min_altitude_) return kSeabed;
    }
    return kFree;
}

std::string Obstacles::reason(const Eigen::Vector3d& p) const {
    double d = kNaN;
    const int c = cause(p, d);
    switch (c) {
        case kFree: return "";
        case kNotFinite: return "not a finite point";
        case kTooDeep: return "deeper than the maximum operating depth of " + detail::to_text(max_depth_) + " m";
        case kNoBathymetry: return "no bathymetry there";
        case kLand: return "land (the bathymetry's ground is " + detail::to_text(-d) + " m above the sea)";
        case kSeabed:
            return "less than " + detail::to_text(min_altitude_) + " m above the seabed (at " + detail::to_text(d) + " m)";
        default: {
            const NoGoZone& z = zones_[static_cast<std::size_t>(c)];
            return "inside the no-go zone " + (z.name.empty() ? std::to_string(c) : "'" + z.name + "'");
        }
    }
}

bool Obstacles::region_clear(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, double z_lo, double z_hi) const {
    if (seabed_ || !(z_lo <= z_hi) || z_hi > max_depth_) return false;
    for (std::size_t k = 0; k < zones_.size(); ++k) {
        const NoGoZone& z = zones_[k];
        if (z_hi < z.min_depth || z_lo > z.max_depth) continue;  // the zone holds at other depths
        if (!index_[k].box_clear(lo.x(), lo.y(), hi.x(), hi.y())) return false;
    }
    return true;
}

bool Obstacles::crossed(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
    const double dz = b.z() - a.z();
    for (std::size_t k = 0; k < zones_.size(); ++k) {
        const NoGoZone& z = zones_[k];
        // The part of the segment inside the zone's depth range (depth is linear along it).
        double s0 = 0.0, s1 = 1.0;
        if (dz != 0.0) {
            const double lo = (z.min_depth - a.z()) / dz, hi = (z.max_depth - a.z()) / dz;
            s0 = std::max(s0, std::min(lo, hi));
            s1 = std::min(s1, std::max(lo, hi));
        } else if (a.z() < z.min_depth || a.z() > z.max_depth) {
            continue;
        }
        if (s0 > s1) continue;
        const Eigen::Vector3d p = a + s0 * (b - a), q = a + s1 * (b - a);
        if (index_[k].meets_segment(p.x(), p.y(), q.x(), q.y())) return true;
    }
    // Depth limit: the ends suffice (depth is linear). The seabed: every quarter of its spacing.
    if (seabed_) {
        const double length = (b - a).head<2>().norm();
        // (at most 2^24 points: a segment of 4 million seabed cells, longer than any on Earth)
        const int n = detail::pieces_along(length, seabed_->resolution() / 4.0, 1, 1 << 24);
        for (int k = 1; k < n; ++k)
            if (blocked(a + (b - a) * (static_cast<double>(k) / n))) return true;
    }
    return false;
}

ObstructedField::ObstructedField(std::shared_ptr<const CurrentField> field, std::shared_ptr<const Obstacles> obstacles)
    : field_(std::move(field)), obstacles_(std::move(obstacles)) {
    if (!field_) detail::fail_argument("field", "None", "an ObstructedField needs a current field");
    if (!obstacles_) detail::fail_argument("obstacles", "None", "an ObstructedField needs obstacles");
}

Velocity2 ObstructedField::velocity(double x, double y, double z, double t) const {
    if (obstacles_->blocked({x, y, z})) return Velocity2::Constant(kNaN);
    return field_->velocity(x, y, z, t);
}

Velocity2 ObstructedField::sample(double x, double y, double z, double t) const {
    if (obstacles_->blocked({x, y, z})) return Velocity2::Constant(kNaN);
    return field_->sample(x, y, z, t);
}

bool ObstructedField::segment_clear(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
    // The ends are the caller's to sample (segment_clear's contract): only what lies between.
    return !obstacles_->crossed(a, b) && field_->segment_clear(a, b);
}

}  // namespace auvplan
