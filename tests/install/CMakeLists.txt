# A program outside the rdem tree, built against an installed rdem.
cmake_minimum_required(VERSION 3.22)
project(rdem_consumer LANGUAGES CXX)
find_package(rdem REQUIRED)
add_executable(two_spheres two_spheres.cpp)
target_link_libraries(two_spheres PRIVATE rdem::core)
