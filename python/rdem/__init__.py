"""rdem: the discrete element method for sphero-polyhedra (R-shapes), from Python.

The same engine as the `rdem` command (the extension _rdem, built by the CMake project):

    import rdem
    sim = rdem.Simulation("examples/incline/case.toml", threads=2)
    sim.step(1000)                 # or sim.run(until=..., callback=f, every=100)
    x = sim.positions              # (n, 3) numpy view of the engine's array, read-only
    cube = rdem.shapes.cube(edge=1.0, radius=0.1)
    summary = rdem.compact(out="c", shape="hexapod", alpha=2, np=200, threads=2)   # a dict

rdem.compact and rdem.sweep take the options of `rdem compact` as keywords, with _ for -
(np=, mu=, en=, stiffness_level=, dt_fraction=, ...: the README's table).

Errors: rdem.InputError (a ValueError) names the file, line and key of bad input, as the
command line does; rdem.SimulationError (a RuntimeError) a run that blew up.
"""
import os as _os

# How OpenMP threads wait, chosen before libgomp is loaded, as the rdem executable chooses
# (src/app/thread_waiting.hpp): a short spin on an idle machine, an immediate sleep when other
# tasks are runnable, unless the user chose.
def _choose_thread_waiting():
    if "OMP_WAIT_POLICY" in _os.environ or "GOMP_SPINCOUNT" in _os.environ:
        return
    running = 0
    try:
        with open("/proc/stat") as f:
            running = next((int(line.split()[1]) for line in f if line.startswith("procs_running")), 0)
    except (OSError, ValueError):
        pass
    if running > 1:
        _os.environ["OMP_WAIT_POLICY"] = "passive"
    else:
        _os.environ["GOMP_SPINCOUNT"] = "1000"


_choose_thread_waiting()

from ._rdem import CONTACT_TYPES, InputError, Shape, Simulation, SimulationError, generator_names  # noqa: F401
from ._rdem import _compact, _sweep
from . import shapes  # noqa: F401
from .case import Case  # noqa: F401
import json as _json

__all__ = ["CONTACT_TYPES", "Case", "InputError", "Shape", "Simulation", "SimulationError", "compact", "generator_names",
           "shapes", "sweep"]


def compact(out="compaction", quiet=True, **options):
    """One radial compaction under a constant pressure (paper, section 3.2), as `rdem compact`
    runs it, into the folder `out` (summary.json, timeseries.csv, state.toml); returns the
    summary as a dict (phi, phi_core, Z, Zc, ...). A checkpoint left in `out` by an interrupted
    run with the same options is continued. Ctrl-C stops it after saving a checkpoint."""
    return _json.loads(_compact(_json.dumps(dict(options, out=str(out), quiet=quiet))))


def sweep(alphas, seeds=(1,), out="sweep", quiet=True, **options):
    """One compaction per aspect ratio and seed into out/<shape>_a<alpha>_s<seed>/, as
    `rdem sweep` runs them (a point already done is read back, refused with rdem.InputError
    when made with other physics; an interrupted one continued),
    and out/sweep.csv; returns the summaries as a list of dicts, alphas first, then seeds."""
    rows = _sweep(_json.dumps(dict(options, out=str(out), quiet=quiet)), [float(a) for a in alphas],
                  [int(s) for s in seeds])
    return [_json.loads(r) for r in rows]
