#pragma once
// Path evaluation (eq. 5-7): the state along a sampled path and its cost C_℘ under a cost model.
#include <cmath>
#include <limits>
#include <string>

#include <Eigen/Core>

#include "auvplan/current.hpp"
#include "auvplan/vehicle.hpp"

namespace auvplan {

/// How the current enters the path time and the kinematic checks (see docs/model.md).
enum class CostModel {
    /// Constant water-referenced speed V, steering so that the ground track follows the path:
    /// ground speed s = c·d + sqrt(V² - |c|² + (c·d)²) along track direction d; time ∫ dl/s.
    Physical,
    /// Eq. 6-7 as written: T = length/V; v_x = V cosθ cosψ + u_c, v_y = V cosθ sinψ + v_c.
    Paper,
};

/// "physical" / "paper" <-> CostModel; an unknown name throws std::invalid_argument.
CostModel cost_model_from_string(const std::string& name);
std::string to_string(CostModel model);

/// The penalty weights ε of eq. 7 (seconds of cost per SI unit of violation) and the model.
struct PathCostOptions {
    CostModel model = CostModel::Physical;
    double start_time = 0.0;        ///< time at the first sample (s): where a time-varying field is read
    double weight_surge = 1000.0;   ///< ε_vx, s per (m/s)
    double weight_sway = 1000.0;    ///< ε_vy, s per (m/s)
    double weight_pitch = 1000.0;   ///< ε_θ, s per rad
    double weight_yaw_rate = 1000.0;  ///< ε_ψ, s per (rad/s)
    double weight_crab = 1000.0;    ///< crab-angle penalty, s per rad (physical model)
    double weight_current = 1000.0; ///< unreachable track (current too strong), s per (m/s)

    void validate() const;
};

/// Each constraint's violation: the largest excess over the samples, SI units (0 = satisfied).
struct Violations {
    double surge = 0.0;     ///< max(0, v_x - v_x,max), paper model
    double sway = 0.0;      ///< max(0, |v_y| - v_y,max), paper model
    double pitch = 0.0;     ///< max(0, |θ| - θ_max)
    double yaw_rate = 0.0;  ///< max(0, |ψ̇| - ψ̇_max)
    double crab = 0.0;      ///< max(0, |heading - track| - crab_max), physical model
    double current = 0.0;   ///< how far the current beats the vehicle on some segment (m/s, physical
                            ///< model); the vehicle's speed where there is no water or no data (either model)

    double total() const { return surge + sway + pitch + yaw_rate + crab + current; }
};

/// Per-sample state along the path (m samples).
struct PathStates {
    Eigen::VectorXd time;               ///< arrival time at each sample (s), from start_time
    Eigen::MatrixX3d position;          ///< X, Y, Z (m)
    Eigen::VectorXd yaw;                ///< ψ (rad): heading through the water (physical) or track yaw (paper)
    Eigen::VectorXd pitch;              ///< θ (rad), positive nose-up (z is depth, positive down)
    Eigen::VectorXd yaw_rate;           ///< ψ̇ (rad/s)
    Eigen::MatrixX3d ground_velocity;   ///< velocity over ground (m/s); paper: (v_x, v_y, v_z) of eq. 6
    Eigen::MatrixX3d water_velocity;    ///< velocity through the water (m/s), |.| = V
    Eigen::MatrixX2d current;           ///< current read at the sample and its time (m/s)
};

/// The scalar outcome of a path evaluation (no per-sample states).
struct PathCost {
    double travel_time = 0.0;  ///< T_℘ (s); +inf when the current makes the track unreachable
    double length = 0.0;       ///< path length (m)
    double cost = 0.0;         ///< C_℘ = T_℘ + Σ ε·violation (finite even when unreachable)
    Violations violations;
    bool feasible = true;      ///< reachable and every checked limit satisfied
    /// The first place along the path (a sample or a segment's midpoint) where the field has no
    /// water or no data (land, below the sea floor, outside the data or its times), and the time
    /// it is reached (s): NaN when there is none. Such a path is unreachable.
    Eigen::Vector3d no_data_at = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
    double no_data_time = std::numeric_limits<double>::quiet_NaN();
    bool crosses_no_data() const { return !std::isnan(no_data_time); }
};

struct PathEvaluation : PathCost {
    PathStates states;
};

/// Evaluates a path given by m >= 2 samples (m,3). Samples that repeat a point are an error.
PathEvaluation evaluate_path(const Eigen::Ref<const Eigen::MatrixX3d>& points, const CurrentField& field,
                             const Vehicle& vehicle, const PathCostOptions& options = {});

/// The same numbers as evaluate_path without the per-sample states: the planners' inner loop.
/// The current is read at the samples only when a checked limit needs the heading there.
PathCost path_cost(const Eigen::Ref<const Eigen::MatrixX3d>& points, const CurrentField& field,
                   const Vehicle& vehicle, const PathCostOptions& options = {});

/// Ground speed along unit track direction d (3D) in horizontal current c: the positive root of
/// |s d - c| = V, or a value <= 0 / NaN when the vehicle cannot hold the track.
double ground_speed(const Eigen::Vector3d& direction, const Velocity2& current, double speed);

/// Time of the straight leg a -> b in a field, physical model (the expected edge time t_ij);
/// +inf when unreachable. samples: segments along the leg at which the current is read.
double straight_leg_time(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const CurrentField& field,
                         double speed, double start_time = 0.0, int samples = 32);

}  // namespace auvplan
