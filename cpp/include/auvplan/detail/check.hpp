#pragma once
// Argument checks that throw std::invalid_argument with the argument's name and value. The
// names are string views so that a passing check costs no allocation (they run in hot loops).
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace auvplan::detail {

template <typename T>
std::string to_text(const T& value) {
    std::ostringstream out;
    out.precision(17);
    out << value;
    return out.str();
}

/// Throws std::invalid_argument("<name> = <value>: <requirement>").
template <typename T>
[[noreturn]] void fail_argument(const std::string& name, const T& value, const std::string& requirement) {
    throw std::invalid_argument(name + " = " + to_text(value) + ": " + requirement);
}

inline void require_finite(std::string_view name, double value) {
    if (!std::isfinite(value)) fail_argument(std::string(name), value, "must be finite");
}

inline void require_positive(std::string_view name, double value) {
    if (!(value > 0.0) || !std::isfinite(value)) fail_argument(std::string(name), value, "must be positive and finite");
}

/// A limit: positive, +inf meaning "no limit"; NaN and non-positive values are rejected.
inline void require_limit(std::string_view name, double value) {
    if (!(value > 0.0)) fail_argument(std::string(name), value, "must be positive (use inf for no limit)");
}

inline void require_non_negative(std::string_view name, double value) {
    if (!(value >= 0.0) || !std::isfinite(value)) fail_argument(std::string(name), value, "must be non-negative and finite");
}

/// Equal pieces of `length` none longer than `spacing`, clamped to [lo, hi] in floating point (a
/// length of 1e12 m or inf must neither overflow the int nor ask for memory in proportion to it).
inline int pieces_along(double length, double spacing, int lo, int hi) {
    const double n = std::ceil(length / spacing);
    if (!(n >= lo)) return lo;  // NaN included
    return n >= hi ? hi : static_cast<int>(n);
}

}  // namespace auvplan::detail
