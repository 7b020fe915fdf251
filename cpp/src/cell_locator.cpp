#include "auvplan/detail/cell_locator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "auvplan/detail/check.hpp"

namespace auvplan::detail {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
/// How far outside [0, 1] a cell fraction may be and still count as inside (round-off on shared edges).
constexpr double kEdgeTolerance = 1e-9;
}  // namespace

CellLocator::CellLocator(Eigen::MatrixXd px, Eigen::MatrixXd py) : px_(std::move(px)), py_(std::move(py)) {
    const Eigen::Index ny = px_.rows(), nx = px_.cols();
    if (ny < 2 || nx < 2)
        fail_argument("px.shape", "(" + std::to_string(ny) + "," + std::to_string(nx) + ")",
                      "the grid needs at least 2 x 2 nodes");
    if (py_.rows() != ny || py_.cols() != nx)
        fail_argument("py.shape", "(" + std::to_string(py_.rows()) + "," + std::to_string(py_.cols()) + ")",
                      "must equal px.shape (" + std::to_string(ny) + "," + std::to_string(nx) + ")");
    // Cells with four finite corners, and their common bounding box.
    const Eigen::Index ncx = nx - 1, ncy = ny - 1;
    auto corners_finite = [&](Eigen::Index i, Eigen::Index j) {
        return std::isfinite(px_(j, i)) && std::isfinite(px_(j, i + 1)) && std::isfinite(px_(j + 1, i)) &&
               std::isfinite(px_(j + 1, i + 1)) && std::isfinite(py_(j, i)) && std::isfinite(py_(j, i + 1)) &&
               std::isfinite(py_(j + 1, i)) && std::isfinite(py_(j + 1, i + 1));
    };
    double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin, ymin = xmin, ymax = -xmin;
    long valid = 0;
    for (Eigen::Index j = 0; j < ncy; ++j)
        for (Eigen::Index i = 0; i < ncx; ++i) {
            if (!corners_finite(i, j)) continue;
            ++valid;
            for (Eigen::Index dj = 0; dj < 2; ++dj)
                for (Eigen::Index di = 0; di < 2; ++di) {
                    xmin = std::min(xmin, px_(j + dj, i + di));
                    xmax = std::max(xmax, px_(j + dj, i + di));
                    ymin = std::min(ymin, py_(j + dj, i + di));
                    ymax = std::max(ymax, py_(j + dj, i + di));
                }
        }
    if (valid == 0) fail_argument("px, py", "no cell with four finite corners", "the grid holds no area");
    if (!(xmax > xmin && ymax > ymin))
        fail_argument("px, py", "a degenerate grid", "the node positions span no area");
    if (ncx * ncy > std::numeric_limits<int>::max() / 4)
        fail_argument("px.shape", std::to_string(ny) + " x " + std::to_string(nx), "the grid is too large");

    // About one cell per bucket, at most 4 buckets per cell.
    x0_ = xmin;
    y0_ = ymin;
    bucket_ = std::sqrt((xmax - xmin) * (ymax - ymin) / static_cast<double>(valid));
    for (;;) {
        nbx_ = static_cast<Eigen::Index>((xmax - xmin) / bucket_) + 1;
        nby_ = static_cast<Eigen::Index>((ymax - ymin) / bucket_) + 1;
        if (nbx_ * nby_ <= 4 * valid + 64) break;
        bucket_ *= 1.5;
    }
    auto bucket_range = [&](Eigen::Index i, Eigen::Index j, Eigen::Index& bx0, Eigen::Index& bx1, Eigen::Index& by0,
                            Eigen::Index& by1) {
        const double cx0 = std::min({px_(j, i), px_(j, i + 1), px_(j + 1, i), px_(j + 1, i + 1)});
        const double cx1 = std::max({px_(j, i), px_(j, i + 1), px_(j + 1, i), px_(j + 1, i + 1)});
        const double cy0 = std::min({py_(j, i), py_(j, i + 1), py_(j + 1, i), py_(j + 1, i + 1)});
        const double cy1 = std::max({py_(j, i), py_(j, i + 1), py_(j + 1, i), py_(j + 1, i + 1)});
        bx0 = std::clamp<Eigen::Index>(static_cast<Eigen::Index>((cx0 - x0_) / bucket_), 0, nbx_ - 1);
        bx1 = std::clamp<Eigen::Index>(static_cast<Eigen::Index>((cx1 - x0_) / bucket_), 0, nbx_ - 1);
        by0 = std::clamp<Eigen::Index>(static_cast<Eigen::Index>((cy0 - y0_) / bucket_), 0, nby_ - 1);
        by1 = std::clamp<Eigen::Index>(static_cast<Eigen::Index>((cy1 - y0_) / bucket_), 0, nby_ - 1);
    };
    std::vector<int> count(static_cast<std::size_t>(nbx_ * nby_) + 1, 0);
    for (int pass = 0; pass < 2; ++pass) {
        if (pass == 1) {
            start_.assign(count.size(), 0);
            for (std::size_t b = 1; b < count.size(); ++b) start_[b] = start_[b - 1] + count[b - 1];
            cells_.assign(static_cast<std::size_t>(start_.back()), 0);
            std::fill(count.begin(), count.end(), 0);
        }
        for (Eigen::Index j = 0; j < ncy; ++j)
            for (Eigen::Index i = 0; i < ncx; ++i) {
                if (!corners_finite(i, j)) continue;
                Eigen::Index bx0, bx1, by0, by1;
                bucket_range(i, j, bx0, bx1, by0, by1);
                for (Eigen::Index by = by0; by <= by1; ++by)
                    for (Eigen::Index bx = bx0; bx <= bx1; ++bx) {
                        const auto b = static_cast<std::size_t>(by * nbx_ + bx);
                        if (pass == 1) cells_[static_cast<std::size_t>(start_[b] + count[b])] = static_cast<int>(j * ncx + i);
                        ++count[b];
                    }
            }
    }
}

bool CellLocator::invert_cell(Eigen::Index i, Eigen::Index j, double x, double y, double& a,
                                          double& b) const {
    const double x00 = px_(j, i), y00 = py_(j, i);
    const double e1x = px_(j, i + 1) - x00, e1y = py_(j, i + 1) - y00;
    const double e2x = px_(j + 1, i) - x00, e2y = py_(j + 1, i) - y00;
    const double e3x = px_(j + 1, i + 1) - px_(j, i + 1) - px_(j + 1, i) + x00;
    const double e3y = py_(j + 1, i + 1) - py_(j, i + 1) - py_(j + 1, i) + y00;
    const double qx = x - x00, qy = y - y00;
    // Start from the parallelogram's answer (exact when e3 = 0), then Newton on the bilinear map.
    double det = e1x * e2y - e1y * e2x;
    if (det == 0.0) { a = b = kNaN; return false; }
    a = (qx * e2y - qy * e2x) / det;
    b = (e1x * qy - e1y * qx) / det;
    for (int it = 0; it < 12 && (e3x != 0.0 || e3y != 0.0); ++it) {
        const double rx = a * e1x + b * e2x + a * b * e3x - qx;
        const double ry = a * e1y + b * e2y + a * b * e3y - qy;
        const double jax = e1x + b * e3x, jay = e1y + b * e3y;
        const double jbx = e2x + a * e3x, jby = e2y + a * e3y;
        det = jax * jby - jay * jbx;
        if (det == 0.0) { a = b = kNaN; return false; }
        const double da = (rx * jby - ry * jbx) / det, db = (jax * ry - jay * rx) / det;
        a -= da;
        b -= db;
        if (std::abs(da) + std::abs(db) < 1e-13) break;
    }
    return a >= -kEdgeTolerance && a <= 1.0 + kEdgeTolerance && b >= -kEdgeTolerance && b <= 1.0 + kEdgeTolerance;
}

void CellLocator::nearest_cell(double x, double y, Eigen::Index& ci, Eigen::Index& cj, double& ca,
                                           double& cb) const {
    // Rings of buckets around the point's (clamped) bucket until one holds cells, plus one ring
    // more; among their cells, the point of each cell nearest to (x, y) (Newton's answer clamped
    // into the cell, or a corner).
    const Eigen::Index ncx = px_.cols() - 1;
    const auto bx = std::clamp<Eigen::Index>(static_cast<Eigen::Index>(std::floor((x - x0_) / bucket_)), 0, nbx_ - 1);
    const auto by = std::clamp<Eigen::Index>(static_cast<Eigen::Index>(std::floor((y - y0_) / bucket_)), 0, nby_ - 1);
    double best = std::numeric_limits<double>::infinity();
    Eigen::Index found_ring = -1;
    for (Eigen::Index r = 0; r <= std::max(nbx_, nby_); ++r) {
        if (found_ring >= 0 && r > found_ring + 1) break;
        for (Eigen::Index yy = by - r; yy <= by + r; ++yy)
            for (Eigen::Index xx = bx - r; xx <= bx + r; ++xx) {
                if (std::max(std::abs(yy - by), std::abs(xx - bx)) != r) continue;  // the ring only
                if (xx < 0 || yy < 0 || xx >= nbx_ || yy >= nby_) continue;
                const auto b = static_cast<std::size_t>(yy * nbx_ + xx);
                for (int k = start_[b]; k < start_[b + 1]; ++k) {
                    const Eigen::Index i = cells_[static_cast<std::size_t>(k)] % ncx;
                    const Eigen::Index j = cells_[static_cast<std::size_t>(k)] / ncx;
                    double a, bb;
                    invert_cell(i, j, x, y, a, bb);
                    double cand[5][2] = {{0, 0}, {1, 0}, {0, 1}, {1, 1}, {0.5, 0.5}};
                    const int n = std::isfinite(a) && std::isfinite(bb) ? 5 : 4;
                    if (n == 5) { cand[4][0] = std::clamp(a, 0.0, 1.0); cand[4][1] = std::clamp(bb, 0.0, 1.0); }
                    for (int c = 0; c < n; ++c) {
                        const double fa = cand[c][0], fb = cand[c][1];
                        const double qx = (1 - fa) * (1 - fb) * px_(j, i) + fa * (1 - fb) * px_(j, i + 1) +
                                          (1 - fa) * fb * px_(j + 1, i) + fa * fb * px_(j + 1, i + 1);
                        const double qy = (1 - fa) * (1 - fb) * py_(j, i) + fa * (1 - fb) * py_(j, i + 1) +
                                          (1 - fa) * fb * py_(j + 1, i) + fa * fb * py_(j + 1, i + 1);
                        const double d = (qx - x) * (qx - x) + (qy - y) * (qy - y);
                        if (d < best) { best = d; ci = i; cj = j; ca = fa; cb = fb; }
                    }
                    if (found_ring < 0) found_ring = r;
                }
            }
    }
}

bool CellLocator::find_cell(double x, double y, double& gi, double& gj) const {
    const Eigen::Index ncx = px_.cols() - 1;
    const double fx = (x - x0_) / bucket_, fy = (y - y0_) / bucket_;
    if (!(fx >= 0.0 && fy >= 0.0 && fx < static_cast<double>(nbx_) && fy < static_cast<double>(nby_))) return false;
    const auto b = static_cast<std::size_t>(static_cast<Eigen::Index>(fy) * nbx_ + static_cast<Eigen::Index>(fx));
    for (int k = start_[b]; k < start_[b + 1]; ++k) {
        const Eigen::Index i = cells_[static_cast<std::size_t>(k)] % ncx;
        const Eigen::Index j = cells_[static_cast<std::size_t>(k)] / ncx;
        // The cell's bounding box first: most candidates of a bucket are ruled out without Newton.
        const double x00 = px_(j, i), x10 = px_(j, i + 1), x01 = px_(j + 1, i), x11 = px_(j + 1, i + 1);
        if ((x < x00 && x < x10 && x < x01 && x < x11) || (x > x00 && x > x10 && x > x01 && x > x11)) continue;
        const double y00 = py_(j, i), y10 = py_(j, i + 1), y01 = py_(j + 1, i), y11 = py_(j + 1, i + 1);
        if ((y < y00 && y < y10 && y < y01 && y < y11) || (y > y00 && y > y10 && y > y01 && y > y11)) continue;
        double a, bb;
        if (invert_cell(i, j, x, y, a, bb)) {
            gi = static_cast<double>(i) + std::clamp(a, 0.0, 1.0);
            gj = static_cast<double>(j) + std::clamp(bb, 0.0, 1.0);
            return true;
        }
    }
    return false;
}

bool CellLocator::grid_position(double x, double y, double& gi, double& gj) const {
    if (find_cell(x, y, gi, gj)) return true;
    if (!(std::isfinite(x) && std::isfinite(y))) { gi = gj = kNaN; return false; }
    Eigen::Index i = 0, j = 0;
    double a = 0.0, bb = 0.0;
    nearest_cell(x, y, i, j, a, bb);
    gi = static_cast<double>(i) + a;
    gj = static_cast<double>(j) + bb;
    return false;
}

}  // namespace auvplan::detail
