# ctest readme.install: the README's C++ install steps, run as written.
#   cmake -DSOURCE_DIR=<checkout> -DBUILD_DIR=<this build> -DWORK=<scratch> -P readme_install.cmake
# Runs the README's install block (less its `make` line: this build is the library) and its
# configure-build-run block, with HOME in a scratch folder, on a project made of the README's
# C++ example (main.cpp) and CMake lines (CMakeLists.txt). The README names build/cpp, the
# Makefile's build folder; another build folder stands in for it.
cmake_minimum_required(VERSION 3.18)
foreach(v SOURCE_DIR BUILD_DIR WORK)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "readme_install.cmake needs -D${v}=...")
  endif()
endforeach()

file(READ ${SOURCE_DIR}/README.md readme)
# CMake lists split at ';', which C++ is full of: the blocks are read with it stood in for.
string(REPLACE ";" "@SEMICOLON@" readme "${readme}")
string(REGEX MATCHALL "```[a-z]+\n[^`]*```" blocks "${readme}")
set(install "")
set(configure "")
set(cmake_lines "")
set(program "")
foreach(block IN LISTS blocks)
  string(REGEX REPLACE "^```([a-z]+)\n(.*)```$" "\\1" language "${block}")
  string(REGEX REPLACE "^```([a-z]+)\n(.*)```$" "\\2" body "${block}")
  string(REPLACE "@SEMICOLON@" ";" body "${body}")
  if(language STREQUAL "sh" AND body MATCHES "cmake --install")
    set(install "${body}")
  elseif(language STREQUAL "sh" AND body MATCHES "CMAKE_PREFIX_PATH")
    set(configure "${body}")
  elseif(language STREQUAL "cmake" AND body MATCHES "find_package\\(auvplan")
    set(cmake_lines "${body}")
  elseif(language STREQUAL "cpp" AND program STREQUAL "")
    set(program "${body}")
  endif()
endforeach()
foreach(part install configure cmake_lines program)
  if("${${part}}" STREQUAL "")
    message(FATAL_ERROR "README.md has no block for the ${part} step")
  endif()
endforeach()

string(REGEX REPLACE "(^|\n)make [^\n]*" "\\1" install "${install}")
if(NOT BUILD_DIR STREQUAL "${SOURCE_DIR}/build/cpp")
  string(REPLACE "build/cpp" "${BUILD_DIR}" install "${install}")
endif()

file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/home ${WORK}/project)
file(WRITE ${WORK}/install.sh "${install}")
file(WRITE ${WORK}/project/configure.sh "${configure}")
file(WRITE ${WORK}/project/main.cpp "${program}")
file(WRITE ${WORK}/project/CMakeLists.txt
     "cmake_minimum_required(VERSION 3.18)\nproject(my_vehicle LANGUAGES CXX)\n${cmake_lines}")

get_filename_component(cmake_dir ${CMAKE_COMMAND} DIRECTORY)
set(environment "HOME=${WORK}/home" "PATH=${cmake_dir}:$ENV{PATH}")
foreach(step "install.sh;${SOURCE_DIR}" "configure.sh;${WORK}/project")
  list(GET step 0 script)
  list(GET step 1 folder)
  if(script STREQUAL "install.sh")
    set(script ${WORK}/install.sh)
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} -E env ${environment} bash -eu ${script}
                  WORKING_DIRECTORY ${folder} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the README's ${script} step failed (${rc})")
  endif()
endforeach()
if(NOT EXISTS ${WORK}/home/.local/lib/cmake/auvplan/auvplanConfig.cmake AND
   NOT EXISTS ${WORK}/home/.local/lib64/cmake/auvplan/auvplanConfig.cmake)
  message(FATAL_ERROR "the README's install step left no auvplanConfig.cmake under HOME/.local")
endif()
message(STATUS "the README's install, configure, build and run steps passed")
