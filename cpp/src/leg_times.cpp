#include "leg_times.hpp"

#include <algorithm>
#include <functional>
#include <queue>
#include <utility>

namespace auvplan::detail {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

LegTimes::LegTimes(const std::vector<std::vector<Arc>>& out, const std::vector<int>& reachable, const std::vector<int>& position,
                   std::size_t near)
    : position_(position), r_(reachable.size()), arcs_(r_), near_(r_) {
    std::vector<std::vector<Settled>> tables(r_);
    for (std::size_t i = 0; i < r_; ++i) {
        for (const Arc& a : out[static_cast<std::size_t>(reachable[i])])
            if (position_[static_cast<std::size_t>(a.to)] >= 0) arcs_[i].push_back(a);
        // By head, the fastest of parallel edges first.
        std::sort(arcs_[i].begin(), arcs_[i].end(), [](const Arc& x, const Arc& y) {
            return x.to < y.to || (x.to == y.to && (x.time < y.time || (x.time == y.time && x.edge < y.edge)));
        });
    }
    // A bounded Dijkstra from every node: it settles the node and its `near` nearest. Arcs longer
    // than the near-th fastest direct arc cannot reach a nearer node, so they are not relaxed
    // (on a complete graph this makes each search near² instead of n·near).
    std::vector<double> time(position_.size(), kInf);
    std::vector<int> previous(position_.size(), -1), via(position_.size(), -1), touched;
    std::vector<double> heads;
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
    for (std::size_t i = 0; i < r_; ++i) {
        const int source = reachable[i];
        double radius = kInf;
        heads.clear();
        for (std::size_t k = 0; k < arcs_[i].size(); ++k)
            if (arcs_[i][k].to != source && (k == 0 || arcs_[i][k].to != arcs_[i][k - 1].to)) heads.push_back(arcs_[i][k].time);
        if (heads.size() >= near && near > 0) {
            std::nth_element(heads.begin(), heads.begin() + static_cast<std::ptrdiff_t>(near - 1), heads.end());
            radius = heads[near - 1];
        }
        for (int v : touched) time[static_cast<std::size_t>(v)] = kInf;
        touched.clear();
        time[static_cast<std::size_t>(source)] = 0.0;
        previous[static_cast<std::size_t>(source)] = -1;
        via[static_cast<std::size_t>(source)] = -1;
        touched.push_back(source);
        queue = {};
        queue.push({0.0, source});
        std::vector<Settled>& table = tables[i];
        while (!queue.empty() && table.size() < near + 1) {
            const auto [t, u] = queue.top();
            queue.pop();
            if (t > time[static_cast<std::size_t>(u)]) continue;
            table.push_back({u, previous[static_cast<std::size_t>(u)], via[static_cast<std::size_t>(u)], t});
            if (u != source) near_[i].push_back(u);
            for (const Arc& a : arcs_[static_cast<std::size_t>(position_[static_cast<std::size_t>(u)])]) {
                const double ta = t + a.time;
                if (ta > radius || !(ta < time[static_cast<std::size_t>(a.to)])) continue;
                if (time[static_cast<std::size_t>(a.to)] == kInf) touched.push_back(a.to);
                time[static_cast<std::size_t>(a.to)] = ta;
                previous[static_cast<std::size_t>(a.to)] = u;
                via[static_cast<std::size_t>(a.to)] = a.edge;
                queue.push({ta, a.to});
            }
        }
        std::sort(table.begin(), table.end(), [](const Settled& x, const Settled& y) { return x.node < y.node; });
    }
    if (dense_fits(tables)) {
        dense_.assign(r_ * r_, kUnknown);
        single_.assign(r_ * r_, -1);
        for (std::size_t i = 0; i < r_; ++i) {
            double* row = dense_.data() + i * r_;
            int* edge = single_.data() + i * r_;
            for (const Arc& a : arcs_[i]) {  // by head, the fastest parallel edge first
                const auto j = static_cast<std::size_t>(position_[static_cast<std::size_t>(a.to)]);
                if (row[j] == kUnknown) row[j] = a.time, edge[j] = a.edge;
            }
            for (const Settled& s : tables[i]) {
                const auto j = static_cast<std::size_t>(position_[static_cast<std::size_t>(s.node)]);
                row[j] = s.time;
                edge[j] = s.previous == reachable[i] ? s.edge : -1;
            }
            // The rest of the row by a full search (sparse graphs: most pairs are neither near nor
            // joined by an edge), so that every lookup in the table is one read.
            if (std::find(row, row + r_, kUnknown) == row + r_) continue;
            for (int v : touched) time[static_cast<std::size_t>(v)] = kInf;
            touched.clear();
            time[static_cast<std::size_t>(reachable[i])] = 0.0;
            touched.push_back(reachable[i]);
            queue = {};
            queue.push({0.0, reachable[i]});
            while (!queue.empty()) {
                const auto [t, u] = queue.top();
                queue.pop();
                if (t > time[static_cast<std::size_t>(u)]) continue;
                const auto j = static_cast<std::size_t>(position_[static_cast<std::size_t>(u)]);
                if (row[j] == kUnknown) row[j] = t;
                for (const Arc& a : arcs_[j]) {
                    const double ta = t + a.time;
                    if (!(ta < time[static_cast<std::size_t>(a.to)])) continue;
                    if (time[static_cast<std::size_t>(a.to)] == kInf) touched.push_back(a.to);
                    time[static_cast<std::size_t>(a.to)] = ta;
                    queue.push({ta, a.to});
                }
            }
            std::replace(row, row + r_, kUnknown, kInf);  // no path
        }
        const std::size_t n = position_.size();
        if (n <= kDense) {
            std::vector<double> by_node(n * n, kUnknown);
            for (std::size_t v = 0; v < n; ++v) by_node[v * n + v] = 0.0;
            for (std::size_t i = 0; i < r_; ++i)
                for (std::size_t j = 0; j < r_; ++j)
                    if (i != j)
                        by_node[static_cast<std::size_t>(reachable[i]) * n + static_cast<std::size_t>(reachable[j])] = dense_[i * r_ + j];
            dense_ = std::move(by_node);
            by_node_ = true;
        }
    }
    // One array for all tables, the nodes apart: the lookups are a binary search over a few
    // contiguous ints.
    first_.push_back(0);
    for (const auto& table : tables) {
        for (const Settled& e : table) {
            settled_nodes_.push_back(e.node);
            settled_.push_back(e);
        }
        first_.push_back(settled_.size());
    }
}

bool LegTimes::dense_fits(const std::vector<std::vector<Settled>>& tables) const {
    if (r_ > kDense) return false;
    if (r_ <= kDenseAlways) return true;
    // The rows that neither the edges nor the near nodes fill need a full search each (sparse
    // graphs: all of them, complete graphs: none): their work bounds the table.
    std::vector<std::size_t> mark(r_, r_);
    std::size_t arcs = 0, searched = 0;
    for (std::size_t i = 0; i < r_; ++i) {
        std::size_t covered = 0;
        auto cover = [&](int v) {
            const auto j = static_cast<std::size_t>(position_[static_cast<std::size_t>(v)]);
            if (j != i && mark[j] != i) mark[j] = i, ++covered;
        };
        for (const Arc& a : arcs_[i]) cover(a.to);
        for (const Settled& s : tables[i]) cover(s.node);
        arcs += arcs_[i].size();
        searched += covered + 1 < r_;
    }
    return static_cast<double>(searched) * static_cast<double>(arcs) <= kDenseSearchWork;
}

const LegTimes::Settled* LegTimes::settled(int a, int b) const {
    const auto pa = static_cast<std::size_t>(position_[static_cast<std::size_t>(a)]);
    const int* lo = settled_nodes_.data() + first_[pa];
    const int* hi = settled_nodes_.data() + first_[pa + 1];
    const int* it = std::lower_bound(lo, hi, b);
    return it != hi && *it == b ? &settled_[static_cast<std::size_t>(it - settled_nodes_.data())] : nullptr;
}

const Arc* LegTimes::direct(int a, int b) const {
    const auto& arcs = arcs_[static_cast<std::size_t>(position_[static_cast<std::size_t>(a)])];
    const auto it = std::lower_bound(arcs.begin(), arcs.end(), b, [](const Arc& x, int node) { return x.to < node; });
    return it != arcs.end() && it->to == b ? &*it : nullptr;
}

double LegTimes::sparse_time(int a, int b) const {
    if (const Settled* s = settled(a, b)) return s->time;
    if (const Arc* arc = direct(a, b)) return arc->time;
    return kUnknown;
}

bool LegTimes::path(int a, int b, std::vector<int>& nodes, std::vector<int>& edges) const {
    if (a == b) return true;
    const int pa = position_[static_cast<std::size_t>(a)], pb = position_[static_cast<std::size_t>(b)];
    if (pa < 0 || pb < 0) return false;
    if (!single_.empty()) {
        const int e = single_[static_cast<std::size_t>(pa) * r_ + static_cast<std::size_t>(pb)];
        if (e >= 0) {
            nodes.push_back(b);
            edges.push_back(e);
            return true;
        }
    }
    if (const Settled* s = settled(a, b)) {
        const std::size_t first = nodes.size();
        for (; s->previous >= 0; s = settled(a, s->previous)) {
            nodes.push_back(s->node);
            edges.push_back(s->edge);
        }
        std::reverse(nodes.begin() + static_cast<std::ptrdiff_t>(first), nodes.end());
        std::reverse(edges.begin() + static_cast<std::ptrdiff_t>(first), edges.end());
        return true;
    }
    if (const Arc* arc = direct(a, b)) {
        nodes.push_back(b);
        edges.push_back(arc->edge);
        return true;
    }
    return false;
}

}  // namespace auvplan::detail
