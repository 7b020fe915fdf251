#include "auvplan/detail/polygon_index.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "auvplan/detail/check.hpp"

namespace auvplan::detail {

namespace {
inline double orient(double ax, double ay, double bx, double by, double cx, double cy) {
    return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
}

inline bool between(double a, double b, double c) { return std::min(a, b) <= c && c <= std::max(a, b); }

/// Closed segments a-b and c-d share a point.
bool segments_meet(double ax, double ay, double bx, double by, double cx, double cy, double dx, double dy) {
    const double o1 = orient(ax, ay, bx, by, cx, cy), o2 = orient(ax, ay, bx, by, dx, dy);
    const double o3 = orient(cx, cy, dx, dy, ax, ay), o4 = orient(cx, cy, dx, dy, bx, by);
    if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0))) return true;
    if (o1 == 0 && between(ax, bx, cx) && between(ay, by, cy)) return true;
    if (o2 == 0 && between(ax, bx, dx) && between(ay, by, dy)) return true;
    if (o3 == 0 && between(cx, dx, ax) && between(cy, dy, ay)) return true;
    if (o4 == 0 && between(cx, dx, bx) && between(cy, dy, by)) return true;
    return false;
}
}  // namespace

PolygonIndex::PolygonIndex(const std::vector<Eigen::MatrixX2d>& rings) {
    double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin, ymin = xmin, ymax = -xmin;
    for (std::size_t r = 0; r < rings.size(); ++r) {
        const Eigen::MatrixX2d& ring = rings[r];
        Eigen::Index n = ring.rows();
        if (n >= 2 && ring.row(0) == ring.row(n - 1)) --n;  // an explicitly closed ring
        if (n < 3) fail_argument("rings[" + std::to_string(r) + "].shape[0]", ring.rows(), "a ring needs at least 3 vertices");
        if (!ring.allFinite()) fail_argument("rings[" + std::to_string(r) + "]", "non-finite vertex", "must be finite");
        for (Eigen::Index k = 0; k < n; ++k) {
            const Eigen::Index l = (k + 1) % n;
            edges_.push_back({ring(k, 0), ring(k, 1), ring(l, 0), ring(l, 1)});
            xmin = std::min(xmin, ring(k, 0));
            xmax = std::max(xmax, ring(k, 0));
            ymin = std::min(ymin, ring(k, 1));
            ymax = std::max(ymax, ring(k, 1));
        }
    }
    if (edges_.empty()) return;
    if (!(xmax > xmin && ymax > ymin)) fail_argument("rings", "a degenerate polygon", "the rings enclose no area");
    // About four cells per edge, at most 256 x 256 (a coastline of many vertices gets the finest).
    const double pad = 1e-9 * std::max(xmax - xmin, ymax - ymin);
    x0_ = xmin - pad;
    y0_ = ymin - pad;
    const double w = xmax - xmin + 2 * pad, hgt = ymax - ymin + 2 * pad;
    const double target = std::clamp(4.0 * static_cast<double>(edges_.size()), 16.0, 65536.0);
    h_ = std::max(std::sqrt(w * hgt / target), std::max(w, hgt) / 256.0);
    nx_ = std::max(1, static_cast<int>(std::ceil(w / h_)));
    ny_ = std::max(1, static_cast<int>(std::ceil(hgt / h_)));

    std::vector<int> count(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
    for (int pass = 0; pass < 2; ++pass) {
        if (pass == 1) {
            start_.assign(count.size(), 0);
            for (std::size_t c = 1; c < count.size(); ++c) start_[c] = start_[c - 1] + count[c - 1];
            cell_edges_.assign(static_cast<std::size_t>(start_.back()), 0);
            std::fill(count.begin(), count.end(), 0);
        }
        for (std::size_t e = 0; e < edges_.size(); ++e) {
            const Edge& g = edges_[e];
            walk(g.x0, g.y0, g.x1, g.y1, [&](int i, int j) {
                const auto c = static_cast<std::size_t>(j) * nx_ + i;
                if (pass == 1) cell_edges_[static_cast<std::size_t>(start_[c] + count[c])] = static_cast<int>(e);
                ++count[c];
            });
        }
    }
    // Cell centres by scanlines: crossings of each row's centre line, the even-odd rule (half-open
    // in y, so a vertex on the line counts once).
    centre_inside_.assign(static_cast<std::size_t>(nx_) * ny_, 0);
    std::vector<double> xs;
    for (int j = 0; j < ny_; ++j) {
        const double yc = y0_ + (j + 0.5) * h_;
        xs.clear();
        for (const Edge& g : edges_)
            if ((g.y0 > yc) != (g.y1 > yc)) xs.push_back(g.x0 + (yc - g.y0) / (g.y1 - g.y0) * (g.x1 - g.x0));
        std::sort(xs.begin(), xs.end());
        std::size_t k = 0;
        for (int i = 0; i < nx_; ++i) {
            const double xc = x0_ + (i + 0.5) * h_;
            while (k < xs.size() && xs[k] < xc) ++k;
            centre_inside_[static_cast<std::size_t>(j) * nx_ + i] = static_cast<char>(k % 2);
        }
    }
}

template <typename F>
void PolygonIndex::walk(double ax, double ay, double bx, double by, F&& f) const {
    // In cell units, clipped to [0, nx] x [0, ny] (Liang-Barsky), then a grid walk (Amanatides-Woo).
    double fx0 = (ax - x0_) / h_, fy0 = (ay - y0_) / h_, fx1 = (bx - x0_) / h_, fy1 = (by - y0_) / h_;
    double t0 = 0.0, t1 = 1.0;
    const double dx = fx1 - fx0, dy = fy1 - fy0;
    const double p[4] = {-dx, dx, -dy, dy}, q[4] = {fx0, nx_ - fx0, fy0, ny_ - fy0};
    for (int k = 0; k < 4; ++k) {
        if (p[k] == 0.0) {
            if (q[k] < 0.0) return;
        } else {
            const double r = q[k] / p[k];
            if (p[k] < 0.0) t0 = std::max(t0, r);
            else t1 = std::min(t1, r);
        }
    }
    if (t0 > t1) return;
    const double sx = fx0 + t0 * dx, sy = fy0 + t0 * dy, ex = fx0 + t1 * dx, ey = fy0 + t1 * dy;
    int i = std::clamp(static_cast<int>(std::floor(sx)), 0, nx_ - 1), j = std::clamp(static_cast<int>(std::floor(sy)), 0, ny_ - 1);
    const int ie = std::clamp(static_cast<int>(std::floor(ex)), 0, nx_ - 1), je = std::clamp(static_cast<int>(std::floor(ey)), 0, ny_ - 1);
    const int di = dx > 0 ? 1 : -1, dj = dy > 0 ? 1 : -1;
    constexpr double kInf = std::numeric_limits<double>::infinity();
    double tmx = dx != 0.0 ? ((di > 0 ? i + 1 : i) - sx) / dx : kInf, tmy = dy != 0.0 ? ((dj > 0 ? j + 1 : j) - sy) / dy : kInf;
    const double tdx = dx != 0.0 ? di / dx : kInf, tdy = dy != 0.0 ? dj / dy : kInf;
    for (int steps = 0; steps <= nx_ + ny_ + 2; ++steps) {
        f(i, j);
        if (i == ie && j == je) return;
        if (tmx < tmy) {
            i += di;
            tmx += tdx;
        } else {
            j += dj;
            tmy += tdy;
        }
        if (i < 0 || j < 0 || i >= nx_ || j >= ny_) return;
    }
}

bool PolygonIndex::contains(double x, double y) const {
    if (edges_.empty()) return false;
    const double fx = (x - x0_) / h_, fy = (y - y0_) / h_;
    if (!(fx >= 0.0 && fy >= 0.0 && fx < nx_ && fy < ny_)) return false;  // also NaN
    const int i = static_cast<int>(fx), j = static_cast<int>(fy);
    const auto c = static_cast<std::size_t>(j) * nx_ + i;
    bool inside = centre_inside_[c] != 0;
    const double cx = x0_ + (i + 0.5) * h_, cy = y0_ + (j + 0.5) * h_;
    for (int k = start_[c]; k < start_[c + 1]; ++k) {
        const Edge& g = edges_[static_cast<std::size_t>(cell_edges_[static_cast<std::size_t>(k)])];
        // Does the edge separate the point from the centre? Sides counted half-open, consistently.
        const bool su = orient(x, y, cx, cy, g.x0, g.y0) > 0, sw = orient(x, y, cx, cy, g.x1, g.y1) > 0;
        if (su == sw) continue;
        const bool sp = orient(g.x0, g.y0, g.x1, g.y1, x, y) > 0, sc = orient(g.x0, g.y0, g.x1, g.y1, cx, cy) > 0;
        if (sp != sc) inside = !inside;
    }
    return inside;
}

bool PolygonIndex::box_clear(double x0, double y0, double x1, double y1) const {
    if (edges_.empty()) return true;
    if (!(x0 <= x1 && y0 <= y1)) return false;                                  // also NaN
    if (x1 < x0_ || x0 > x_max() || y1 < y0_ || y0 > y_max()) return true;  // beside the rings
    const int i0 = std::clamp(static_cast<int>(std::floor((x0 - x0_) / h_)), 0, nx_ - 1);
    const int i1 = std::clamp(static_cast<int>(std::floor((x1 - x0_) / h_)), 0, nx_ - 1);
    const int j0 = std::clamp(static_cast<int>(std::floor((y0 - y0_) / h_)), 0, ny_ - 1);
    const int j1 = std::clamp(static_cast<int>(std::floor((y1 - y0_) / h_)), 0, ny_ - 1);
    // Cells without edges are wholly inside or wholly outside, and a block of them all alike.
    for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) {
            const auto c = static_cast<std::size_t>(j) * nx_ + i;
            if (start_[c + 1] > start_[c]) return false;
        }
    return centre_inside_[static_cast<std::size_t>(j0) * nx_ + i0] == 0;
}

bool PolygonIndex::meets_segment(double ax, double ay, double bx, double by) const {
    if (edges_.empty()) return false;
    if (std::max(ax, bx) < x0_ || std::min(ax, bx) > x_max() || std::max(ay, by) < y0_ || std::min(ay, by) > y_max())
        return false;
    if (contains(ax, ay) || contains(bx, by)) return true;
    bool met = false;
    walk(ax, ay, bx, by, [&](int i, int j) {
        if (met) return;
        const auto c = static_cast<std::size_t>(j) * nx_ + i;
        for (int k = start_[c]; k < start_[c + 1] && !met; ++k) {
            const Edge& g = edges_[static_cast<std::size_t>(cell_edges_[static_cast<std::size_t>(k)])];
            met = segments_meet(ax, ay, bx, by, g.x0, g.y0, g.x1, g.y1);
        }
    });
    return met;
}

}  // namespace auvplan::detail
