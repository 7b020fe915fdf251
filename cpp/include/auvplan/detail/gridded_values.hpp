#pragma once
// The values of a gridded current: snapshots of (u, v) on an (ny, nx) logical grid at depth
// levels z and times t, read at a fractional grid position. Shared by the rectilinear and the
// curvilinear fields, which differ only in how a position becomes a grid position.
//
// Land and missing data are NaN nodes. The rule near a coast (docs/currents.md):
//   - a point is land exactly when its nearest node in grid-index space is NaN (the data's own
//     cell around that node: model values stand for the cell around their grid point), so a
//     point inside a cell whose four corners are wet is never land;
//   - elsewhere the current is bilinear over the wet corners only, their weights renormalised,
//     so land never leaks into the current of the water beside it.
// Depth and time are linear between the two bracketing snapshots; a point is land when either
// snapshot with a non-zero weight is land there (the conservative choice at a sloping bottom
// or a drying bank).
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace auvplan::detail {

class GriddedValues {
public:
    GriddedValues() = default;
    /// u, v hold nt * nz snapshots of (ny, nx), snapshot k * nz + l at t[k] and z[l]. Checks the
    /// shapes and that values are finite or NaN; `what` names the field in messages.
    GriddedValues(Eigen::Index nx, Eigen::Index ny, Eigen::VectorXd z, Eigen::VectorXd t,
                  const std::vector<Eigen::MatrixXd>& u, const std::vector<Eigen::MatrixXd>& v);

    /// The current at cell (i, j) (0 <= i < nx-1, 0 <= j < ny-1) and fractions (fx, fy) in
    /// [0, 1], at depth z (clamped to the levels) and time bracket (n, ft) (see time_bracket).
    Eigen::Vector2d at(Eigen::Index i, Eigen::Index j, double fx, double fy, double z, Eigen::Index n,
                       double ft) const;

    /// The time bracket (n, ft) of t: false (t clamped to the axis) outside it. A steady
    /// (one-snapshot) field has every time.
    bool time_bracket(double t, Eigen::Index& n, double& ft) const;

    const Eigen::VectorXd& z() const { return z_; }
    const Eigen::VectorXd& t() const { return t_; }
    bool is_steady() const { return t_.size() <= 1; }
    /// The first and last time with data (s): ±inf for a steady field, which has every time.
    double time_begin() const { return is_steady() ? -std::numeric_limits<double>::infinity() : t_(0); }
    double time_end() const { return is_steady() ? std::numeric_limits<double>::infinity() : t_(t_.size() - 1); }
    bool has_nan() const { return has_nan_; }

private:
    Eigen::Vector2d bilinear(Eigen::Index snapshot, Eigen::Index i, Eigen::Index j, double fx, double fy) const;
    /// Mask-aware bilinear: the slow path, taken only when a corner is NaN.
    Eigen::Vector2d wet_bilinear(const double* lo, const double* hi, double fx, double fy) const;

    Eigen::Index nx_ = 0, ny_ = 0;
    Eigen::VectorXd z_, t_;
    std::vector<double> uv_;  ///< (t, z, y, x, {u, v}) contiguous: a cell's corners are two runs of four
    bool has_nan_ = false;
};

/// The cell i and fraction of q on an increasing axis (size >= 2); false (q clamped) outside
/// it. An evenly spaced axis (step > 0) is indexed directly instead of searched.
bool locate_on_axis(const Eigen::VectorXd& axis, double q, Eigen::Index& i, double& frac, double step = 0.0);

/// The spacing of an evenly spaced axis (to 1e-9 of a cell), 0 when uneven.
double even_step(const Eigen::VectorXd& axis);

/// Checks a strictly increasing finite axis of at least min_size entries.
void check_axis(const std::string& name, const Eigen::VectorXd& axis, Eigen::Index min_size);

}  // namespace auvplan::detail
