cmake_minimum_required(VERSION 3.18)
project(auvplan_consumer LANGUAGES CXX)
# Stands in for vehicle software that embeds auvplan from an install.
find_package(auvplan CONFIG REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE auvplan::auvplan)
# The vehicle-style example, built against the installed package too.
if(DEFINED AUVPLAN_EXAMPLES)
  add_executable(vehicle_mission ${AUVPLAN_EXAMPLES}/cpp/vehicle_mission.cpp)
  target_link_libraries(vehicle_mission PRIVATE auvplan::auvplan)
  add_executable(fleet_mission ${AUVPLAN_EXAMPLES}/cpp/fleet_mission.cpp)
  target_link_libraries(fleet_mission PRIVATE auvplan::auvplan)
endif()
