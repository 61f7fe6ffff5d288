// The extension module _rdem: rdem's engine for Python. Errors keep the CLI's messages: bad
// input (file, line, key) raises rdem.InputError, a ValueError; a simulation that blows up
// raises rdem.SimulationError, a RuntimeError.
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "geometry/shape.hpp"
#include "io/input_error.hpp"
#include "simulation/simulation.hpp"

namespace py = pybind11;

PYBIND11_MODULE(_rdem, m) {
  m.doc() = "rdem: discrete element method for sphero-polyhedra (R-shapes); see python/rdem/__init__.py";
  static py::exception<rdem::InputError> inputError(m, "InputError", PyExc_ValueError);
  static py::exception<rdem::SimulationError> simulationError(m, "SimulationError", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const rdem::InputError& e) {
      inputError(e.what());
    } catch (const rdem::SimulationError& e) {
      simulationError(e.what());
    } catch (const rdem::ShapeError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  rdem::python::bindShapes(m);
  rdem::python::bindSimulation(m);
  rdem::python::bindCompaction(m);
}
