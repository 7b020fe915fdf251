// Conformance suite: every solver respects bounds, honours its budget, reaches known optima, and
// gives the same answer for the same seed (also with two runs at once in two threads).
#include <auvplan/route_planner.hpp>
#include <auvplan/solvers.hpp>
#include <auvplan/test_functions.hpp>
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <thread>

using namespace auvplan;

namespace {

/// Counts evaluations and records whether any point left the box.
class Watched final : public Problem {
public:
    explicit Watched(const TestFunction& f) : f_(f) {}
    int dimension() const override { return f_.dimension(); }
    Eigen::VectorXd lower_bounds() const override { return f_.lower_bounds(); }
    Eigen::VectorXd upper_bounds() const override { return f_.upper_bounds(); }
    Evaluation evaluate(const Eigen::VectorXd& x) const override {
        ++count;
        if ((x.array() < f_.lower_bounds().array()).any() || (x.array() > f_.upper_bounds().array()).any()) outside = true;
        return f_.evaluate(x);
    }
    mutable std::atomic<long> count{0};
    mutable std::atomic<bool> outside{false};

private:
    TestFunction f_;
};

SolverSettings settings(std::uint64_t seed, long budget = 20000) {
    SolverSettings s;
    s.set_seed(seed);
    s.foa.population = 40;
    s.foa.iterations = budget / 40 - 1;
    s.nlopt.max_evaluations = budget;
    return s;
}

TestFunction shifted(const std::string& name, int d, double lo, double hi) {
    // Asymmetric bounds so that the box centre is not the optimum.
    return TestFunction(name, Eigen::VectorXd::Constant(d, lo), Eigen::VectorXd::Constant(d, hi));
}

/// Every registered local (LN_) NLopt algorithm.
std::vector<std::string> local_solvers() {
    std::vector<std::string> names;
    for (const auto& n : solver_names("minimize"))
        if (n.rfind("nlopt:LN_", 0) == 0) names.push_back(n);
    return names;
}

}  // namespace

class EverySolver : public ::testing::TestWithParam<std::string> {};

TEST_P(EverySolver, RespectsBoundsAndBudget) {
    const auto f = shifted("rastrigin", 5, -2.0, 4.0);
    Watched w(f);
    const auto r = make_optimizer(GetParam(), settings(1, 3000))->solve(w);
    EXPECT_FALSE(w.outside.load());
    EXPECT_LE(r.evaluations, 3000);
    EXPECT_EQ(r.evaluations, w.count.load());
    EXPECT_EQ(r.x.size(), 5);
    EXPECT_DOUBLE_EQ(r.cost, f.evaluate(r.x).cost);
    EXPECT_FALSE(r.log.best.empty());
    for (std::size_t i = 1; i < r.log.size(); ++i) EXPECT_LE(r.log.best[i], r.log.best[i - 1]);
    EXPECT_EQ(r.log.best.back(), r.cost);
    EXPECT_EQ(r.solver, GetParam());
    EXPECT_EQ(r.seed, 1u);
}

TEST_P(EverySolver, SameSeedSameLogOtherSeedOtherLog) {
    const auto f = shifted("rosenbrock", 4, -2.0, 3.0);
    const auto a = make_optimizer(GetParam(), settings(7, 2000))->solve(f);
    const auto b = make_optimizer(GetParam(), settings(7, 2000))->solve(f);
    EXPECT_TRUE(a.log == b.log);
    EXPECT_EQ(a.x, b.x);
    // DIRECT is deterministic by design; its _RAND variants use randomness only to break ties,
    // which this problem need not produce.
    if (GetParam().find("DIRECT") == std::string::npos) {
        const auto c = make_optimizer(GetParam(), settings(8, 2000))->solve(f);
        EXPECT_FALSE(a.log == c.log);
    }
}

TEST_P(EverySolver, SameSeedSameLogInTwoThreadsAtOnce) {
    const auto f = shifted("rastrigin", 6, -3.0, 5.0);
    const auto reference = make_optimizer(GetParam(), settings(11, 4000))->solve(f);
    Result r1, r2;
    std::thread t1([&] { r1 = make_optimizer(GetParam(), settings(11, 4000))->solve(f); });
    std::thread t2([&] { r2 = make_optimizer(GetParam(), settings(11, 4000))->solve(f); });
    t1.join();
    t2.join();
    EXPECT_TRUE(r1.log == reference.log);
    EXPECT_TRUE(r2.log == reference.log);
}

TEST_P(EverySolver, ReachesSphereOptimum) {
    // 5-D sphere on an off-centre box, 20 000 evaluations: within 1e-4 of f* = 0 (ESCH, an
    // evolution strategy without step-size adaptation, within 1e-2).
    const auto f = shifted("sphere", 5, -3.0, 7.0);
    const auto r = make_optimizer(GetParam(), settings(3, 20000))->solve(f);
    const double tol = GetParam() == "nlopt:GN_ESCH" ? 1e-2 : 1e-4;
    EXPECT_LT(r.cost, tol) << GetParam();
    EXPECT_LT(r.x.norm(), std::sqrt(tol)) << GetParam();
}

// Every registered name, so that a solver added to the registry joins the suite.
INSTANTIATE_TEST_SUITE_P(Registry, EverySolver, ::testing::ValuesIn(solver_names("minimize")),
                         [](const auto& info) { return info.param.substr(info.param.find(':') + 1); });

TEST(Optimizers, GlobalSolversReachRastrigin10DOptimum) {
    // 10-D rastrigin (f* = 0 at 0, local minima near every integer point, the nearest ones at
    // f ≈ 1, 2, ...) on an off-centre box, 60 000 evaluations, 5 seeds. Stated tolerances on
    // the median f - f*: these solvers end in a local minimum a few unit steps from the optimum
    // (docs/optimizers.md has the measured spread); a random point of the box scores ~160.
    const auto f = shifted("rastrigin", 10, -4.0, 5.12);
    const std::vector<std::pair<std::string, double>> tolerance = {
        {"foa", 10.0}, {"nlopt:GN_CRS2_LM", 10.0}, {"nlopt:GN_ISRES", 8.0}, {"nlopt:GN_ESCH", 1.0}};
    for (const auto& [name, tol] : tolerance) {
        std::vector<double> costs;
        for (std::uint64_t seed = 1; seed <= 5; ++seed) costs.push_back(make_optimizer(name, settings(seed, 60000))->solve(f).cost);
        std::sort(costs.begin(), costs.end());
        EXPECT_LT(costs[2], tol) << name;
    }
}

TEST(Optimizers, LocalSolversReachRastriginOptimumFromItsBasin) {
    // Local methods find the global minimum of 10-D rastrigin when started in its basin.
    const auto f = shifted("rastrigin", 10, -0.4, 0.45);
    for (const auto& name : local_solvers()) {
        const auto r = make_optimizer(name, settings(4, 20000))->solve(f);
        EXPECT_LT(r.cost, 1e-6) << name;
    }
}

TEST(Optimizers, FireflyOptionsAndStops) {
    const auto f = TestFunction::standard("ackley", 4);
    SolverSettings s = settings(2);
    s.foa.max_evaluations = 400;
    auto r = make_optimizer("foa", s)->solve(f);
    EXPECT_EQ(r.status, Status::MaxEvaluations);
    EXPECT_LE(r.evaluations, 400);
    s.foa.max_evaluations = 0;
    int calls = 0;
    s.foa.callback = [&](const IterationLog& log) { return ++calls < 5 && log.size() < 100; };
    r = make_optimizer("foa", s)->solve(f);
    EXPECT_EQ(r.status, Status::Stopped);
    EXPECT_EQ(r.log.size(), 5u);
    s.foa.callback = nullptr;
    s.foa.iterations = 10;
    s.foa.initial_population = Eigen::MatrixXd::Zero(1, 4);  // the optimum itself
    r = make_optimizer("foa", s)->solve(f);
    EXPECT_NEAR(r.cost, 0.0, 1e-12);
    EXPECT_EQ(r.status, Status::MaxIterations);
    EXPECT_EQ(r.iterations, 10);
    s.foa.initial_population = Eigen::MatrixXd::Zero(1, 3);
    EXPECT_THROW(make_optimizer("foa", s)->solve(f), std::invalid_argument);
    s.foa.population = 1;
    EXPECT_THROW(make_optimizer("foa", s), std::invalid_argument);
    s.foa.population = 40;
    s.foa.max_evaluations = 10;  // less than the first generation
    EXPECT_THROW(make_optimizer("foa", s), std::invalid_argument);
}

TEST(Optimizers, TimeLimitIsAStatus) {
    // A limit far below one generation's time stops every solver right after it starts.
    const auto f = TestFunction::standard("rosenbrock", 6);
    SolverSettings s = settings(1);
    s.foa.time_limit = s.nlopt.time_limit = 1e-12;
    for (const std::string name : {"foa", "nlopt:GN_CRS2_LM", "nlopt:LN_SBPLX"}) {
        const auto r = make_optimizer(name, s)->solve(f);
        EXPECT_EQ(r.status, Status::TimeLimit) << name;
        EXPECT_GE(r.evaluations, 1) << name;
        EXPECT_TRUE(std::isfinite(r.cost)) << name;
    }
}

TEST(Optimizers, ObjectiveExceptionsPropagate) {
    struct Throws final : Problem {
        int dimension() const override { return 2; }
        Eigen::VectorXd lower_bounds() const override { return Eigen::VectorXd::Zero(2); }
        Eigen::VectorXd upper_bounds() const override { return Eigen::VectorXd::Ones(2); }
        Evaluation evaluate(const Eigen::VectorXd&) const override { throw std::runtime_error("objective broke"); }
    } bad;
    for (const std::string name : {"foa", "nlopt:GN_CRS2_LM", "nlopt:LN_BOBYQA"})
        EXPECT_THROW(make_optimizer(name)->solve(bad), std::runtime_error) << name;
}

TEST(Optimizers, UnknownSolverListsKnownOnes) {
    try {
        make_optimizer("nlopt:GN_NOPE");
        FAIL();
    } catch (const std::invalid_argument& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("GN_NOPE"), std::string::npos);
        EXPECT_NE(m.find("foa"), std::string::npos);
        EXPECT_NE(m.find("nlopt:LN_BOBYQA"), std::string::npos);
    }
    EXPECT_THROW(make_optimizer("pso"), std::invalid_argument);
    const auto names = solver_names("minimize");
    EXPECT_EQ(names.front(), "foa");
    EXPECT_NE(std::find(names.begin(), names.end(), "nlopt:GN_CRS2_LM"), names.end());
}

TEST(Optimizers, TheRegistryNamesThePlannersThatAcceptEachSolver) {
    const auto route = solver_names("route");
    EXPECT_EQ(route.front(), "foa+ls");  // the route planner's default leads its list
    EXPECT_EQ(route.size(), solver_names("minimize").size() + 1);
    const auto local = solver_names("local_path");
    EXPECT_EQ(std::find(local.begin(), local.end(), "foa+ls"), local.end());
    EXPECT_EQ(solver_names().size(), solver_registry().size());
    for (const auto& e : solver_registry()) EXPECT_FALSE(e.planners.empty() || e.description.empty()) << e.name;
    EXPECT_THROW(solver_names("fleet"), std::invalid_argument);
    try {
        RoutePlannerOptions o;
        o.solver = "magic";
        const RoutePlanner planner(o);  // checks its options
        FAIL() << "an unknown route solver was accepted";
    } catch (const std::invalid_argument& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("solver = 'magic'"), std::string::npos) << m;
        EXPECT_NE(m.find("foa+ls"), std::string::npos) << m;
    }
}

TEST(TestFunctions, KnownValues) {
    const auto r = TestFunction::standard("rastrigin", 3);
    EXPECT_NEAR(r.evaluate(Eigen::Vector3d(1, 0, 0)).cost, 1.0, 1e-12);
    EXPECT_NEAR(TestFunction::standard("rosenbrock", 3).evaluate(Eigen::Vector3d::Ones()).cost, 0.0, 1e-15);
    EXPECT_NEAR(TestFunction::standard("rosenbrock", 2).evaluate(Eigen::Vector2d(0, 0)).cost, 1.0, 1e-15);
    EXPECT_NEAR(TestFunction::standard("ackley", 3).evaluate(Eigen::Vector3d::Zero()).cost, 0.0, 1e-12);
    EXPECT_NEAR(TestFunction::standard("sphere", 2).evaluate(Eigen::Vector2d(3, 4)).cost, 25.0, 1e-15);
    EXPECT_THROW(TestFunction::standard("griewank", 2), std::invalid_argument);
}
