#pragma once
// A near time-optimal reference for one leg: Dijkstra on a fine lattice of many headings,
// priced with the physical model's ground-speed rule, then shortened by straight shortcuts.
// It is a baseline for tests and benchmarks (and a seed for the B-spline search), not the
// paper's planner.
#include <string>

#include <Eigen/Core>

#include "auvplan/current.hpp"

namespace auvplan {

struct ReferencePlannerOptions {
    /// Lattice cells along the longer side of the window.
    int grid_cells = 160;
    /// Moves to the lattice offsets (i, j) with max(|i|, |j|) <= stencil_radius and gcd(i, j) = 1:
    /// 16 headings at 2, 32 at 3, 48 at 4, 80 at 5.
    int stencil_radius = 4;
    /// The window is the box around start and goal grown by margin x the horizontal leg length on
    /// every side.
    double window_margin = 0.5;
    /// Time at the start (s): where a time-varying field is read.
    double start_time = 0.0;
    /// Segments per lattice move at which the current is read (midpoints).
    int samples_per_move = 2;
    /// Sweeps of the off-lattice relaxation of the path's vertices (0: lattice path + shortcuts).
    int relax_sweeps = 40;
    /// On fields with obstacles or land: how far (m) the path keeps from them, away from the
    /// leg's ends (moves are checked along two parallel tracks this far on either side); when no
    /// path keeps it, the search is repeated without. 0: none.
    double clearance = 0.0;

    void validate() const;
};

struct ReferencePath {
    bool reachable = false;
    std::string message;        ///< why not, when unreachable
    Eigen::MatrixX3d points;    ///< the path's vertices, start to goal
    double travel_time = 0.0;   ///< s; +inf when unreachable
    long lattice_nodes = 0;     ///< nodes of the lattice searched
};

/// Fastest path start -> goal at water speed `speed` through `field` (physical model). Depth is
/// spread along the path in proportion to horizontal distance, with the straight leg's slope.
ReferencePath plan_reference_path(const Eigen::Vector3d& start, const Eigen::Vector3d& goal, const CurrentField& field,
                                  double speed, const ReferencePlannerOptions& options = {});

}  // namespace auvplan
