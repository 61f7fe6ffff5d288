# The Python module `rdem` (pybind11): the engine itself, linked from rdem_core, as the
# extension _rdem inside the pure-Python package python/rdem/. In the build tree the package
# is assembled in <build>/python/rdem, so that PYTHONPATH=<build>/python imports it.
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
find_package(pybind11 CONFIG QUIET)
if(NOT (pybind11_FOUND AND Python3_Development.Module_FOUND))
  if(RDEM_REQUIRE_PYTHON)  # CI: a missing module must fail, not skip its tests
    message(FATAL_ERROR "rdem: RDEM_REQUIRE_PYTHON, but no pybind11 (pybind11-dev) or Python headers (python3-dev)")
  endif()
  message(STATUS "rdem: no pybind11 (Debian's pybind11-dev) or Python headers: the Python module is not built")
  return()
endif()

file(GLOB RDEM_PYTHON_BINDINGS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bindings/*.cpp)
pybind11_add_module(rdem_python MODULE ${RDEM_PYTHON_BINDINGS})
target_link_libraries(rdem_python PRIVATE rdem_core)
set(RDEM_PYTHON_PACKAGE ${CMAKE_BINARY_DIR}/python/rdem)
set_target_properties(rdem_python PROPERTIES OUTPUT_NAME _rdem LIBRARY_OUTPUT_DIRECTORY ${RDEM_PYTHON_PACKAGE})

file(GLOB RDEM_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/rdem/*.py)
add_custom_target(rdem_python_package ALL
  COMMAND ${CMAKE_COMMAND} -E make_directory ${RDEM_PYTHON_PACKAGE}
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${RDEM_PYTHON_SOURCES} ${RDEM_PYTHON_PACKAGE}
  DEPENDS ${RDEM_PYTHON_SOURCES} COMMENT "Assembling the Python package in the build tree")
add_dependencies(rdem_python rdem_python_package)
set(RDEM_PYTHON_BUILT ON PARENT_SCOPE)

# `cmake --install BUILD --prefix P` puts the package in P/lib/python3.X/dist-packages/rdem:
# with the default prefix /usr/local, Debian's /usr/bin/python3 finds it there.
set(RDEM_PYTHON_INSTALL_DIR lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages/rdem
    CACHE PATH "where `cmake --install` puts the Python package (relative to the prefix)")
install(TARGETS rdem_python LIBRARY DESTINATION ${RDEM_PYTHON_INSTALL_DIR})
install(FILES ${RDEM_PYTHON_SOURCES} DESTINATION ${RDEM_PYTHON_INSTALL_DIR})
