// rdem.compact and rdem.sweep: the paper's radial compaction (section 3.2) and its sweep over
// aspect ratios, run as `rdem compact` and `rdem sweep` run them (run/compaction_run.hpp,
// run/sweep_run.hpp), with the options as keywords (python/rdem/__init__.py turns them into
// JSON). The GIL is released during the run; Ctrl-C stops it cleanly after a checkpoint is
// written and raises KeyboardInterrupt; calling it again with the same options goes on.
#include <omp.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "bindings.hpp"
#include "io/compaction_summary.hpp"
#include "io/input_error.hpp"
#include "run/compaction_options.hpp"
#include "run/interrupt.hpp"
#include "run/sweep_run.hpp"
#include "simulation/setup.hpp"

namespace py = pybind11;

namespace rdem::python {
namespace {

/// Runs `work` with the GIL released and rdem's SIGINT/SIGTERM handlers installed (Python's
/// put back after). An interrupted run raises KeyboardInterrupt with rdem's message.
template <class Work>
auto runInterruptibly(const char* caller, int threads, Work work) {
  omp_set_num_threads(threads);
  try {
    py::gil_scoped_release released;
    ScopedInterruptHandlers handlers;
    return work();
  } catch (const Interrupted& e) {
    const std::string message = std::string(e.what()) + " (from Python: call it again with the same options)";
    PyErr_SetString(PyExc_KeyboardInterrupt, message.c_str());
    throw py::error_already_set();
  } catch (const CaseSetUpError& e) {  // np beyond the machine, or a region too small
    throw InputError(caller, 0, "np", e.what());
  }
}

/// The summary (io/compaction_summary.hpp) as JSON text, which __init__.py reads into a dict.
std::string compact(const std::string& keywords) {
  const CompactionOptions o = CompactionOptions::fromKeywords(keywords, "rdem.compact()");
  const CompactionRun run = o.toRun(o.alpha, o.seed, o.outDirectory);
  return toJson(runInterruptibly("rdem.compact()", run.threads, [&] { return runOrResumeCompaction(run); }));
}

/// Every point's summary as JSON text, in the order of alphas then seeds; DIR/sweep.csv written.
std::vector<std::string> sweep(const std::string& keywords, const std::vector<double>& alphas,
                               const std::vector<std::uint64_t>& seeds) {
  CompactionOptions o = CompactionOptions::fromKeywords(keywords, "rdem.sweep()");
  if (alphas.empty()) throw InputError("rdem.sweep()", 0, "alphas", "needs at least one aspect ratio");
  if (seeds.empty()) throw InputError("rdem.sweep()", 0, "seeds", "needs at least one seed");
  o.alphas = alphas;
  o.seeds = seeds;
  const std::vector<CompactionRun> runs = sweepPoints(o);
  const std::vector<CompactionSummary> rows = runInterruptibly("rdem.sweep()", o.threads, [&] {
    std::vector<CompactionSummary> done;
    for (const CompactionRun& run : runs) done.push_back(runSweepPoint(run));
    return done;
  });
  writeSweepTable(o.outDirectory, rows);
  std::vector<std::string> out;
  for (const CompactionSummary& s : rows) out.push_back(toJson(s));
  return out;
}

}  // namespace

void bindCompaction(py::module_& m) {
  m.def("_compact", &compact, py::arg("keywords"));
  m.def("_sweep", &sweep, py::arg("keywords"), py::arg("alphas"), py::arg("seeds"));
}

}  // namespace rdem::python
