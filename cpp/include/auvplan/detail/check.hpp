#pragma once
// Argument checks that throw std::invalid_argument with the argument's name and value.
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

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

inline void require_finite(const std::string& name, double value) {
    if (!std::isfinite(value)) fail_argument(name, value, "must be finite");
}

inline void require_positive(const std::string& name, double value) {
    if (!(value > 0.0) || !std::isfinite(value)) fail_argument(name, value, "must be positive and finite");
}

/// A limit: positive, +inf meaning "no limit"; NaN and non-positive values are rejected.
inline void require_limit(const std::string& name, double value) {
    if (!(value > 0.0)) fail_argument(name, value, "must be positive (use inf for no limit)");
}

inline void require_non_negative(const std::string& name, double value) {
    if (!(value >= 0.0) || !std::isfinite(value)) fail_argument(name, value, "must be non-negative and finite");
}

}  // namespace auvplan::detail
