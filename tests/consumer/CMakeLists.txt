# A program outside the dqsd tree that uses the installed package (issue #17). CI installs dqsd
# into a temporary prefix, then configures this folder with CMAKE_PREFIX_PATH=<prefix>, builds and
# runs it.
cmake_minimum_required(VERSION 3.22)
project(dqsd_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(dqsd 0.1 REQUIRED)
add_executable(autopilot autopilot.cpp)
target_link_libraries(autopilot PRIVATE dqsd::dqsd)
