#include "auvplan/solvers.hpp"

#include <algorithm>

#include "auvplan/detail/check.hpp"

namespace auvplan {

std::vector<SolverEntry> solver_registry() {
    std::vector<SolverEntry> entries{
        {"foa+ls", {"route"}, "the FOA with local search on its routes, then iterated local search (the route planner's default)"},
        {"foa", {"route", "local_path", "minimize"}, "the Firefly Optimisation Algorithm (the paper's solver)"}};
    for (const auto& a : nlopt_algorithms())
        entries.push_back({"nlopt:" + a, {"route", "local_path", "minimize"}, "NLopt's " + a});
    return entries;
}

std::vector<std::string> solver_names(const std::string& planner) {
    if (!planner.empty() && planner != "route" && planner != "local_path" && planner != "minimize")
        detail::fail_argument("planner", "'" + planner + "'", "unknown planner; known: route, local_path, minimize");
    std::vector<std::string> names;
    for (const auto& e : solver_registry())
        if (planner.empty() || std::find(e.planners.begin(), e.planners.end(), planner) != e.planners.end())
            names.push_back(e.name);
    return names;
}

void check_solver(const std::string& name, const std::string& planner) {
    const auto known = solver_names(planner);
    if (std::find(known.begin(), known.end(), name) != known.end()) return;
    std::string list;
    for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
    const std::string who = planner == "route" ? "the route planner" : planner == "local_path" ? "the local path planner" : "minimize";
    detail::fail_argument("solver", "'" + name + "'", "unknown solver for " + who + "; it accepts: " + list);
}

std::unique_ptr<Optimizer> make_optimizer(const std::string& name, const SolverSettings& settings) {
    if (name == "foa") return std::make_unique<FireflyOptimizer>(settings.foa);
    const std::string prefix = "nlopt:";
    if (name.rfind(prefix, 0) == 0) {
        const std::string algorithm = name.substr(prefix.size());
        const auto known = nlopt_algorithms();
        if (std::find(known.begin(), known.end(), algorithm) != known.end()) {
            NloptOptions o = settings.nlopt;
            o.algorithm = algorithm;
            return std::make_unique<NloptOptimizer>(o);
        }
    }
    check_solver(name, "minimize");  // throws: the name is none of the optimisers'
    return nullptr;
}

}  // namespace auvplan
