cmake_minimum_required(VERSION 3.18)
project(auvplan_consumer LANGUAGES CXX)
# Stands in for vehicle software that embeds auvplan from an install.
find_package(auvplan CONFIG REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE auvplan::auvplan)
