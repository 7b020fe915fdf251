#pragma once
// numpy/Python -> Eigen conversions that report bad input as std::invalid_argument (Python:
// ValueError) naming the argument, instead of pybind11's generic TypeError.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "auvplan/kinematics.hpp"

namespace auvplan::glue {

namespace py = pybind11;

inline std::string repr_of(py::handle obj) {
    if (py::hasattr(obj, "shape") && py::hasattr(obj, "dtype"))
        return "array of shape " + py::str(obj.attr("shape")).cast<std::string>() + " and dtype " +
               py::str(obj.attr("dtype")).cast<std::string>();
    std::string r = py::repr(obj).cast<std::string>();
    return r.size() > 60 ? r.substr(0, 57) + "..." : r;
}

[[noreturn]] inline void bad(const std::string& name, py::handle obj, const std::string& why) {
    throw std::invalid_argument(name + " = " + repr_of(obj) + ": " + why);
}

inline double to_double(py::handle obj, const std::string& name) {
    if (obj.is_none() || py::isinstance<py::str>(obj)) bad(name, obj, "must be a number");
    try {
        return py::float_(py::reinterpret_borrow<py::object>(obj)).cast<double>();
    } catch (const py::error_already_set&) {
        bad(name, obj, "must be a number");
    }
}

inline long to_long(py::handle obj, const std::string& name) {
    // Python and numpy integers (anything with __index__), but not bools.
    if (py::isinstance<py::bool_>(obj) || !py::hasattr(obj, "__index__")) bad(name, obj, "must be an integer");
    try {
        return py::reinterpret_borrow<py::object>(obj).attr("__index__")().cast<long>();
    } catch (const py::error_already_set&) {
        bad(name, obj, "must be an integer");
    } catch (const py::cast_error&) {
        bad(name, obj, "must be an integer in range");
    }
}

/// An integer that fits the C++ int the library takes (no silent wrap-around at 2^31).
inline int to_int(py::handle obj, const std::string& name) {
    const long v = to_long(obj, name);
    if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
        bad(name, obj, "must be an integer in [" + std::to_string(std::numeric_limits<int>::min()) + ", " +
                           std::to_string(std::numeric_limits<int>::max()) + "]");
    return static_cast<int>(v);
}


/// A single point (x, y[, z]) where a batch of points is taken: a user asking about one place
/// passes one and expects one answer back. as_batch makes it a one-row batch.
inline bool one_point(py::handle points) {
    return py::module_::import("numpy").attr("ndim")(points).cast<int>() == 1;
}

inline py::object as_batch(py::handle points) {
    return one_point(points) ? py::module_::import("numpy").attr("reshape")(points, py::make_tuple(1, -1))
                             : py::reinterpret_borrow<py::object>(points);
}

/// A float64 array of the given number of dimensions.
inline py::array_t<double> to_float_array(py::handle obj, const std::string& name) {
    if (obj.is_none()) bad(name, obj, "must be an array of numbers");
    try {
        auto np = py::module_::import("numpy");
        return np.attr("ascontiguousarray")(obj, py::arg("dtype") = "float64").cast<py::array_t<double>>();
    } catch (const py::error_already_set&) {
        bad(name, obj, "must be an array of numbers");
    }
}

/// A (rows, cols) matrix; cols < 0 accepts any; cols_alt is a second accepted column count.
inline Eigen::MatrixXd to_matrix(py::handle obj, const std::string& name, long cols, long cols_alt = -2) {
    auto a = to_float_array(obj, name);
    if (a.ndim() != 2)
        bad(name, obj, "must be a 2-D array" + (cols > 0 ? " of shape (m, " + std::to_string(cols) +
                                                               (cols_alt > 0 ? " or " + std::to_string(cols_alt) : "") + ")"
                                                         : std::string()) +
                           ", got " + std::to_string(a.ndim()) + " dimension(s)");
    const long r = static_cast<long>(a.shape(0)), c = static_cast<long>(a.shape(1));
    if (cols >= 0 && c != cols && c != cols_alt)
        bad(name, obj, "must have " + std::to_string(cols) + (cols_alt > 0 ? " or " + std::to_string(cols_alt) : "") +
                           " columns, got shape (" + std::to_string(r) + ", " + std::to_string(c) + ")");
    Eigen::MatrixXd m(r, c);
    auto v = a.unchecked<2>();
    for (long i = 0; i < r; ++i)
        for (long j = 0; j < c; ++j) m(i, j) = v(i, j);
    return m;
}

/// A vector of the given size (size < 0: any); a scalar is not accepted.
inline Eigen::VectorXd to_vector(py::handle obj, const std::string& name, long size = -1) {
    auto a = to_float_array(obj, name);
    if (a.ndim() != 1) bad(name, obj, "must be a 1-D array, got " + std::to_string(a.ndim()) + " dimension(s)");
    if (size >= 0 && a.shape(0) != size)
        bad(name, obj, "must have " + std::to_string(size) + " entries, got " + std::to_string(a.shape(0)));
    Eigen::VectorXd out(a.shape(0));
    auto v = a.unchecked<1>();
    for (long i = 0; i < a.shape(0); ++i) out(i) = v(i);
    return out;
}

/// (m,2) integer pairs (e.g. edges); floats with fractional parts are rejected.
inline Eigen::MatrixX2i to_index_pairs(py::handle obj, const std::string& name) {
    auto np = py::module_::import("numpy");
    py::array a;
    try {
        a = np.attr("asarray")(obj).cast<py::array>();
    } catch (const py::error_already_set&) {
        bad(name, obj, "must be an (m, 2) array of node indices");
    }
    if (a.size() == 0) return Eigen::MatrixX2i(0, 2);
    const char kind = a.dtype().kind();
    if (kind != 'i' && kind != 'u') bad(name, obj, "must hold integers (node indices)");
    if (a.ndim() != 2 || a.shape(1) != 2) bad(name, obj, "must be an (m, 2) array of node indices");
    auto ai = np.attr("ascontiguousarray")(a, py::arg("dtype") = "int64").cast<py::array_t<long long>>();
    auto v = ai.unchecked<2>();
    Eigen::MatrixX2i m(a.shape(0), 2);
    for (long i = 0; i < a.shape(0); ++i)
        for (int j = 0; j < 2; ++j) {
            if (v(i, j) < -2147483647LL || v(i, j) > 2147483647LL) bad(name, obj, "node index out of range");
            m(i, j) = static_cast<int>(v(i, j));
        }
    return m;
}

/// Eigen matrix -> numpy (copy), keeping the row/column meaning.
template <typename M>
py::array_t<double> to_numpy(const M& m) {
    py::array_t<double> a({static_cast<py::ssize_t>(m.rows()), static_cast<py::ssize_t>(m.cols())});
    auto v = a.template mutable_unchecked<2>();
    for (Eigen::Index i = 0; i < m.rows(); ++i)
        for (Eigen::Index j = 0; j < m.cols(); ++j) v(i, j) = m(i, j);
    return a;
}

template <typename V>
py::array_t<double> to_numpy_vector(const V& x) {
    py::array_t<double> a(static_cast<py::ssize_t>(x.size()));
    auto v = a.template mutable_unchecked<1>();
    for (Eigen::Index i = 0; i < x.size(); ++i) v(i) = x(i);
    return a;
}

/// Each constraint's violation by name.
inline std::map<std::string, double> violations_dict(const Violations& v) {
    return {{"surge", v.surge}, {"sway", v.sway}, {"pitch", v.pitch},
            {"yaw_rate", v.yaw_rate}, {"crab", v.crab}, {"current", v.current}};
}

inline py::array_t<double> doubles(const std::vector<double>& v) {
    return to_numpy_vector(Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())));
}

template <typename T>
py::array_t<T> integers(const std::vector<T>& v) {
    py::array_t<T> a(static_cast<py::ssize_t>(v.size()));
    std::copy(v.begin(), v.end(), a.mutable_data());
    return a;
}

}  // namespace auvplan::glue
