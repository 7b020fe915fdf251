#include <pybind11/pybind11.h>

#include "auvplan/error.hpp"

namespace py = pybind11;

void bind_error(py::module_& m) {
    // std::invalid_argument already maps to ValueError in pybind11.
    static py::exception<auvplan::Error> base(m, "AuvplanError", PyExc_RuntimeError);
    static py::exception<auvplan::DomainError> domain(m, "DomainError", base.ptr());
    static py::exception<auvplan::SolverError> solver(m, "SolverError", base.ptr());
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const auvplan::DomainError& e) {
            py::set_error(domain, e.what());
        } catch (const auvplan::SolverError& e) {
            py::set_error(solver, e.what());
        } catch (const auvplan::Error& e) {
            py::set_error(base, e.what());
        }
    });
}
