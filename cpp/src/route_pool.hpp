#pragma once
// Route recombination for the fleet search (after Kim, Li & Lim's route recombination for the
// team orienteering problem, 2013): the routes the iterated local search met are kept, and a set
// packing picks one per vehicle, their credited nodes disjoint, for the most score. A route found
// in one chain can so join routes found in another: the local search moves a few stops at a time
// and rarely reaches the fleet that combines two far-apart local optima. Not public.
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "route_search.hpp"

namespace auvplan::detail {

class RoutePool {
public:
    /// vehicle_class[k]: vehicles of one class (the same start, target, battery, edge times and
    /// removed edges) can fly each other's routes.
    RoutePool(std::vector<int> vehicle_class, int n_nodes);

    /// Keeps a walk of vehicle k whose credited nodes (those it scores for the fleet) are
    /// `credited`, sorted, worth `score`: for each set of credited nodes the fastest walk. A
    /// class holds at most kCapacity walks: when full, the better half by score is kept.
    void add(std::size_t k, const Walk& walk, const std::vector<int>& credited, double score);

    /// One walk per vehicle (null: the vehicle flies no route of the pool), their credited nodes
    /// disjoint, scoring more than `better_than` in sum, the most found by a branch and bound of at
    /// most `effort` steps (the routes in order of score, so the best packs come first). false
    /// when none scores more.
    bool pack(double better_than, long effort, std::vector<const Walk*>& out) const;

    std::size_t size() const;

    static constexpr std::size_t kCapacity = 20000;

private:
    struct Entry {
        Walk walk;
        double score;
    };
    struct Key {
        std::size_t operator()(const std::vector<int>& nodes) const;
    };
    struct Class {
        std::vector<Entry> entries;
        std::vector<std::vector<int>> credited;  ///< per entry
        std::unordered_map<std::vector<int>, std::size_t, Key> index;
    };
    static void compact(Class& c);
    std::vector<int> vehicle_class_;
    std::vector<Class> classes_;
    int n_nodes_;
};

}  // namespace auvplan::detail
