find_package(GTest REQUIRED)
include(GoogleTest)

set(AUVPLAN_CPP_TESTS bspline current curvilinear_current error fleet_mission fleet_planner graph kinematics local_planner mission obstacles optimizers path_problem reference_planner route_planner route_pool student_t tail_exchange threads uncollected_exchange units vehicle)
foreach(name IN LISTS AUVPLAN_CPP_TESTS)
  add_executable(test_${name} test_${name}.cpp)
  target_link_libraries(test_${name} PRIVATE auvplan::auvplan GTest::gtest GTest::gtest_main)
  target_compile_options(test_${name} PRIVATE -Wall -Wextra -Wpedantic)
  gtest_discover_tests(test_${name} TEST_PREFIX "${name}.")
endforeach()
# The route pool and the tail exchange are internal to the fleet planner: their tests read the
# library's own headers.
target_include_directories(test_route_pool PRIVATE ${PROJECT_SOURCE_DIR}/cpp/src)
target_include_directories(test_tail_exchange PRIVATE ${PROJECT_SOURCE_DIR}/cpp/src)
target_include_directories(test_uncollected_exchange PRIVATE ${PROJECT_SOURCE_DIR}/cpp/src)
find_package(Threads REQUIRED)
target_link_libraries(test_optimizers PRIVATE Threads::Threads)
target_link_libraries(test_threads PRIVATE Threads::Threads)

# A consumer project builds against a staged install through find_package(auvplan).
set(_stage ${CMAKE_BINARY_DIR}/export_stage)
add_test(NAME cmake_export.install
  COMMAND ${CMAKE_COMMAND} --install ${CMAKE_BINARY_DIR} --prefix ${_stage})
add_test(NAME cmake_export.consumer
  COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test
    ${PROJECT_SOURCE_DIR}/tests/cmake_export ${CMAKE_BINARY_DIR}/export_consumer
    --build-generator ${CMAKE_GENERATOR}
    --build-options -DCMAKE_PREFIX_PATH=${_stage} -DCMAKE_BUILD_TYPE=Release
                    -DAUVPLAN_EXAMPLES=${PROJECT_SOURCE_DIR}/examples
    --test-command consumer)
# examples/cpp/vehicle_mission.cpp: a vehicle program driving the supervisor leg by leg.
add_test(NAME cmake_export.vehicle_mission COMMAND ${CMAKE_BINARY_DIR}/export_consumer/vehicle_mission)
set_tests_properties(cmake_export.install PROPERTIES FIXTURES_SETUP auvplan_stage)
set_tests_properties(cmake_export.consumer PROPERTIES FIXTURES_REQUIRED auvplan_stage FIXTURES_SETUP auvplan_consumer)
set_tests_properties(cmake_export.vehicle_mission PROPERTIES FIXTURES_REQUIRED auvplan_consumer)
# examples/cpp/fleet_mission.cpp: fleet software driving the fleet supervisor leg by leg.
add_test(NAME cmake_export.fleet_mission COMMAND ${CMAKE_BINARY_DIR}/export_consumer/fleet_mission)
set_tests_properties(cmake_export.fleet_mission PROPERTIES FIXTURES_REQUIRED auvplan_consumer)
