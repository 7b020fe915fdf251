#include "route_pool.hpp"

#include <algorithm>
#include <numeric>
#include <utility>

namespace auvplan::detail {

std::size_t RoutePool::Key::operator()(const std::vector<int>& nodes) const {
    std::uint64_t h = 0x9e3779b97f4a7c15ULL ^ nodes.size();
    for (int v : nodes) {
        h ^= static_cast<std::uint64_t>(v) + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
    }
    return static_cast<std::size_t>(h);
}

RoutePool::RoutePool(std::vector<int> vehicle_class, int n_nodes)
    : vehicle_class_(std::move(vehicle_class)), n_nodes_(n_nodes) {
    const int classes = vehicle_class_.empty() ? 0 : *std::max_element(vehicle_class_.begin(), vehicle_class_.end()) + 1;
    classes_.resize(static_cast<std::size_t>(classes));
}

void RoutePool::add(std::size_t k, const Walk& walk, const std::vector<int>& credited, double score) {
    if (credited.empty() || !(score > 0.0)) return;
    Class& c = classes_[static_cast<std::size_t>(vehicle_class_[k])];
    if (c.entries.size() >= kCapacity) compact(c);
    const auto [it, fresh] = c.index.try_emplace(credited, c.entries.size());
    if (fresh) {
        c.entries.push_back({walk, score});
        c.credited.push_back(credited);
    } else if (walk.time < c.entries[it->second].walk.time) {
        c.entries[it->second].walk = walk;
    }
}

void RoutePool::compact(Class& c) {
    // The better half by score stays (a long search would otherwise keep every route it met).
    std::vector<std::size_t> order(c.entries.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    const auto half = order.begin() + static_cast<std::ptrdiff_t>(order.size() / 2);
    std::nth_element(order.begin(), half, order.end(),
                     [&](std::size_t a, std::size_t b) { return c.entries[a].score > c.entries[b].score; });
    order.erase(half, order.end());
    std::sort(order.begin(), order.end());
    Class kept;
    for (std::size_t i : order) {
        kept.index.emplace(c.credited[i], kept.entries.size());
        kept.entries.push_back(std::move(c.entries[i]));
        kept.credited.push_back(std::move(c.credited[i]));
    }
    c = std::move(kept);
}

std::size_t RoutePool::size() const {
    std::size_t n = 0;
    for (const auto& c : classes_) n += c.entries.size();
    return n;
}

bool RoutePool::pack(double better_than, long effort, std::vector<const Walk*>& out) const {
    const std::size_t vehicles = vehicle_class_.size();
    const std::size_t words = (static_cast<std::size_t>(n_nodes_) + 63) / 64;
    // Per class: the entries by score (then time), their credited nodes as bits.
    std::vector<std::vector<std::size_t>> sorted(classes_.size());
    std::vector<std::vector<std::uint64_t>> bits(classes_.size());
    std::vector<double> top(classes_.size(), 0.0);
    for (std::size_t c = 0; c < classes_.size(); ++c) {
        const auto& entries = classes_[c].entries;
        auto& order = sorted[c];
        order.resize(entries.size());
        std::iota(order.begin(), order.end(), std::size_t{0});
        std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
            if (entries[a].score != entries[b].score) return entries[a].score > entries[b].score;
            return entries[a].walk.time < entries[b].walk.time;
        });
        bits[c].assign(order.size() * words, 0);
        for (std::size_t i = 0; i < order.size(); ++i)
            for (int v : classes_[c].credited[order[i]])
                bits[c][i * words + static_cast<std::size_t>(v) / 64] |= std::uint64_t{1} << (static_cast<unsigned>(v) % 64);
        if (!order.empty()) top[c] = entries[order.front()].score;
    }
    // The vehicles grouped by class: within a class a later vehicle takes a later entry (the
    // vehicles are interchangeable), or none when the one before took none.
    std::vector<std::size_t> position(vehicles);
    std::iota(position.begin(), position.end(), std::size_t{0});
    std::stable_sort(position.begin(), position.end(),
                     [&](std::size_t a, std::size_t b) { return vehicle_class_[a] < vehicle_class_[b]; });
    std::vector<int> cls(vehicles), same_after(vehicles, 0);
    std::vector<double> others_after(vehicles, 0.0);  // the other classes' best entries, for the vehicles after
    for (std::size_t d = 0; d < vehicles; ++d) cls[d] = vehicle_class_[position[d]];
    for (std::size_t d = 0; d < vehicles; ++d)
        for (std::size_t e = d + 1; e < vehicles; ++e) {
            if (cls[e] == cls[d]) ++same_after[d];
            else others_after[d] += top[static_cast<std::size_t>(cls[e])];
        }
    constexpr long kNone = -1;
    std::vector<long> chosen(vehicles, kNone), best_choice;
    std::vector<std::uint64_t> used(words, 0);
    double best = better_than * (1 + 1e-12) + 1e-12;
    auto search = [&](auto&& self, std::size_t d, double sum) -> void {
        if (effort < 0) return;
        if (d == vehicles) {
            if (sum > best) best = sum, best_choice = chosen;
            return;
        }
        const auto c = static_cast<std::size_t>(cls[d]);
        const bool first = d == 0 || cls[d - 1] != cls[d];
        if (first || chosen[d - 1] != kNone) {
            const std::size_t from = first ? 0 : static_cast<std::size_t>(chosen[d - 1]) + 1;
            const auto& entries = classes_[c].entries;
            for (std::size_t i = from; i < sorted[c].size(); ++i) {
                const double s = entries[sorted[c][i]].score;
                if (sum + s * (1 + same_after[d]) + others_after[d] <= best) break;  // the rest score less
                if (--effort < 0) return;
                const std::uint64_t* b = &bits[c][i * words];
                bool disjoint = true;
                for (std::size_t w = 0; w < words && disjoint; ++w) disjoint = (used[w] & b[w]) == 0;
                if (!disjoint) continue;
                for (std::size_t w = 0; w < words; ++w) used[w] |= b[w];
                chosen[d] = static_cast<long>(i);
                self(self, d + 1, sum + s);
                for (std::size_t w = 0; w < words; ++w) used[w] &= ~b[w];
            }
        }
        // No route of the pool for this vehicle (nor for the rest of its class).
        if (sum + others_after[d] > best) {
            chosen[d] = kNone;
            self(self, d + 1, sum);
        }
        chosen[d] = kNone;
    };
    search(search, 0, 0.0);
    if (best_choice.empty()) return false;
    out.assign(vehicles, nullptr);
    for (std::size_t d = 0; d < vehicles; ++d)
        if (best_choice[d] != kNone) {
            const auto c = static_cast<std::size_t>(cls[d]);
            out[position[d]] = &classes_[c].entries[sorted[c][static_cast<std::size_t>(best_choice[d])]].walk;
        }
    return true;
}

}  // namespace auvplan::detail
