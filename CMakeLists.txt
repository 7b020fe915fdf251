cmake_minimum_required(VERSION 3.18)
project(auvplan VERSION 0.1.0 LANGUAGES CXX)

# One build for C++ users (library, tests, examples, install/export) and for the Python wheel
# (scikit-build-core sets SKBUILD and builds only the library and the bindings).
get_directory_property(_auvplan_has_parent PARENT_DIRECTORY)
if(_auvplan_has_parent OR DEFINED SKBUILD)
  set(_auvplan_top OFF)
else()
  set(_auvplan_top ON)
endif()
option(AUVPLAN_BUILD_TESTS "Build the C++ tests" ${_auvplan_top})
option(AUVPLAN_BUILD_EXAMPLES "Build the C++ examples" ${_auvplan_top})
option(AUVPLAN_BUILD_PYTHON "Build the Python bindings" OFF)
option(AUVPLAN_BUILD_BENCHMARKS "Build the C++ benchmark programs" ${_auvplan_top})
option(AUVPLAN_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(AUVPLAN_SANITIZE)
  # Any report fails the program (no recovery), so a ctest run is clean or red.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

option(AUVPLAN_SANITIZE_THREAD "Build everything with ThreadSanitizer (not with AUVPLAN_SANITIZE)" OFF)
if(AUVPLAN_SANITIZE_THREAD)
  if(AUVPLAN_SANITIZE)
    message(FATAL_ERROR "AUVPLAN_SANITIZE_THREAD and AUVPLAN_SANITIZE cannot be combined")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(NLopt 2.7 REQUIRED)
# Debian's libnlopt-cxx-dev config names its target NLopt::nlopt_cxx (C API included);
# libnlopt-dev's names it NLopt::nlopt. Either serves: auvplan uses the C API only.
if(TARGET NLopt::nlopt)
  set(AUVPLAN_NLOPT_TARGET NLopt::nlopt)
elseif(TARGET NLopt::nlopt_cxx)
  set(AUVPLAN_NLOPT_TARGET NLopt::nlopt_cxx)
else()
  message(FATAL_ERROR "NLopt found at ${NLopt_DIR} but it defines neither NLopt::nlopt nor NLopt::nlopt_cxx")
endif()

configure_file(cmake/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/auvplan/version.hpp @ONLY)

add_library(auvplan
  cpp/src/bathymetry.cpp
  cpp/src/bspline.cpp
  cpp/src/cell_locator.cpp
  cpp/src/current.cpp
  cpp/src/curvilinear_current.cpp
  cpp/src/firefly.cpp
  cpp/src/fleet_mission.cpp
  cpp/src/fleet_planner.cpp
  cpp/src/graph.cpp
  cpp/src/leg_times.cpp
  cpp/src/gridded_values.cpp
  cpp/src/kinematics.cpp
  cpp/src/local_planner.cpp
  cpp/src/mission.cpp
  cpp/src/nlopt_solver.cpp
  cpp/src/obstacles.cpp
  cpp/src/optimizer.cpp
  cpp/src/path_problem.cpp
  cpp/src/polygon_index.cpp
  cpp/src/reference_planner.cpp
  cpp/src/route_planner.cpp
  cpp/src/route_pool.cpp
  cpp/src/route_search.cpp
  cpp/src/solvers.cpp
  cpp/src/student_t.cpp
  cpp/src/test_functions.cpp
  cpp/src/vehicle.cpp
  cpp/src/zermelo.cpp
)
add_library(auvplan::auvplan ALIAS auvplan)
target_compile_features(auvplan PUBLIC cxx_std_17)
set_target_properties(auvplan PROPERTIES CXX_EXTENSIONS OFF POSITION_INDEPENDENT_CODE ON
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(auvplan PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/cpp/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(auvplan PUBLIC Eigen3::Eigen PRIVATE ${AUVPLAN_NLOPT_TARGET})
target_compile_options(auvplan PRIVATE -Wall -Wextra -Wpedantic)
if(AUVPLAN_BUILD_PYTHON)
  # Inside the extension module the library's functions call each other directly (hidden
  # symbols: no PLT hop on every current lookup); nothing outside the module links to them.
  set_target_properties(auvplan PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
endif()

if(AUVPLAN_BUILD_PYTHON)
  add_subdirectory(bindings)
endif()

if(NOT DEFINED SKBUILD)
  include(GNUInstallDirs)
  include(CMakePackageConfigHelpers)
  install(TARGETS auvplan EXPORT auvplanTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
    INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(DIRECTORY cpp/include/auvplan DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/generated/auvplan/version.hpp
    DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/auvplan)
  set(_cfgdir ${CMAKE_INSTALL_LIBDIR}/cmake/auvplan)
  install(EXPORT auvplanTargets NAMESPACE auvplan:: DESTINATION ${_cfgdir})
  configure_package_config_file(cmake/auvplanConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/auvplanConfig.cmake INSTALL_DESTINATION ${_cfgdir})
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/auvplanConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/auvplanConfig.cmake
    ${CMAKE_CURRENT_BINARY_DIR}/auvplanConfigVersion.cmake DESTINATION ${_cfgdir})
endif()

# A program of this project (example or benchmark) linked to the library, warning-clean.
function(auvplan_program name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE auvplan::auvplan)
  target_compile_options(${name} PRIVATE -Wall -Wextra -Wpedantic)
endfunction()

if(AUVPLAN_BUILD_EXAMPLES)
  auvplan_program(auvplan_example_vehicle examples/vehicle_leg.cpp)
endif()

if(AUVPLAN_BUILD_EXAMPLES)
  # The README's C++ example, extracted and built as written.
  file(READ ${CMAKE_CURRENT_SOURCE_DIR}/README.md _readme)
  string(REGEX MATCH "```cpp\n([^`]*)```" _readme_cpp "${_readme}")
  if(NOT CMAKE_MATCH_1)
    message(FATAL_ERROR "README.md has no ```cpp block")
  endif()
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/readme_example.cpp "${CMAKE_MATCH_1}")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/README.md)
  auvplan_program(auvplan_readme_example ${CMAKE_CURRENT_BINARY_DIR}/readme_example.cpp)
endif()

if(AUVPLAN_BUILD_BENCHMARKS)
  auvplan_program(auvplan_zermelo_accuracy benchmarks/zermelo_accuracy.cpp)
endif()

if(AUVPLAN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests/cpp)
  if(AUVPLAN_BUILD_EXAMPLES)
    add_test(NAME example.vehicle_leg COMMAND auvplan_example_vehicle)
    add_test(NAME example.readme COMMAND auvplan_readme_example)
    # The README's install steps, as written, against an install of this build.
    add_test(NAME readme.install
             COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBUILD_DIR=${CMAKE_BINARY_DIR}
                     -DWORK=${CMAKE_BINARY_DIR}/readme_install -P ${PROJECT_SOURCE_DIR}/tests/readme_install.cmake)
  endif()
endif()
