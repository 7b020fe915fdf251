#include <pybind11/functional.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "auvplan/solvers.hpp"
#include "auvplan/test_functions.hpp"
#include "convert.hpp"

namespace py = pybind11;
using namespace auvplan;
using namespace auvplan::glue;

namespace {

/// A Python callable f(x: ndarray) -> float as a Problem; takes the GIL for each call.
class PythonProblem final : public Problem {
public:
    PythonProblem(py::function f, Eigen::VectorXd lower, Eigen::VectorXd upper)
        : f_(std::move(f)), lower_(std::move(lower)), upper_(std::move(upper)) {}
    ~PythonProblem() override {
        py::gil_scoped_acquire gil;
        f_ = py::function();
    }
    int dimension() const override { return static_cast<int>(lower_.size()); }
    Eigen::VectorXd lower_bounds() const override { return lower_; }
    Eigen::VectorXd upper_bounds() const override { return upper_; }
    Evaluation evaluate(const Eigen::VectorXd& x) const override {
        py::gil_scoped_acquire gil;
        py::object value = f_(to_numpy_vector(x));
        if (py::isinstance<py::tuple>(value) && py::len(value) == 2) {
            auto t = value.cast<py::tuple>();
            return {to_double(t[0], "objective(x)[0]"), to_double(t[1], "objective(x)[1]")};
        }
        return to_double(value, "objective(x)");
    }

private:
    py::function f_;
    Eigen::VectorXd lower_, upper_;
};

/// A Python callback(log) -> bool | None (None continues) as an IterationCallback.
IterationCallback callback_from(py::object cb) {
    if (cb.is_none()) return nullptr;
    if (!PyCallable_Check(cb.ptr())) bad("callback", cb, "must be callable or None");
    auto f = std::make_shared<py::function>(py::reinterpret_borrow<py::function>(cb));
    return [f](const IterationLog& log) {
        py::gil_scoped_acquire gil;
        py::object r = (*f)(log);
        return r.is_none() || r.cast<bool>();
    };
}

}  // namespace

void bind_optimizer(py::module_& m) {
    py::class_<IterationLog>(m, "IterationLog", "Per-iteration log: arrays of equal length")
        .def_property_readonly("iteration", [](const IterationLog& l) { return integers(l.iteration); },
                               "Iteration numbers")
        .def_property_readonly("evaluations", [](const IterationLog& l) { return integers(l.evaluations); },
                               "Cumulative evaluations at each iteration")
        .def_property_readonly("best", [](const IterationLog& l) { return doubles(l.best); }, "The best cost so far")
        .def_property_readonly("best_violation", [](const IterationLog& l) { return doubles(l.best_violation); },
                               "The best point's violation")
        .def_property_readonly("mean", [](const IterationLog& l) { return doubles(l.mean); },
                               "The population's mean cost")
        .def_property_readonly("q25", [](const IterationLog& l) { return doubles(l.q25); },
                               "The population's 25th percentile cost")
        .def_property_readonly("median", [](const IterationLog& l) { return doubles(l.median); },
                               "The population's median cost")
        .def_property_readonly("q75", [](const IterationLog& l) { return doubles(l.q75); },
                               "The population's 75th percentile cost")
        .def_property_readonly("worst", [](const IterationLog& l) { return doubles(l.worst); },
                               "The population's worst cost")
        .def_property_readonly("best_x",
                               [](const IterationLog& l) {
                                   const Eigen::Index d = l.best_x.empty() ? 0 : l.best_x.front().size();
                                   Eigen::MatrixXd out(static_cast<Eigen::Index>(l.best_x.size()), d);
                                   for (std::size_t i = 0; i < l.best_x.size(); ++i)
                                       out.row(static_cast<Eigen::Index>(i)) = l.best_x[i].transpose();
                                   return to_numpy(out);
                               }, "(entries, dimension): the best point so far at each entry")
        .def("__len__", &IterationLog::size)
        .def("__eq__", &IterationLog::operator==);

    py::class_<Result>(m, "OptimizeResult",
                       "An optimiser's answer: the best point x, its cost and violation, the status, the "
                       "evaluations and iterations, the seed, the wall time and the per-iteration log")
        .def_property_readonly("x", [](const Result& r) { return to_numpy_vector(r.x); }, "The best point")
        .def_readonly("cost", &Result::cost, "Its cost")
        .def_readonly("violation", &Result::violation, "Its constraint violation (0: feasible)")
        .def_property_readonly("status", [](const Result& r) { return to_string(r.status); },
                               "'converged', 'max_iterations', 'max_evaluations', 'time_limit', 'stopped' or 'failure'")
        .def_readonly("evaluations", &Result::evaluations, "Objective evaluations")
        .def_readonly("iterations", &Result::iterations, "Iterations (generations)")
        .def_readonly("seed", &Result::seed, "The seed used")
        .def_readonly("wall_time", &Result::wall_time, "Wall time (s)")
        .def_readonly("solver", &Result::solver, "The solver's name")
        .def_readonly("log", &Result::log, "The per-iteration log (IterationLog)")
        .def("__repr__", [](const Result& r) {
            return "OptimizeResult(solver='" + r.solver + "', cost=" + std::to_string(r.cost) + ", status='" +
                   to_string(r.status) + "', evaluations=" + std::to_string(r.evaluations) + ")";
        });

    py::class_<SolverEntry>(m, "SolverEntry", "A solver name, the planners that accept it and what it is.")
        .def_readonly("name", &SolverEntry::name, "The name to pass as `solver`.")
        .def_readonly("planners", &SolverEntry::planners,
                      "The planners that accept it: 'route' (plan_route), 'local_path' (plan_local_path), "
                      "'minimize'.")
        .def_readonly("description", &SolverEntry::description, "What the solver is.")
        .def("__repr__", [](const SolverEntry& e) {
            std::string planners;
            for (const auto& p : e.planners) planners += (planners.empty() ? "'" : ", '") + p + "'";
            return "SolverEntry(name='" + e.name + "', planners=[" + planners + "])";
        });
    m.def("solver_registry", &solver_registry, "Every solver, with the planners that accept it.");
    m.def("solver_names", &solver_names, py::arg("planner") = "",
          "The solver names a planner accepts ('route', 'local_path', 'minimize'), or every name.");
    m.def("nlopt_algorithms", &nlopt_algorithms);
    m.def("test_function_names", &test_function_names);

    // Options as plain objects with typed fields; auvplan.minimize sets them by name, so the names
    // live here and in the C++ structs only.
    py::class_<FireflyOptions>(m, "FireflyOptions")
        .def(py::init<>())
        .def_readwrite("seed", &FireflyOptions::seed, "The random seed")
        .def_readwrite("population", &FireflyOptions::population, "Fireflies")
        .def_readwrite("iterations", &FireflyOptions::iterations, "Generations")
        .def_readwrite("beta0", &FireflyOptions::beta0, "Attractiveness at distance 0")
        .def_readwrite("gamma", &FireflyOptions::gamma, "Light absorption: beta = beta0 exp(-gamma r^2), r in [0, 1]")
        .def_readwrite("alpha0", &FireflyOptions::alpha0, "Initial random step, as a fraction of each bound's width")
        .def_readwrite("kappa", &FireflyOptions::kappa, "Damping of the random step: alpha_t = alpha0 kappa^t")
        .def_readwrite("time_limit", &FireflyOptions::time_limit, "Wall time limit (s; inf: none)")
        .def_readwrite("max_evaluations", &FireflyOptions::max_evaluations,
                       "Evaluation limit (0: population x (iterations + 1))")
        .def_property(
            "initial_population", [](const FireflyOptions& o) { return to_numpy(o.initial_population); },
            [](FireflyOptions& o, py::object v) { o.initial_population = to_matrix(v, "initial_population", -1); }, "Optional (k, dimension) rows used as the first k fireflies")
        .def_property(
            "callback", [](const FireflyOptions&) { return py::none(); },
            [](FireflyOptions& o, py::object v) { o.callback = callback_from(v); }, "Called with the log after each iteration; returning False stops the run");

    py::class_<NloptOptions>(m, "NloptOptions")
        .def(py::init<>())
        .def_readwrite("seed", &NloptOptions::seed, "The random seed (NLopt's and the start point's)")
        .def_readwrite("max_evaluations", &NloptOptions::max_evaluations, "Evaluation limit")
        .def_readwrite("time_limit", &NloptOptions::time_limit, "Wall time limit (s; inf: none)")
        .def_readwrite("xtol_rel", &NloptOptions::xtol_rel, "Relative tolerance on x (0: off)")
        .def_readwrite("ftol_rel", &NloptOptions::ftol_rel, "Relative tolerance on the cost (0: off)")
        .def_readwrite("population", &NloptOptions::population,
                       "Population of the algorithms that have one (0: NLopt's default)")
        .def_readwrite("log_interval", &NloptOptions::log_interval, "Evaluations per log entry (0: 100)")
        .def_property(
            "initial_point", [](const NloptOptions& o) { return to_numpy_vector(o.initial_point); },
            [](NloptOptions& o, py::object v) { o.initial_point = to_vector(v, "initial_point"); }, "Start point (empty: uniform in the bounds from the seed)")
        .def_property(
            "callback", [](const NloptOptions&) { return py::none(); },
            [](NloptOptions& o, py::object v) { o.callback = callback_from(v); }, "Called with the log after each entry; returning False stops the run");

    py::class_<SolverSettings>(m, "SolverSettings")
        .def(py::init<>())
        .def_readwrite("foa", &SolverSettings::foa, "The FOA's options (FireflyOptions)")
        .def_readwrite("nlopt", &SolverSettings::nlopt, "The NLopt solvers' options (NloptOptions)");

    m.def(
        "_minimize",
        [](py::object objective, py::object bounds, const std::string& solver, SolverSettings settings) {
            const Eigen::MatrixXd b = to_matrix(bounds, "bounds", 2);
            if (b.rows() < 1) bad("bounds", bounds, "needs at least one row (lower, upper)");
            const Eigen::VectorXd lower = b.col(0), upper = b.col(1);
            std::unique_ptr<Problem> problem;
            if (py::isinstance<py::str>(objective))
                problem = std::make_unique<TestFunction>(objective.cast<std::string>(), lower, upper);
            else if (PyCallable_Check(objective.ptr())) {
                problem = std::make_unique<PythonProblem>(py::reinterpret_borrow<py::function>(objective), lower, upper);
                validate_problem(*problem);
            } else
                bad("objective", objective,
                    "must be a built-in name ('sphere', 'rastrigin', 'rosenbrock', 'ackley') or a callable");
            auto optimizer = make_optimizer(solver, settings);
            py::gil_scoped_release release;
            return optimizer->solve(*problem);
        },
        py::arg("objective"), py::arg("bounds"), py::arg("solver"), py::arg("settings"));
}
