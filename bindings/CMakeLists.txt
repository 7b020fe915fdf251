find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG REQUIRED)

pybind11_add_module(_core MODULE
  module.cpp
  bind_bspline.cpp
  bind_current.cpp
  bind_error.cpp
  bind_fleet_mission.cpp
  bind_fleet_planner.cpp
  bind_graph.cpp
  bind_kinematics.cpp
  bind_local_planner.cpp
  bind_mission.cpp
  bind_obstacles.cpp
  bind_optimizer.cpp
  bind_reference_planner.cpp
  bind_route_planner.cpp
  bind_units.cpp
  bind_vehicle.cpp
  bind_zermelo.cpp
)
target_link_libraries(_core PRIVATE auvplan::auvplan)
target_compile_options(_core PRIVATE -Wall -Wextra -Wpedantic)
install(TARGETS _core LIBRARY DESTINATION auvplan COMPONENT python)
