#pragma once
// The local path problem of one leg (paper section 3): the decision vector is the interior
// control points of a clamped B-spline from the leg's start to its goal, in a leg-aligned frame,
// inside an operating window that scales with the leg's length; the cost is C_℘.
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "auvplan/current.hpp"
#include "auvplan/kinematics.hpp"
#include "auvplan/optimizer.hpp"
#include "auvplan/vehicle.hpp"

namespace auvplan {

/// An axis-aligned box the path must stay in (m): the map. Infinite sides mean no limit.
struct MapBounds {
    double x_min = -std::numeric_limits<double>::infinity();
    double x_max = std::numeric_limits<double>::infinity();
    double y_min = -std::numeric_limits<double>::infinity();
    double y_max = std::numeric_limits<double>::infinity();
    double z_min = -std::numeric_limits<double>::infinity();
    double z_max = std::numeric_limits<double>::infinity();
    bool contains(const Eigen::Vector3d& p) const;
    void validate() const;
};

struct LocalPathProblemOptions {
    /// Interior control points (the decision variables); the two end points are fixed.
    int control_points = 8;
    int degree = 3;
    /// Spline samples at which each candidate is evaluated (samples - 1 segments).
    int samples = 24;
    /// Window along the track: [-along_margin L, (1 + along_margin) L], L the horizontal leg length.
    double along_margin = 0.35;
    /// Window across the track: [-cross_margin L, cross_margin L].
    double cross_margin = 0.6;
    /// Depth window (m) beyond the end points' depths. 0: depth is not a decision variable and
    /// the control points' depths step evenly from start to goal (the straight leg's profile).
    double depth_margin = 0.0;
    /// The map: control points are clipped into it, and so, by the convex hull property of
    /// B-splines, is the whole path.
    MapBounds map;
    /// The cost model, the penalty weights and the leg's start time (where a time-varying field
    /// is read).
    PathCostOptions cost;
    void validate() const;
};

class LocalPathProblem final : public Problem {
public:
    /// The field and vehicle are referenced, not copied: they must outlive the problem.
    /// start == goal, or an end point outside the map, is an error.
    LocalPathProblem(const Eigen::Vector3d& start, const Eigen::Vector3d& goal, const CurrentField& field,
                     const Vehicle& vehicle, LocalPathProblemOptions options = {});

    int dimension() const override;
    Eigen::VectorXd lower_bounds() const override { return lower_; }
    Eigen::VectorXd upper_bounds() const override { return upper_; }
    /// C_℘ of the candidate sampled at options.samples points; violation = the sum of the
    /// per-constraint violations.
    Evaluation evaluate(const Eigen::VectorXd& x) const override;
    /// The same evaluation with each constraint's violation and the travel time.
    PathCost evaluate_cost(const Eigen::VectorXd& x) const;

    /// All control points (interior + 2, 3) in world coordinates, clipped to the map.
    Eigen::MatrixX3d control_points(const Eigen::VectorXd& x) const;
    /// The path of x sampled at m points evenly spaced in arc length.
    Eigen::MatrixX3d path(const Eigen::VectorXd& x, int m) const;
    /// The decision vector of the straight leg (control points evenly spaced on it).
    Eigen::VectorXd straight() const;
    /// The decision vector whose spline best fits a polyline from start to goal (least squares
    /// at arc-length parameters), clipped to the window: how a reference path or a previous
    /// leg seeds the search.
    Eigen::VectorXd fit(const Eigen::Ref<const Eigen::MatrixX3d>& polyline) const;
    /// World point of leg-frame coordinates (along, cross) and depth.
    Eigen::Vector3d to_world(double along, double cross, double depth) const;

    double leg_length() const { return length_; }
    const Eigen::Vector3d& start() const { return start_; }
    const Eigen::Vector3d& goal() const { return goal_; }
    const LocalPathProblemOptions& options() const { return options_; }
    bool decides_depth() const { return options_.depth_margin > 0.0; }

private:
    int coordinates() const { return decides_depth() ? 3 : 2; }
    Eigen::MatrixX3d sampled(const Eigen::VectorXd& x) const;

    Eigen::Vector3d start_, goal_;
    const CurrentField& field_;
    Vehicle vehicle_;
    LocalPathProblemOptions options_;
    Eigen::Vector2d along_dir_, cross_dir_;
    double length_ = 0.0;  ///< the window's scale: horizontal length, or 3D length for a vertical leg
    Eigen::VectorXd lower_, upper_;
    // The fixed sampling: sample k is Σ_j weight(k, j) · control point (first[k] + j), the
    // degree + 1 basis functions that do not vanish there.
    std::vector<Eigen::Index> first_;
    Eigen::MatrixXd weights_;  ///< (samples, degree + 1)
};

}  // namespace auvplan
