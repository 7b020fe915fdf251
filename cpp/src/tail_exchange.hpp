#pragma once
// Tail exchange between two routes with the same target (the 2-opt* of vehicle routing): route a
// keeps its stops up to a cut and goes on with route b's stops after a cut of b, and b the other
// way. It moves whole runs of nodes from one vehicle to another in one step, where moves of single
// stops would each have to pay off on their own. Not public.
#include <cstddef>
#include <vector>

namespace auvplan::detail {

struct TailCut {
    std::size_t a = 0;  ///< route a keeps its stops 0 .. a, then b's stops after b
    std::size_t b = 0;
    double time = 0.0;  ///< the two new routes' times summed
};

/// The tail exchange of stops `a` and `b` (start first, target last, both with the same target)
/// that saves the most time, each new route within its limit, flown by a with a_leg(u, v) and by b
/// with b_leg(u, v); false when none saves more than `tiny`. O(|a| |b|) leg look-ups.
template <class LegA, class LegB>
bool best_tail_exchange(const std::vector<int>& a, const std::vector<int>& b, const LegA& a_leg, const LegB& b_leg,
                        double a_limit, double b_limit, double tiny, TailCut& out) {
    if (a.size() < 2 || b.size() < 2) return false;
    // Each route's time up to stop i, and from stop i to the target flown by the other vehicle.
    std::vector<double> a_head(a.size(), 0.0), b_head(b.size(), 0.0), a_rest_by_b(a.size(), 0.0), b_rest_by_a(b.size(), 0.0);
    for (std::size_t i = 1; i < a.size(); ++i) a_head[i] = a_head[i - 1] + a_leg(a[i - 1], a[i]);
    for (std::size_t i = 1; i < b.size(); ++i) b_head[i] = b_head[i - 1] + b_leg(b[i - 1], b[i]);
    for (std::size_t i = a.size() - 1; i-- > 0;) a_rest_by_b[i] = a_rest_by_b[i + 1] + b_leg(a[i], a[i + 1]);
    for (std::size_t i = b.size() - 1; i-- > 0;) b_rest_by_a[i] = b_rest_by_a[i + 1] + a_leg(b[i], b[i + 1]);
    const double before = a_head.back() + b_head.back();
    double best = before - tiny;
    bool found = false;
    for (std::size_t p = 0; p + 1 < a.size(); ++p)
        for (std::size_t q = 0; q + 1 < b.size(); ++q) {
            const double ta = a_head[p] + a_leg(a[p], b[q + 1]) + b_rest_by_a[q + 1];
            if (!(ta <= a_limit)) continue;
            const double tb = b_head[q] + b_leg(b[q], a[p + 1]) + a_rest_by_b[p + 1];
            if (!(tb <= b_limit) || !(ta + tb < best)) continue;
            best = ta + tb;
            out = {p, q, best};
            found = true;
        }
    return found;
}

/// Stops 0 .. cut of `head`, then the stops of `tail` after tail_cut.
inline std::vector<int> joined_at(const std::vector<int>& head, std::size_t cut, const std::vector<int>& tail,
                                  std::size_t tail_cut) {
    std::vector<int> out(head.begin(), head.begin() + static_cast<std::ptrdiff_t>(cut + 1));
    out.insert(out.end(), tail.begin() + static_cast<std::ptrdiff_t>(tail_cut + 1), tail.end());
    return out;
}

}  // namespace auvplan::detail
