#pragma once
// Which cell of a curvilinear grid holds a point: the grid's nodes at positions (px, py) (m),
// a lattice of buckets over their bounding box listing the cells whose bounding boxes overlap
// each bucket, and the cell's bilinear map inverted by Newton. Shared by the fields and the
// bathymetry that live on a data file's own grid.
#include <vector>

#include <Eigen/Core>

namespace auvplan::detail {

class CellLocator {
public:
    CellLocator() = default;
    /// px, py (ny, nx), ny, nx >= 2; cells with a non-finite corner hold no point.
    CellLocator(Eigen::MatrixXd px, Eigen::MatrixXd py);

    /// The grid position (i + a, j + b) of (x, y) when a cell holds it.
    bool find_cell(double x, double y, double& gi, double& gj) const;
    /// The grid position of (x, y): false when no cell holds the point (then the position is
    /// that of the nearest point of the grid; NaN for a non-finite point).
    bool grid_position(double x, double y, double& gi, double& gj) const;

    const Eigen::MatrixXd& px() const { return px_; }
    const Eigen::MatrixXd& py() const { return py_; }
    double x_min() const { return x0_; }
    double y_min() const { return y0_; }

private:
    /// Inverts cell (i, j)'s bilinear map at (x, y); false when the point is outside the cell
    /// (a, b are then the unclamped Newton solution, or NaN when it did not converge).
    bool invert_cell(Eigen::Index i, Eigen::Index j, double x, double y, double& a, double& b) const;
    /// The nearest point of the grid to (x, y) that no cell holds: its cell and fractions.
    void nearest_cell(double x, double y, Eigen::Index& i, Eigen::Index& j, double& a, double& b) const;

    Eigen::MatrixXd px_, py_;
    double x0_ = 0.0, y0_ = 0.0, bucket_ = 1.0;
    Eigen::Index nbx_ = 1, nby_ = 1;
    std::vector<int> start_, cells_;  ///< compressed rows: cells_[start_[b] .. start_[b+1]) for bucket b
};

}  // namespace auvplan::detail
