#pragma once
// The seabed: its depth below the surface (m, positive down) on a data file's own grid (a
// regular grid, or nodes at given positions in the local frame), bilinear in each cell.
#include <Eigen/Core>

#include "auvplan/detail/cell_locator.hpp"

namespace auvplan {

class Bathymetry {
public:
    /// Nodes at (px, py) (ny, nx) in metres of the local frame, seabed depths (ny, nx) in m,
    /// positive down (land: negative, the height above the sea; NaN: no data).
    Bathymetry(Eigen::MatrixXd px, Eigen::MatrixXd py, Eigen::MatrixXd depth);
    /// A regular grid: x (nx), y (ny) increasing, depth (ny, nx).
    static Bathymetry regular(const Eigen::VectorXd& x, const Eigen::VectorXd& y, Eigen::MatrixXd depth);

    /// The seabed depth at (x, y) (m, positive down); NaN outside the grid or where a corner of
    /// its cell has no data (unknown: the planners keep away).
    double depth(double x, double y) const;
    /// The median node spacing (m): how finely a segment is checked against the seabed.
    double resolution() const { return resolution_; }
    const Eigen::MatrixXd& px() const { return locator_.px(); }
    const Eigen::MatrixXd& py() const { return locator_.py(); }
    const Eigen::MatrixXd& depths() const { return depth_; }

private:
    detail::CellLocator locator_;
    Eigen::MatrixXd depth_;
    double resolution_ = 0.0;
};

}  // namespace auvplan
