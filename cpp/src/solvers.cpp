#include "auvplan/solvers.hpp"

#include <algorithm>

#include "auvplan/detail/check.hpp"

namespace auvplan {

std::vector<std::string> solver_names() {
    std::vector<std::string> names{"foa"};
    for (const auto& a : nlopt_algorithms()) names.push_back("nlopt:" + a);
    return names;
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
    std::string list;
    for (const auto& k : solver_names()) list += (list.empty() ? "" : ", ") + k;
    detail::fail_argument("solver", "'" + name + "'", "unknown solver; known: " + list);
}

}  // namespace auvplan
