#include <auvplan/error.hpp>
#include <gtest/gtest.h>

TEST(Error, HierarchyIsCatchableAsBase) {
    try {
        throw auvplan::DomainError("outside");
    } catch (const auvplan::Error& e) {
        EXPECT_STREQ(e.what(), "outside");
    }
    EXPECT_THROW(throw auvplan::SolverError("x"), std::runtime_error);
}
