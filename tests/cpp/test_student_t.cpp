// Student's t quantile and the predictive widening, against scipy.stats.t.ppf.
#include <auvplan/detail/student_t.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using namespace auvplan::detail;

TEST(StudentT, QuantilesMatchAReference) {
    // scipy.stats.t.ppf(p, dof)
    EXPECT_NEAR(student_t_quantile(0.975, 1.0), 12.706204736174694, 1e-6);
    EXPECT_NEAR(student_t_quantile(0.975, 10.0), 2.228138851986274, 1e-9);
    EXPECT_NEAR(student_t_quantile(0.995, 3.0), 5.840909309733355, 1e-8);
    EXPECT_NEAR(student_t_quantile(0.9986501019683699, 31.0), 3.2609419188943876, 1e-8);
    EXPECT_NEAR(student_t_quantile(0.9, 200.0), 1.2857987939948012, 1e-9);
    EXPECT_NEAR(student_t_quantile(0.025, 10.0), -2.228138851986274, 1e-9);  // symmetric
    EXPECT_NEAR(student_t_quantile(0.5, 4.0), 0.0, 1e-12);
    EXPECT_NEAR(normal_cdf(3.0), 0.9986501019683699, 1e-15);
}

TEST(StudentT, ThePredictiveWideningShrinksTowardsOneWithMoreSamples) {
    // t_{n-1}(Φ(3)) sqrt(1 + 1/n) / 3: 4 samples 3.436, 64 samples 1.049; a normal in the limit.
    EXPECT_NEAR(predictive_widening(3.0, 4), 3.4356962576961365, 1e-7);
    EXPECT_NEAR(predictive_widening(3.0, 64), 1.0492749693300434, 1e-9);
    EXPECT_NEAR(predictive_widening(3.0, 100000), 1.0, 1e-3);
    EXPECT_GT(predictive_widening(3.0, 32), predictive_widening(3.0, 64));
    EXPECT_THROW(predictive_widening(3.0, 1), std::invalid_argument);
    EXPECT_THROW(predictive_widening(0.0, 8), std::invalid_argument);
    EXPECT_THROW(student_t_quantile(1.0, 3.0), std::invalid_argument);
    EXPECT_THROW(student_t_quantile(0.5, 0.0), std::invalid_argument);
}
