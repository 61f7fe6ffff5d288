// The pieces of the Python module _rdem (python/rdem/ wraps it): each file binds one part of
// the engine; module.cpp assembles them and maps rdem's errors to Python exceptions.
#pragma once

#include <pybind11/pybind11.h>

namespace rdem::python {

/// rdem.Shape and the generators of rdem.shapes (shapes.cpp).
void bindShapes(pybind11::module_& m);
/// rdem.Simulation: a case loaded, stepped, its state as numpy views (simulation.cpp).
void bindSimulation(pybind11::module_& m);
/// rdem.compact and rdem.sweep (compaction.cpp; the keywords are read in __init__.py).
void bindCompaction(pybind11::module_& m);

}  // namespace rdem::python
