"""The Python module (python/): the same engine as `rdem run`, its numpy views, its errors.

Closed forms and exact expectations:
  - a case stepped from Python on 2 threads gives bit for bit the positions and velocities
    `rdem run --max-steps N` writes on 1 thread (final_state.toml holds 17 significant digits,
    which read back to the same doubles);
  - a view is the engine's array: it sees every later step, stays valid (and keeps the
    simulation alive) when the simulation object is deleted, and refuses writes;
  - a rounded cube of core edge a and radius R has the Steiner volume
    a^3 + 6 a^2 R + 3 pi a R^2 + 4/3 pi R^3; a sphere 4/3 pi R^3.
"""
import gc
import math
import os
import pathlib
import signal
import subprocess
import sys
import textwrap
import weakref

import numpy as np
import pytest

import rdem

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tools"))
from state_file import grain_vectors  # noqa: E402

RDEM = os.environ.get("RDEM_BINARY", str(ROOT / "build" / "rdem"))

# 40 frictional hexapods poured into a box of six walls: contacts of every kind, friction
# history, rotations.
CASE = textwrap.dedent("""\
    [simulation]
    duration = 10.0
    gravity = [0, 0, -1]
    seed = 4

    [material]
    density = 1.0
    kn = 2000.0
    en = 0.5
    mu = 0.4

    [[shape]]
    name = "hexapod"
    kind = "hexapod"
    alpha = 3.0
    d = 0.4

    [[insert]]
    shape = "hexapod"
    count = 40
    box_min = [-1.6, -1.6, 0.0]
    box_max = [1.6, 1.6, 9.0]
    max_speed = 0.5

    [[wall]]
    point = [0, 0, 0]
    normal = [0, 0, 1]
    [[wall]]
    point = [-2, 0, 0]
    normal = [1, 0, 0]
    [[wall]]
    point = [2, 0, 0]
    normal = [-1, 0, 0]
    [[wall]]
    point = [0, -2, 0]
    normal = [0, 1, 0]
    [[wall]]
    point = [0, 2, 0]
    normal = [0, -1, 0]
    """)


@pytest.fixture
def case(tmp_path):
    path = tmp_path / "case.toml"
    path.write_text(CASE)
    return path


def test_the_module_steps_bit_for_bit_as_rdem_run(case, tmp_path):
    steps = 8000  # t = 4.1: the grains have landed on each other and on the floor
    subprocess.run([RDEM, "run", str(case), "--out", str(tmp_path / "cli"), "--max-steps", str(steps),
                    "--threads", "1", "--quiet"], check=True)
    state = tmp_path / "cli" / "final_state.toml"
    sim = rdem.Simulation(str(case), threads=2)
    sim.step(steps)
    assert sim.step_count == steps
    assert np.array_equal(sim.positions, np.array(grain_vectors(state, "position")))
    assert np.array_equal(sim.velocities, np.array(grain_vectors(state, "velocity")))
    assert sim.elastic_energy() > 0.0, "grains in contact"


def test_a_checkpoint_resumes_bit_for_bit_in_python_and_in_rdem_run(case, tmp_path):
    straight = rdem.Simulation(str(case))
    straight.step(6000)
    first = rdem.Simulation(str(case))
    first.step(3000)
    first.save_checkpoint(str(tmp_path / "saved"))
    again = rdem.Simulation.resume(str(tmp_path / "saved"), threads=2)
    assert again.step_count == 3000
    again.step(3000)
    assert np.array_equal(again.positions, straight.positions)
    assert np.array_equal(again.velocities, straight.velocities)
    subprocess.run([RDEM, "run", "--resume", str(tmp_path / "saved"), "--max-steps", "6000", "--quiet"], check=True)
    state = tmp_path / "saved" / "final_state.toml"
    assert np.array_equal(np.array(grain_vectors(state, "position")), straight.positions)
    with pytest.raises(rdem.InputError, match="checkpoint"):
        rdem.Simulation.resume(str(tmp_path / "nowhere"))


def test_a_view_sees_the_steps_and_never_dangles(case):
    sim = rdem.Simulation(str(case))
    x = sim.positions
    before = x.copy()
    sim.step(50)
    assert not np.array_equal(x, before), "the grains fell: the view sees it"
    assert np.array_equal(x, sim.positions)
    alive = weakref.ref(sim)
    seen = x.copy()
    del sim
    gc.collect()
    assert alive() is not None, "the view keeps the simulation alive"
    assert np.array_equal(x, seen)
    del x
    gc.collect()
    assert alive() is None, "and lets it go with the last view"


def test_views_are_read_only_and_shaped(case):
    sim = rdem.Simulation(str(case))
    for name, width in [("positions", 3), ("velocities", 3), ("angular_velocities", 3), ("forces", 3),
                        ("torques", 3), ("quaternions", 4)]:
        view = getattr(sim, name)
        assert view.shape == (40, width), name
        with pytest.raises(ValueError):
            view[0, 0] = 1.0
    q = sim.quaternions
    assert np.allclose(np.linalg.norm(q, axis=1), 1.0, rtol=0, atol=1e-12)


def test_contacts_are_a_structured_array_with_newtons_third_law(case):
    sim = rdem.Simulation(str(case))
    sim.step(8000)
    c = sim.contacts()
    assert set(c.dtype.names) == {"i", "j", "type", "boundary", "point", "normal", "overlap", "force"}
    grains, walls = c[c["boundary"] == 0], c[c["boundary"] == 1]
    assert len(grains) > 0 and len(walls) > 0
    loaded = np.linalg.norm(c["force"], axis=1) > 0.0
    assert loaded.any() and np.all(c["overlap"][loaded] < 0.0), "a contact pushes only where it overlaps"
    assert np.allclose(np.linalg.norm(c["normal"], axis=1), 1.0)
    assert set(np.unique(walls["type"])) == {rdem.CONTACT_TYPES.index("vertex_boundary")}
    # The net force on each grain is the sum of its contacts' forces (+ its weight m g), each
    # grain contact acting on i and, reversed, on j.
    net = np.zeros_like(sim.forces)
    np.add.at(net, grains["i"], grains["force"])
    np.add.at(net, grains["j"], -grains["force"])
    np.add.at(net, walls["i"], walls["force"])
    weight = sim.forces - net
    assert np.allclose(weight[:, :2], 0.0, atol=1e-9 * np.abs(sim.forces).max())
    assert np.allclose(weight[:, 2], weight[0, 2], rtol=1e-9), "the same weight on every grain"


def test_velocities_can_be_set_and_are_checked(case):
    sim = rdem.Simulation(str(case))
    v = np.zeros((len(sim), 3))
    v[:, 0] = 1.0
    sim.set_velocities(v)
    assert np.array_equal(sim.velocities, v)
    x0 = sim.positions.copy()
    sim.step(1)
    # Velocity Verlet: x1 = x0 + v dt + f/m dt^2/2; the grains are apart at the start, so f = m g.
    dt = sim.time_step
    assert np.allclose(sim.positions[:, 0] - x0[:, 0], dt, rtol=1e-12)
    with pytest.raises(ValueError, match="shape"):
        sim.set_velocities(np.zeros((3, 3)))
    v[5, 1] = np.nan
    with pytest.raises(ValueError, match="grain 5"):
        sim.set_velocities(v)


def test_a_cubic_lattice_has_its_closed_form_stress_fabric_and_coordination(tmp_path):
    # n^3 spheres of radius R at spacing l = 2R - d in a periodic cell of side n l: six
    # contacts per sphere, each of overlap -d, so sigma_aa = k_n d l / l^3 = k_n d / l^2,
    # sigma_ab = 0, fabric I/3, Z = 6 (tests/boundary/test_periodic_cell.cpp derives it).
    n, r, d, kn = 3, 0.5, 1e-3, 1e4
    l = 2 * r - d
    grains = "".join(f"[[grain]]\nshape = \"ball\"\nposition = [{l * (i + 0.5)}, {l * (j + 0.5)}, {l * (k + 0.5)}]\n"
                     for i in range(n) for j in range(n) for k in range(n))
    path = tmp_path / "lattice.toml"
    path.write_text(f"[simulation]\nduration = 1.0\n[material]\ndensity = 1.0\nkn = {kn}\nen = 0.5\n"
                    f"[[shape]]\nname = \"ball\"\nkind = \"sphere\"\nradius = {r}\n"
                    f"[periodic_cell]\nsize = [{n * l}, {n * l}, {n * l}]\n{grains}")
    sim = rdem.Simulation(str(path))
    sf = sim.stress_and_fabric()
    assert sf["volume"] == pytest.approx((n * l) ** 3, rel=1e-12)
    assert np.allclose(sf["stress"], kn * d / l**2 * np.eye(3), rtol=1e-9, atol=1e-9 * kn * d / l**2)
    assert np.allclose(sf["fabric"], np.eye(3) / 3.0, atol=1e-12)
    assert sf["fabric_anisotropy"] == pytest.approx(0.0, abs=1e-12)
    z = sim.coordination()
    assert z["Z_all_grains"] == pytest.approx(6.0) and z["rattlers"] == 0
    # Every contact carries f = k_n d: a threshold just below keeps them all, just above none.
    assert sim.coordination(force_threshold=0.999 * kn * d)["Z_all_grains"] == pytest.approx(6.0)
    below = sim.coordination(force_threshold=1.001 * kn * d)
    assert below["Z_all_grains"] == 0.0 and below["rattlers"] == n**3


def test_a_callback_stops_a_run(case):
    sim = rdem.Simulation(str(case))
    calls = []

    def until_300(s):
        calls.append(s.step_count)
        return s.step_count < 300

    made = sim.run(callback=until_300, every=100)
    assert made == 300 and sim.step_count == 300
    assert calls == [100, 200, 300]


def test_a_run_goes_to_the_case_end(case):
    sim = rdem.Simulation(str(case))
    made = sim.run(until=0.1, every=7)
    assert made == math.ceil(0.1 / sim.time_step - 1e-9)


def test_bad_arguments_raise_clear_errors(case, tmp_path):
    sim = rdem.Simulation(str(case))
    with pytest.raises(ValueError, match="n must be >= 0"):
        sim.step(-1)
    with pytest.raises(ValueError, match="every must be >= 1"):
        sim.run(every=0)
    with pytest.raises(ValueError, match="threads"):
        rdem.Simulation(str(case), threads=0)
    with pytest.raises(rdem.InputError, match="no such file"):
        rdem.Simulation(str(tmp_path / "missing.toml"))
    bad = tmp_path / "bad.toml"
    bad.write_text(CASE.replace("mu = 0.4", "mu = 0.4\nmuu = 1"))
    with pytest.raises(rdem.InputError, match=r"bad\.toml:11.*muu"):
        rdem.Simulation(str(bad))
    with pytest.raises(ValueError, match="alpha"):
        rdem.shapes.hexapod(alpha=0.5, d=1.0)


def test_ctrl_c_stops_a_long_step_cleanly(case):
    script = textwrap.dedent(f"""\
        import sys, rdem
        sim = rdem.Simulation({str(case)!r})
        print("ready", flush=True)
        try:
            sim.step(10**12)
        except KeyboardInterrupt:
            print("stopped", sim.step_count, flush=True)
        """)
    child = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True,
                             env=dict(os.environ))
    assert child.stdout.readline().strip() == "ready"
    import time
    time.sleep(1.0)
    child.send_signal(signal.SIGINT)
    out, _ = child.communicate(timeout=60)
    assert child.returncode == 0
    word, count = out.split()
    assert word == "stopped" and int(count) > 0 and int(count) % 100 == 0


def test_shapes_have_their_closed_form_volumes():
    a, r = 1.0, 0.1
    cube = rdem.shapes.cube(edge=a, radius=r)
    steiner = a**3 + 6 * a**2 * r + 3 * math.pi * a * r**2 + 4.0 / 3.0 * math.pi * r**3
    assert cube.volume == pytest.approx(steiner, rel=1e-9)
    assert cube.vertices.shape == (8, 3) and cube.edges.shape == (12, 2) and len(cube.faces) == 6
    ball = rdem.shapes.sphere(radius=0.5)
    assert ball.volume == pytest.approx(4.0 / 3.0 * math.pi * 0.125, rel=1e-12)
    assert ball.inertia_per_mass == pytest.approx([0.4 * 0.25] * 3, rel=1e-12)
    assert set(rdem.generator_names()) >= {"sphere", "hexapod", "pentagon", "cube"}
