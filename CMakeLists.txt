cmake_minimum_required(VERSION 3.22)
project(rdem VERSION 0.2.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(RDEM_NATIVE "Optimise for the build machine (-march=native): faster, runs only on such CPUs" OFF)
option(RDEM_WERROR "Treat compiler warnings as errors (CI turns it on)" OFF)
option(RDEM_VALIDATE "Run the costly invariant checks of support/assert.hpp every step" OFF)
set(RDEM_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined (empty: none)")
option(RDEM_BUILD_TESTS "Build the test suite" ON)
set(RDEM_TESTS "all" CACHE STRING "Which tests to build: all, or unit (the files that hold unit tests)")
option(RDEM_BUILD_BENCH "Build the benchmarks" ON)
option(RDEM_BUILD_FUZZ "Build the fuzz targets (fuzz/)" ON)
set(RDEM_FUZZ_ENGINE "auto" CACHE STRING
    "libfuzzer (clang's -fsanitize=fuzzer), builtin (fuzz/mutation_driver.cpp), or auto (libfuzzer with clang)")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(toml11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(OpenMP REQUIRED)
find_package(ZLIB REQUIRED)  # compressed VTK output (io/vtk/vtk_xml_appended)

# No -ffast-math: results must be reproducible and NaN checks must work. A native build
# (RDEM_NATIVE) gives other bits than a portable one: it contracts a * b + c into FMAs and
# Eigen sums its vectors in wider packets (README, "What is bitwise").
add_compile_options(-Wall -Wextra -Wpedantic)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 warns of overlapping memcpy in std::string concatenation at -O3, wrongly (GCC bug
  # 105651): off, so that warnings can be errors.
  add_compile_options(-Wno-restrict)
endif()
if(RDEM_WERROR)
  add_compile_options(-Werror)
endif()
if(RDEM_NATIVE)
  add_compile_options(-march=native)
endif()
if(RDEM_BUILD_FUZZ AND RDEM_FUZZ_ENGINE STREQUAL "libfuzzer")
  add_compile_options(-fsanitize=fuzzer-no-link)  # coverage for libFuzzer in the whole engine
endif()
if(RDEM_SANITIZE)
  add_compile_options(-fsanitize=${RDEM_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${RDEM_SANITIZE})
endif()

include(cmake/sources.cmake)  # RDEM_CORE_SOURCES, RDEM_CLI_SOURCES, RDEM_TEST_SOURCES

# The engine: geometry → contact → physics → boundary → simulation → analysis → io → run.
add_library(rdem_core STATIC ${RDEM_CORE_SOURCES})
add_library(rdem::core ALIAS rdem_core)
target_include_directories(rdem_core PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/src>
                                            $<INSTALL_INTERFACE:include/rdem>)
# toml11 is public: io/shape_input.hpp and io/toml_input.hpp read TOML tables.
target_link_libraries(rdem_core PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX toml11::toml11
                      PRIVATE nlohmann_json::nlohmann_json ZLIB::ZLIB)
# Debug builds check the invariants of support/assert.hpp; RDEM_VALIDATE adds the costly ones.
target_compile_definitions(rdem_core PUBLIC $<$<CONFIG:Debug>:RDEM_ENABLE_ASSERT>
                           $<$<BOOL:${RDEM_VALIDATE}>:RDEM_ENABLE_ASSERT RDEM_ENABLE_VALIDATE>)
target_compile_features(rdem_core PUBLIC cxx_std_20)
set_target_properties(rdem_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The run over MPI ranks (distributed/): Debian's OpenMPI (libopenmpi-dev), when found.
option(RDEM_BUILD_MPI "Build the run over MPI ranks (needs libopenmpi-dev)" ON)
option(RDEM_REQUIRE_MPI "Fail when MPI is not found (CI)" OFF)
set(RDEM_MPI_BUILT OFF)
if(RDEM_BUILD_MPI)
  find_package(MPI COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    add_library(rdem_distributed STATIC ${RDEM_DISTRIBUTED_SOURCES})
    target_link_libraries(rdem_distributed PUBLIC rdem_core MPI::MPI_CXX)
    set(RDEM_MPI_BUILT ON)
  elseif(RDEM_REQUIRE_MPI)
    message(FATAL_ERROR "rdem: RDEM_REQUIRE_MPI, but no MPI found (install libopenmpi-dev)")
  else()
    message(STATUS "rdem: no MPI found: the run over MPI ranks is not built")
  endif()
endif()

# The command line (app/), with CLI11 private to it.
if(RDEM_MPI_BUILT)
  add_library(rdem_cli STATIC ${RDEM_CLI_SOURCES} ${RDEM_CLI_RANKS_MPI})
  target_link_libraries(rdem_cli PUBLIC rdem_core PRIVATE rdem_distributed)
else()
  add_library(rdem_cli STATIC ${RDEM_CLI_SOURCES} ${RDEM_CLI_RANKS_SINGLE})
  target_link_libraries(rdem_cli PUBLIC rdem_core)
endif()
target_link_libraries(rdem_cli PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json)
add_executable(rdem src/app/main.cpp)
target_link_libraries(rdem PRIVATE rdem_cli)
set_target_properties(rdem PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# The Python and shell tools the commands start (render, sweep figures), found at run time
# beside the binary: <build>/share/rdem/tools in the build tree, <prefix>/share/rdem/tools
# when installed (app/tool_path.hpp).
file(GLOB RDEM_TOOLS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tools/*.py ${CMAKE_SOURCE_DIR}/tools/*.sh)
add_custom_target(rdem_tools ALL
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/share/rdem/tools
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${RDEM_TOOLS} ${CMAKE_BINARY_DIR}/share/rdem/tools
  DEPENDS ${RDEM_TOOLS} COMMENT "Copying tools/ into the build tree")
add_dependencies(rdem rdem_tools)

# Python is Debian's /usr/bin/python3 with its python3-* packages (numpy, matplotlib,
# pytest), also where another python3 comes first on the PATH; -DPython3_EXECUTABLE=...
# chooses another.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()

# The Python module (python/): not in sanitised or fuzzing builds, whose runtimes a Python
# interpreter does not load.
option(RDEM_BUILD_PYTHON "Build the Python module (needs pybind11-dev)" ON)
option(RDEM_REQUIRE_PYTHON "Fail when the Python module cannot be built (CI)" OFF)
if(RDEM_BUILD_PYTHON AND NOT RDEM_SANITIZE AND NOT (RDEM_BUILD_FUZZ AND RDEM_FUZZ_ENGINE STREQUAL "libfuzzer"))
  add_subdirectory(python)
endif()

include(cmake/install.cmake)

if(RDEM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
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
  if(RDEM_MPI_BUILT)  # the run over MPI ranks: bench/mpi/, a plain program under mpirun
    add_executable(bench_mpi_scaling ${CMAKE_SOURCE_DIR}/bench/mpi/mpi_scaling.cpp)
    target_include_directories(bench_mpi_scaling PRIVATE ${CMAKE_SOURCE_DIR}/bench)
    target_link_libraries(bench_mpi_scaling PRIVATE rdem_distributed)
    target_compile_definitions(bench_mpi_scaling PRIVATE RDEM_BENCH_CACHE="${CMAKE_SOURCE_DIR}/bench_cache")
  endif()
endif()

if(RDEM_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
