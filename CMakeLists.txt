cmake_minimum_required(VERSION 3.20)
project(rdem VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(RDEM_NATIVE "Optimise for the build machine (-march=native)" ON)
option(RDEM_BUILD_TESTS "Build the test suite" ON)
option(RDEM_BUILD_BENCH "Build the benchmarks" ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(toml11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(OpenMP REQUIRED)
find_package(ZLIB REQUIRED)  # compressed VTK output (io/vtk_xml_appended)

# No -ffast-math: results must be reproducible and NaN checks must work.
add_compile_options(-Wall -Wextra -Wpedantic)
if(RDEM_NATIVE)
  add_compile_options(-march=native)
endif()

# One library per pipeline stage would be purer; one library with folders that
# only include "downstream" (see ARCHITECTURE.md) keeps the build simple.
file(GLOB_RECURSE RDEM_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/src/geometry/*.cpp
  ${CMAKE_SOURCE_DIR}/src/contact/*.cpp
  ${CMAKE_SOURCE_DIR}/src/physics/*.cpp
  ${CMAKE_SOURCE_DIR}/src/boundary/*.cpp
  ${CMAKE_SOURCE_DIR}/src/simulation/*.cpp
  ${CMAKE_SOURCE_DIR}/src/analysis/*.cpp
  ${CMAKE_SOURCE_DIR}/src/io/*.cpp
  ${CMAKE_SOURCE_DIR}/src/app/*.cpp)
list(FILTER RDEM_SOURCES EXCLUDE REGEX ".*/app/main\\.cpp$")

add_library(rdem_core STATIC ${RDEM_SOURCES})
target_include_directories(rdem_core PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_compile_definitions(rdem_core PRIVATE RDEM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(rdem_core PUBLIC Eigen3::Eigen CLI11::CLI11 toml11::toml11
                      nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX ZLIB::ZLIB)

add_executable(rdem src/app/main.cpp)
target_link_libraries(rdem PRIVATE rdem_core)
set_target_properties(rdem PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

if(RDEM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  file(GLOB_RECURSE RDEM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/*.cpp)
  add_executable(rdem_tests ${RDEM_TEST_SOURCES})
  target_include_directories(rdem_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  target_link_libraries(rdem_tests PRIVATE rdem_core GTest::gtest GTest::gtest_main)
  target_compile_definitions(rdem_tests PRIVATE
    RDEM_SOURCE_DIR="${CMAKE_SOURCE_DIR}" RDEM_BINARY="$<TARGET_FILE:rdem>")
  add_dependencies(rdem_tests rdem)
  include(GoogleTest)
  # One thread per test: ctest runs tests side by side (the thread tests set their own count).
  gtest_discover_tests(rdem_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900 ENVIRONMENT OMP_NUM_THREADS=1)
endif()

if(RDEM_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    file(GLOB RDEM_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/bench/*.cpp)
    foreach(src ${RDEM_BENCH_SOURCES})
      get_filename_component(name ${src} NAME_WE)
      add_executable(${name} ${src})
      target_link_libraries(${name} PRIVATE rdem_core benchmark::benchmark)
      # Cached jammed states live in the source tree's bench_cache/, wherever the
      # benchmark is started from.
      target_compile_definitions(${name} PRIVATE RDEM_BENCH_CACHE="${CMAKE_SOURCE_DIR}/bench_cache")
    endforeach()
  endif()
endif()
