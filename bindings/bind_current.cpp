#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>

#include "auvplan/current.hpp"
#include "auvplan/curvilinear_current.hpp"
#include "convert.hpp"

namespace py = pybind11;
using namespace auvplan;
using namespace auvplan::glue;

namespace {

OutOfDomain policy_from(const std::string& name) {
    if (name == "clamp") return OutOfDomain::Clamp;
    if (name == "zero") return OutOfDomain::Zero;
    if (name == "error") return OutOfDomain::Error;
    throw std::invalid_argument("out_of_domain = '" + name + "': unknown policy; known: 'clamp', 'zero', 'error'");
}

std::string policy_name(OutOfDomain p) {
    return p == OutOfDomain::Clamp ? "clamp" : p == OutOfDomain::Zero ? "zero" : "error";
}

/// (ny, nx), (nt, ny, nx) with t, (nz, ny, nx) with z or (nt, nz, ny, nx) with both -> the
/// snapshots of Eigen (ny, nx), time-major.
std::vector<Eigen::MatrixXd> snapshots(py::handle obj, const std::string& name, bool timed, bool levels) {
    auto a = to_float_array(obj, name);
    const long want = 2 + (timed ? 1 : 0) + (levels ? 1 : 0);
    if (a.ndim() != want) {
        const std::string shape = timed && levels ? "(nt, nz, ny, nx) when t and z are given"
                                  : timed         ? "(nt, ny, nx) when t is given"
                                  : levels        ? "(nz, ny, nx) when z is given"
                                                  : "(ny, nx) (or (nt, ny, nx) with t, (nz, ny, nx) with z)";
        bad(name, obj, "must be " + shape + ", got " + std::to_string(a.ndim()) + " dimension(s)");
    }
    long count = 1;
    for (long d = 0; d + 2 < want; ++d) count *= a.shape(d);
    const long ny = a.shape(want - 2), nx = a.shape(want - 1);
    std::vector<Eigen::MatrixXd> out(static_cast<std::size_t>(count), Eigen::MatrixXd(ny, nx));
    const double* p = a.data();
    for (long k = 0; k < count; ++k)
        for (long j = 0; j < ny; ++j)
            for (long i = 0; i < nx; ++i) out[static_cast<std::size_t>(k)](j, i) = p[(k * ny + j) * nx + i];
    return out;
}

py::object answer(py::array_t<double> v, bool one) { return one ? v.attr("reshape")(2) : py::object(v); }

py::object batch_velocity(const CurrentField& f, py::handle given, py::handle t) {
    const bool one = one_point(given);
    const py::object points = as_batch(given);
    const Eigen::MatrixXd p = to_matrix(points, "points", 2, 3);
    Eigen::MatrixX2d v;
    auto np = py::module_::import("numpy");
    if (np.attr("ndim")(t).cast<int>() == 0) {
        const double time = to_double(t, "t");
        py::gil_scoped_release release;
        v = f.velocity(p, time);
    } else {
        const Eigen::VectorXd times = to_vector(t, "t", p.rows());
        py::gil_scoped_release release;
        v = f.velocity(p, times);
    }
    return answer(to_numpy(v), one);
}

/// The planners' lookup at points (m,2|3): NaN where there is no water or no data.
py::object batch_sample(const CurrentField& f, py::handle given, py::handle t) {
    const bool one = one_point(given);
    const py::object points = as_batch(given);
    const Eigen::MatrixXd p = to_matrix(points, "points", 2, 3);
    auto np = py::module_::import("numpy");
    const bool one_time = np.attr("ndim")(t).cast<int>() == 0;
    const Eigen::VectorXd times =
        one_time ? Eigen::VectorXd::Constant(p.rows(), to_double(t, "t")) : to_vector(t, "t", p.rows());
    Eigen::MatrixX2d v(p.rows(), 2);
    {
        py::gil_scoped_release release;
        for (Eigen::Index k = 0; k < p.rows(); ++k)
            v.row(k) = f.sample(p(k, 0), p(k, 1), p.cols() == 3 ? p(k, 2) : 0.0, times(k)).transpose();
    }
    return answer(to_numpy(v), one);
}

}  // namespace

void bind_current(py::module_& m) {
    py::class_<CurrentField, std::shared_ptr<CurrentField>>(m, "CurrentField",
                                                            "A 2D current field (u east, v north, m/s)")
        .def("velocity", &batch_velocity, py::arg("points"), py::arg("t") = 0.0,
             "Current at points (m,2|3) at time t (scalar, or one per point): (m,2) array of (u, v); "
             "a single point (x, y[, z]) gives one (u, v)")
        .def("sample", &batch_sample, py::arg("points"), py::arg("t") = 0.0,
             "The planners' lookup: like velocity, but NaN (no water or no data: forbidden) where velocity "
             "would raise DomainError under out_of_domain='error'")
        .def_property_readonly("is_steady", &CurrentField::is_steady, "True when the field does not change with time")
        .def_property_readonly("has_gaps", &CurrentField::has_gaps,
                               "True when the field has land, missing data or no data outside it")
        .def_property_readonly("time_span",
                               [](const CurrentField& f) { return py::make_tuple(f.time_begin(), f.time_end()); },
                               "(first, last) time the field has data for (s); (-inf, inf) when steady")
        .def_property_readonly("out_of_domain", [](const CurrentField& f) { return policy_name(f.policy()); },
                               "What a lookup outside the data does: 'clamp', 'zero' or 'error'");

    py::class_<UniformCurrentField, CurrentField, std::shared_ptr<UniformCurrentField>>(
        m, "UniformCurrentField", "The same horizontal current (u east, v north; m/s) everywhere and at all times")
        .def(py::init([](py::object u, py::object v) {
                 return std::make_shared<UniformCurrentField>(to_double(u, "u"), to_double(v, "v"));
             }),
             py::arg("u"), py::arg("v"))
        .def_property_readonly("u", &UniformCurrentField::u, "The eastward current (m/s)")
        .def_property_readonly("v", &UniformCurrentField::v, "The northward current (m/s)")
        .def("__repr__", [](const UniformCurrentField& f) {
            return "UniformCurrentField(u=" + std::to_string(f.u()) + ", v=" + std::to_string(f.v()) + ")";
        });

    const LambVortexOptions d;
    py::class_<LambVortexField, CurrentField, std::shared_ptr<LambVortexField>>(
        m, "LambVortexField", "Superposed Lamb vortices (eq. 4): centers (n,2) m, radii (n,) m, circulations (n,) m²/s")
        .def(py::init([](py::object centers, py::object radii, py::object circulations) {
                 const Eigen::MatrixXd c = to_matrix(centers, "centers", 2);
                 return std::make_shared<LambVortexField>(c, to_vector(radii, "radii"),
                                                          to_vector(circulations, "circulations"));
             }),
             py::arg("centers"), py::arg("radii"), py::arg("circulations"))
        .def_static(
            "random",
            [](py::object n_vortices, py::object extent, py::object seed, py::object radius_range,
               py::object peak_speed_ratio, py::object vehicle_speed) {
                LambVortexOptions o;
                o.n_vortices = to_int(n_vortices, "n_vortices");
                const Eigen::VectorXd e = to_vector(extent, "extent", 2);
                o.extent_x = e(0);
                o.extent_y = e(1);
                const long s = to_long(seed, "seed");
                if (s < 0) bad("seed", seed, "must be non-negative");
                o.seed = static_cast<std::uint64_t>(s);
                const Eigen::VectorXd r = to_vector(radius_range, "radius_range", 2);
                o.radius_min = r(0);
                o.radius_max = r(1);
                o.peak_speed_ratio = to_double(peak_speed_ratio, "peak_speed_ratio");
                o.vehicle_speed = to_double(vehicle_speed, "vehicle_speed");
                return std::make_shared<LambVortexField>(LambVortexField::random(o));
            },
            py::arg("n_vortices") = d.n_vortices, py::arg("extent") = std::vector<double>{d.extent_x, d.extent_y},
            py::arg("seed") = 0, py::kw_only(),
            py::arg("radius_range") = std::vector<double>{d.radius_min, d.radius_max},
            py::arg("peak_speed_ratio") = d.peak_speed_ratio, py::arg("vehicle_speed") = d.vehicle_speed,
            "Seeded random vortices in [0, extent]; circulations scaled so that the field's peak on a 100 x 100 "
            "grid is peak_speed_ratio * vehicle_speed")
        .def_property_readonly("centers", [](const LambVortexField& f) { return to_numpy(f.centers()); },
                               "The vortex centres, (k, 2) in m")
        .def_property_readonly("radii", [](const LambVortexField& f) { return to_numpy_vector(f.radii()); },
                               "The vortex radii (m)")
        .def_property_readonly("circulations", [](const LambVortexField& f) { return to_numpy_vector(f.circulations()); }, "The vortex circulations (m^2/s; positive: anticlockwise)")
        .def_static("single_vortex_peak_speed", &LambVortexField::single_vortex_peak_speed, py::arg("radius"),
                    py::arg("circulation"))
        .def_static("peak_radius_ratio", &LambVortexField::peak_radius_ratio);

    py::class_<GridCurrentField, CurrentField, std::shared_ptr<GridCurrentField>>(
        m, "GridCurrentField",
        "A current map on increasing axes x (nx,), y (ny,): GridCurrentField(x, y, u, v) with u, v (ny, nx), or "
        "GridCurrentField(x, y, t, u, v) (or t=...) with t (nt,) and u, v (nt, ny, nx); z=... (nz,) depth levels "
        "(m, positive down) with u, v (nz, ny, nx), or (nt, nz, ny, nx) with t too; "
        "bilinear in space, linear in depth and time; NaN values mark land or missing data (forbidden to the "
        "planners); out_of_domain 'clamp' (default), 'zero' or 'error' (x, y, t; depth is always clamped)")
        .def(py::init([](py::object x, py::object y, py::object u, py::object v, py::object t, py::object z,
                         const std::string& out_of_domain) {
                 const OutOfDomain policy = policy_from(out_of_domain);
                 // Both documented orders: (x, y, u, v, t) and (x, y, t, u, v). A snapshot array is
                 // never 1-D, so a 1-D third argument with a 3-D fifth one is the time axis.
                 auto np = py::module_::import("numpy");
                 if (!t.is_none() && np.attr("ndim")(u).cast<int>() == 1 && np.attr("ndim")(t).cast<int>() == 3) {
                     py::object time = u;
                     u = v;
                     v = t;
                     t = time;
                 }
                 const bool timed = !t.is_none(), levels = !z.is_none();
                 const Eigen::VectorXd tv = timed ? to_vector(t, "t") : Eigen::VectorXd::Zero(1);
                 const Eigen::VectorXd zv = levels ? to_vector(z, "z") : Eigen::VectorXd::Zero(1);
                 return std::make_shared<GridCurrentField>(to_vector(x, "x"), to_vector(y, "y"), zv, tv,
                                                           snapshots(u, "u", timed, levels),
                                                           snapshots(v, "v", timed, levels), policy);
             }),
             py::arg("x"), py::arg("y"), py::arg("u"), py::arg("v"), py::arg("t") = py::none(), py::kw_only(),
             py::arg("z") = py::none(), py::arg("out_of_domain") = "clamp")
        .def_property_readonly("x", [](const GridCurrentField& f) { return to_numpy_vector(f.x()); },
                               "The grid's x axis (m east)")
        .def_property_readonly("y", [](const GridCurrentField& f) { return to_numpy_vector(f.y()); },
                               "The grid's y axis (m north)")
        .def_property_readonly("z", [](const GridCurrentField& f) { return to_numpy_vector(f.z()); },
                               "The grid's depth levels (m; empty: one level)")
        .def_property_readonly("t", [](const GridCurrentField& f) { return to_numpy_vector(f.t()); },
                               "The grid's times (s; empty: steady)");

    py::class_<CurvilinearCurrentField, CurrentField, std::shared_ptr<CurvilinearCurrentField>>(
        m, "CurvilinearCurrentField",
        "A current on the data's own grid: CurvilinearCurrentField(px, py, u, v, t=None, *, z=None, "
        "out_of_domain='error') with node positions px, py (ny, nx) in metres of the local frame and u, v as for "
        "GridCurrentField (frame components); bilinear in the grid's own cells (their map inverted at each "
        "lookup), linear in depth and time. A point is land (NaN) exactly when its nearest node in grid-index "
        "space is NaN; near land only wet corners contribute. Outside the grid: 'error' no data (velocity raises "
        "DomainError, the planners see NaN), 'zero' still water, 'clamp' the nearest point of the grid")
        .def(py::init([](py::object px, py::object py_, py::object u, py::object v, py::object t, py::object z,
                         const std::string& out_of_domain) {
                 const OutOfDomain policy = policy_from(out_of_domain);
                 const bool timed = !t.is_none(), levels = !z.is_none();
                 const Eigen::VectorXd tv = timed ? to_vector(t, "t") : Eigen::VectorXd::Zero(1);
                 const Eigen::VectorXd zv = levels ? to_vector(z, "z") : Eigen::VectorXd::Zero(1);
                 const auto pxs = snapshots(px, "px", false, false), pys = snapshots(py_, "py", false, false);
                 const auto us = snapshots(u, "u", timed, levels), vs = snapshots(v, "v", timed, levels);
                 py::gil_scoped_release release;  // building the cell lookup of a large grid takes a while
                 return std::make_shared<CurvilinearCurrentField>(pxs[0], pys[0], zv, tv, us, vs, policy);
             }),
             py::arg("px"), py::arg("py"), py::arg("u"), py::arg("v"), py::arg("t") = py::none(), py::kw_only(),
             py::arg("z") = py::none(), py::arg("out_of_domain") = "error")
        .def(
            "grid_position",
            [](const CurvilinearCurrentField& f, py::handle points) {
                const Eigen::MatrixXd p = to_matrix(points, "points", 2, 3);
                Eigen::MatrixX2d out(p.rows(), 2);
                for (Eigen::Index k = 0; k < p.rows(); ++k) {
                    double gi = 0.0, gj = 0.0;
                    if (!f.grid_position(p(k, 0), p(k, 1), gi, gj)) gi = gj = std::nan("");
                    out(k, 0) = gi;
                    out(k, 1) = gj;
                }
                return to_numpy(out);
            },
            py::arg("points"), "Fractional grid positions (i + a, j + b) of points (m,2|3); NaN outside every cell")
        .def_property_readonly("px", [](const CurvilinearCurrentField& f) { return to_numpy(f.px()); },
                               "The grid points' x, (ny, nx) in m east")
        .def_property_readonly("py", [](const CurvilinearCurrentField& f) { return to_numpy(f.py()); },
                               "The grid points' y, (ny, nx) in m north")
        .def_property_readonly("z", [](const CurvilinearCurrentField& f) { return to_numpy_vector(f.z()); },
                               "The depth levels (m; empty: one level)")
        .def_property_readonly("t", [](const CurvilinearCurrentField& f) { return to_numpy_vector(f.t()); },
                               "The times (s; empty: steady)");
}
