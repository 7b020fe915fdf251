#include <pybind11/functional.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "auvplan/graph.hpp"
#include "convert.hpp"

namespace py = pybind11;
using namespace auvplan;
using namespace auvplan::glue;

namespace {

py::array_t<int> index_pairs_to_numpy(const Eigen::MatrixX2i& e) {
    py::array_t<int> a({static_cast<py::ssize_t>(e.rows()), static_cast<py::ssize_t>(2)});
    auto v = a.mutable_unchecked<2>();
    for (Eigen::Index i = 0; i < e.rows(); ++i)
        for (int j = 0; j < 2; ++j) v(i, j) = e(i, j);
    return a;
}

int node_of(py::handle obj, const std::string& name) {
    return to_int(obj, name);
}

/// edge_times: (m,) symmetric, (m,2) per direction, or a callable (from, to) -> seconds.
EdgeTimeRule rule_from(const OperatingGraph& g, py::handle edge_times) {
    if (PyCallable_Check(edge_times.ptr())) {
        py::function f = py::reinterpret_borrow<py::function>(edge_times);
        return [f](int a, int b) {
            py::gil_scoped_acquire gil;
            return to_double(f(a, b), "edge_times(" + std::to_string(a) + ", " + std::to_string(b) + ")");
        };
    }
    auto a = to_float_array(edge_times, "edge_times");
    Eigen::MatrixX2d table(g.n_edges(), 2);
    if (a.ndim() == 1) {
        const Eigen::VectorXd t = to_vector(edge_times, "edge_times", g.n_edges());
        table.col(0) = t;
        table.col(1) = t;
    } else {
        const Eigen::MatrixXd t = to_matrix(edge_times, "edge_times", 2);
        if (t.rows() != g.n_edges())
            bad("edge_times", edge_times, "needs one row per edge (" + std::to_string(g.n_edges()) + ")");
        table = t;
    }
    return g.edge_time_table(table);
}

}  // namespace

void bind_graph(py::module_& m) {
    const RandomGraphOptions d;
    py::class_<OperatingGraph, std::shared_ptr<OperatingGraph>>(
        m, "OperatingGraph", "Waypoints positions (n,3) m, undirected edges (m,2), node scores (n,) (default 1)")
        .def(py::init([](py::object positions, py::object edges, py::object scores) {
                 const Eigen::MatrixXd p = to_matrix(positions, "positions", 3);
                 return std::make_shared<OperatingGraph>(p, to_index_pairs(edges, "edges"),
                                                         scores.is_none() ? Eigen::VectorXd() : to_vector(scores, "scores"));
             }),
             py::arg("positions"), py::arg("edges"), py::arg("scores") = py::none())
        .def_static(
            "random",
            [](py::object n_nodes, py::object extent, py::object seed, py::object k_nearest) {
                RandomGraphOptions o;
                o.n_nodes = to_int(n_nodes, "n_nodes");
                const Eigen::VectorXd e = to_vector(extent, "extent", 3);
                o.extent_x = e(0);
                o.extent_y = e(1);
                o.extent_z = e(2);
                const long s = to_long(seed, "seed");
                if (s < 0) bad("seed", seed, "must be non-negative");
                o.seed = static_cast<std::uint64_t>(s);
                o.k_nearest = to_int(k_nearest, "k_nearest");
                return std::make_shared<OperatingGraph>(OperatingGraph::random(o));
            },
            py::arg("n_nodes") = d.n_nodes,
            py::arg("extent") = std::vector<double>{d.extent_x, d.extent_y, d.extent_z}, py::arg("seed") = 0,
            py::kw_only(), py::arg("k_nearest") = d.k_nearest,
            "Seeded random nodes in [0, extent]; each joined to its k nearest, then components joined by their "
            "shortest bridges until connected")
        .def_property_readonly("n_nodes", &OperatingGraph::n_nodes, "The number of nodes (waypoints)")
        .def_property_readonly("n_edges", &OperatingGraph::n_edges, "The number of edges (each flown either way)")
        .def_property_readonly("positions", [](const OperatingGraph& g) { return to_numpy(g.positions()); },
                               "The nodes' positions, (n, 3) in m (x east, y north, z depth)")
        .def_property_readonly("edges", [](const OperatingGraph& g) { return index_pairs_to_numpy(g.edges()); },
                               "The edges, (m, 2) node pairs")
        .def_property_readonly("scores", [](const OperatingGraph& g) { return to_numpy_vector(g.scores()); },
                               "The nodes' scores (what a route collects)")
        .def("neighbors", [](const OperatingGraph& g, py::object node) { return g.neighbors(node_of(node, "node")); },
             py::arg("node"))
        .def("edge_index", [](const OperatingGraph& g, py::object a, py::object b) {
                 return g.edge_index(node_of(a, "a"), node_of(b, "b"));
             }, py::arg("a"), py::arg("b"))
        .def("has_edge", [](const OperatingGraph& g, py::object a, py::object b) {
                 return g.has_edge(node_of(a, "a"), node_of(b, "b"));
             }, py::arg("a"), py::arg("b"))
        .def("edge_lengths", [](const OperatingGraph& g) { return to_numpy_vector(g.edge_lengths()); })
        .def("distance", [](const OperatingGraph& g, py::object a, py::object b) {
                 return g.distance(node_of(a, "a"), node_of(b, "b"));
             }, py::arg("a"), py::arg("b"))
        .def("is_connected", &OperatingGraph::is_connected)
        .def(
            "shortest_times",
            [](const OperatingGraph& g, py::object source_obj, py::object edge_times) {
                const int source = node_of(source_obj, "source");
                const auto rule = rule_from(g, edge_times);
                std::vector<double> t;
                {
                    py::gil_scoped_release release;
                    t = g.shortest_times(source, rule);
                }
                return to_numpy_vector(Eigen::Map<const Eigen::VectorXd>(t.data(), static_cast<Eigen::Index>(t.size())));
            },
            py::arg("source"), py::arg("edge_times"),
            "Earliest arrival time at every node (inf if unreachable); edge_times: (m,), (m,2) or callable(from, to)")
        .def(
            "shortest_path",
            [](const OperatingGraph& g, py::object source_obj, py::object target_obj, py::object edge_times) {
                const int source = node_of(source_obj, "source"), target = node_of(target_obj, "target");
                const auto rule = rule_from(g, edge_times);
                py::gil_scoped_release release;
                return g.shortest_path(source, target, rule);
            },
            py::arg("source"), py::arg("target"), py::arg("edge_times"));
}
