#pragma once
// Fast exact tests against a polygon area given by rings (outer boundaries and holes alike,
// filled by the even-odd rule): a lattice of cells over the rings' bounding box lists the edges
// that pass through each cell, and each cell knows whether its centre is inside. A point is
// inside when its cell's centre is, flipped by every edge the short segment point -> centre
// crosses (only the cell's own edges can); a segment meets the area when an end is inside or it
// crosses an edge of the cells it passes through (a grid walk, not a box scan).
#include <vector>

#include <Eigen/Core>

namespace auvplan::detail {

class PolygonIndex {
public:
    PolygonIndex() = default;
    /// rings: each (n, 2), n >= 3, implicitly closed (a repeated first vertex at the end is fine).
    explicit PolygonIndex(const std::vector<Eigen::MatrixX2d>& rings);

    bool contains(double x, double y) const;
    /// True when the segment a -> b has a point inside the area or on its boundary.
    bool meets_segment(double ax, double ay, double bx, double by) const;
    /// True when the box [x0, x1] x [y0, y1] surely holds no point of the area: no edge passes
    /// through a cell it overlaps and those cells are outside. False when it may (conservative).
    bool box_clear(double x0, double y0, double x1, double y1) const;
    bool empty() const { return edges_.empty(); }
    double x_min() const { return x0_; }
    double y_min() const { return y0_; }
    double x_max() const { return x0_ + nx_ * h_; }
    double y_max() const { return y0_ + ny_ * h_; }

private:
    struct Edge {
        double x0, y0, x1, y1;
    };
    /// Calls f(i, j) for every cell the segment passes through (clipped to the lattice).
    template <typename F>
    void walk(double ax, double ay, double bx, double by, F&& f) const;

    std::vector<Edge> edges_;
    double x0_ = 0.0, y0_ = 0.0, h_ = 1.0;
    int nx_ = 0, ny_ = 0;
    std::vector<int> start_, cell_edges_;  ///< compressed rows: cell c's edges are cell_edges_[start_[c] .. start_[c+1])
    std::vector<char> centre_inside_;
};

}  // namespace auvplan::detail
