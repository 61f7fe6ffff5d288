"""rdem.compact and rdem.sweep: the compaction of `rdem compact` and `rdem sweep`, from Python.

Exact expectations:
  - rdem.compact on 2 threads writes the same state.toml, byte for byte but its folder's
    name, as `rdem compact` on 1 thread with the same options (the engine is the same; results do not depend on
    the thread count), and the same summary apart from the wall time and threads;
  - a compaction stopped by Ctrl-C and called again with the same options ends in the state
    of the run straight through (the resume is bitwise);
  - Python's own SIGINT handler is back after a compaction;
  - a periodic cubic lattice of spheres of radius r and spacing l has phi = 4/3 pi r^3 / l^3.
"""
import csv
import json
import os
import pathlib
import signal
import subprocess
import sys
import textwrap
import time

import numpy as np
import pytest

import rdem

ROOT = pathlib.Path(__file__).resolve().parents[2]
RDEM = os.environ.get("RDEM_BINARY", str(ROOT / "build" / "rdem"))

SMALL = dict(shape="hexapod", alpha=2.0, np=60, seed=3)
VARYING = ("wall_seconds", "grain_steps_per_second", "threads")


def cli_compaction(out, extra=()):
    subprocess.run([RDEM, "compact", "--shape", "hexapod", "--alpha", "2", "--np", "60", "--seed", "3", "--quiet",
                    "--out", str(out), *extra], check=True)
    return json.loads((out / "summary.json").read_text())


def test_compact_is_rdem_compact_bit_for_bit(tmp_path):
    summary = rdem.compact(out=tmp_path / "py", threads=2, **SMALL)
    cli = cli_compaction(tmp_path / "cli")
    # The state names its folder (the output directory of a continued run): the one difference.
    state = (tmp_path / "py" / "state.toml").read_text().replace(str(tmp_path / "py"), str(tmp_path / "cli"))
    assert state == (tmp_path / "cli" / "state.toml").read_text()
    for key in cli:
        if key not in VARYING:
            assert summary[key] == cli[key], key
    assert summary["stopped_by"] == "energy" and summary["np"] == 60


def test_bad_keywords_raise_with_the_key(tmp_path):
    with pytest.raises(rdem.InputError, match=r"rdem\.compact\(\): key 'np': must be > 0"):
        rdem.compact(out=tmp_path / "a", np=0)
    with pytest.raises(rdem.InputError, match=r"key 'nparticles': is not an option.*stiffness_level"):
        rdem.compact(out=tmp_path / "a", nparticles=10)
    with pytest.raises(rdem.InputError, match=r"key 'mu': has the wrong type"):
        rdem.compact(out=tmp_path / "a", mu="rough")
    with pytest.raises(rdem.InputError, match=r"key 'alpha': applies to hexapod"):
        rdem.compact(out=tmp_path / "a", shape="cube", alpha=2.0)
    with pytest.raises(rdem.InputError, match=r"rdem\.sweep\(\): key 'alphas'"):
        rdem.sweep([], out=tmp_path / "s")
    assert not (tmp_path / "a").exists() and not (tmp_path / "s").exists()


def test_ctrl_c_stops_a_compaction_and_a_second_call_goes_on_bitwise(tmp_path):
    options = dict(SMALL, np=300, max_steps=0)
    script = textwrap.dedent(f"""\
        import signal, sys, rdem
        print("ready", flush=True)
        try:
            rdem.compact(out={str(tmp_path / "stopped")!r}, **{options!r})
            print("finished", flush=True)
        except KeyboardInterrupt as e:
            print("interrupted", "call it again" in str(e), flush=True)
        print("handler", signal.getsignal(signal.SIGINT) is signal.default_int_handler, flush=True)
        """)
    child = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True, env=dict(os.environ))
    assert child.stdout.readline().strip() == "ready"
    time.sleep(1.5)
    child.send_signal(signal.SIGINT)
    out, _ = child.communicate(timeout=120)
    assert child.returncode == 0
    assert out.split("\n")[:2] == ["interrupted True", "handler True"], out
    assert (tmp_path / "stopped" / "checkpoint.bin").exists()
    assert not (tmp_path / "stopped" / "summary.json").exists()
    resumed = rdem.compact(out=tmp_path / "stopped", **options)
    straight = rdem.compact(out=tmp_path / "straight", **options)
    stopped = (tmp_path / "stopped" / "state.toml").read_text().replace("stopped", "straight")
    assert stopped == (tmp_path / "straight" / "state.toml").read_text()
    assert resumed["steps"] == straight["steps"] and resumed["Zc"] == straight["Zc"]


def test_a_sweep_writes_its_table_and_reads_back_the_points_done(tmp_path):
    rows = rdem.sweep([1.0, 2.0], seeds=[1], out=tmp_path / "sweep", shape="hexapod", np=40)
    assert [r["alpha"] for r in rows] == [1.0, 2.0]
    assert all(r["stopped_by"] == "energy" for r in rows)
    with open(tmp_path / "sweep" / "sweep.csv") as f:
        table = list(csv.DictReader(f))
    assert [float(r["alpha"]) for r in table] == [1.0, 2.0]
    assert float(table[1]["Zc"]) == rows[1]["Zc"]
    again = rdem.sweep([1.0, 2.0], seeds=[1], out=tmp_path / "sweep", shape="hexapod", np=40)
    assert again == rows  # read from the summaries, not rerun (the wall time would differ)
    # A point made with other physics is refused, not reused (its folder name holds only
    # the shape, alpha and seed).
    with pytest.raises(rdem.InputError, match=r"summary\.json: key 'np': the point was made with np = 40, this "
                                              r"sweep asks for 41"):
        rdem.sweep([1.0, 2.0], seeds=[1], out=tmp_path / "sweep", shape="hexapod", np=41)


def test_the_packing_fraction_of_a_periodic_cubic_lattice(tmp_path):
    r, l, n = 0.5, 1.25, 3
    grains = "\n".join(f"[[grain]]\nshape = \"ball\"\nposition = [{l * (i + 0.5)}, {l * (j + 0.5)}, {l * (k + 0.5)}]"
                       for i in range(n) for j in range(n) for k in range(n))
    case = tmp_path / "lattice.toml"
    case.write_text(textwrap.dedent(f"""\
        [simulation]
        duration = 1.0
        time_step = 1e-3
        [material]
        kn = 1000.0
        en = 0.5
        [[shape]]
        name = "ball"
        kind = "sphere"
        radius = {r}
        [periodic_cell]
        size = [{n * l}, {n * l}, {n * l}]
        """) + grains + "\n")
    sim = rdem.Simulation(str(case))
    phi = sim.packing_fraction()
    assert phi["phi"] == pytest.approx(4.0 / 3.0 * np.pi * r**3 / l**3, rel=1e-12)
    assert phi["phi_core"] == phi["phi"]


def test_the_packing_fraction_in_the_pressure_sphere_is_the_summarys(tmp_path):
    summary = rdem.compact(out=tmp_path / "c", **SMALL)
    sim = rdem.Simulation(str(tmp_path / "c" / "state.toml"))
    phi = sim.packing_fraction()
    assert phi["phi"] == pytest.approx(summary["phi"], rel=1e-12)
