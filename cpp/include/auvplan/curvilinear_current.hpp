#pragma once
// A current map on the data's own grid, read where the data are: a curvilinear (or projected,
// or lon/lat) grid whose nodes sit at given positions in the local frame. Ocean models store
// currents on such grids (ROMS and CROCO on orthogonal curvilinear grids, NEMO on ORCA grids,
// polar models on stereographic planes, Copernicus and HYCOM on lon/lat); resampling them onto
// a regular x/y grid interpolates twice, erodes coasts and loses accuracy, so the field keeps
// the native nodes and inverts their bilinear map at every lookup.
#include <vector>

#include <Eigen/Core>

#include "auvplan/current.hpp"
#include "auvplan/detail/cell_locator.hpp"
#include "auvplan/detail/gridded_values.hpp"

namespace auvplan {

/// A current on an (ny, nx) logical grid of nodes at positions (px, py) (m, local frame): a
/// point's grid position (i + a, j + b) is found by inverting the bilinear map of the cell that
/// holds it (Newton on the cell's four corners), then the values are bilinear in (a, b) with the
/// land rule of GridCurrentField (a point is land exactly when its nearest node in grid-index
/// space is; wet corners only otherwise), linear in depth and time. Velocities are in the
/// frame's components (u along x, v along y). Cells with a non-finite corner position hold no
/// point. Outside every cell, and past the time axis, the policy applies: Clamp takes the
/// nearest point of the grid (and the nearest time), Zero still water, Error no data (NaN for
/// the planners, DomainError from velocity()).
class CurvilinearCurrentField final : public CurrentField {
public:
    /// px, py (ny, nx) node positions (m); z (nz) depth levels (m, positive down); t (nt) times
    /// (s); u, v hold nt * nz snapshots of (ny, nx), snapshot k * nz + l at t[k] and z[l].
    CurvilinearCurrentField(Eigen::MatrixXd px, Eigen::MatrixXd py, Eigen::VectorXd z, Eigen::VectorXd t,
                            const std::vector<Eigen::MatrixXd>& u, const std::vector<Eigen::MatrixXd>& v,
                            OutOfDomain policy = OutOfDomain::Error);

    using CurrentField::velocity;
    Velocity2 velocity(double x, double y, double z, double t) const override;
    Velocity2 sample(double x, double y, double z, double t) const override;
    bool is_steady() const override { return values_.is_steady(); }
    bool has_gaps() const override { return values_.has_nan() || policy_ == OutOfDomain::Error; }
    OutOfDomain policy() const override { return policy_; }
    double time_begin() const override { return values_.time_begin(); }
    double time_end() const override { return values_.time_end(); }

    /// The grid position (i + a, j + b) of (x, y): false when no cell holds the point (then the
    /// position is that of the nearest point of the grid).
    bool grid_position(double x, double y, double& gi, double& gj) const;

    const Eigen::MatrixXd& px() const { return locator_.px(); }
    const Eigen::MatrixXd& py() const { return locator_.py(); }
    const Eigen::VectorXd& z() const { return values_.z(); }
    const Eigen::VectorXd& t() const { return values_.t(); }

private:
    Velocity2 lookup(double x, double y, double z, double t, bool raise) const;
    [[noreturn, gnu::cold, gnu::noinline]] void throw_outside(double x, double y, double t, bool in_space) const;

    OutOfDomain policy_;
    detail::CellLocator locator_;
    detail::GriddedValues values_;
};

}  // namespace auvplan
