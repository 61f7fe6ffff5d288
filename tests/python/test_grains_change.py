"""Grains set, added and removed between steps from Python, and views that never dangle.

Closed forms and exact expectations:
  - a free sphere (no gravity, no contact) set at x0 with velocity u is at x0 + n dt u after
    n steps (velocity Verlet with no force: exact drift, to round-off);
  - a sphere added at rest at distance s < 2R from another's centre is, after one step, in a
    contact of overlap s - 2R whose force is k_n (2R - s) along the line of centres (the
    dashpot sees no relative velocity: the first half kick has no force, so nothing moved);
  - removing a grain keeps the others' order: the positions are those of before with its row
    taken out, exactly; removing grain 0, which touched nothing, renumbers every other one and
    leaves their trajectory bit for bit that of the case without it (contacts and friction
    histories follow their grains);
  - a view taken before grains came or went keeps the values of that moment (its arrays are
    kept by its generation); one taken after has the new number of rows.
"""
import gc
import math
import pathlib
import textwrap

import numpy as np
import pytest

import rdem

ROOT = pathlib.Path(__file__).resolve().parents[2]

BALLS = textwrap.dedent("""\
    [simulation]
    duration = 1.0
    time_step = 1e-3
    [material]
    density = 1.0
    kn = 1000.0
    en = 0.5
    [[shape]]
    name = "ball"
    kind = "sphere"
    radius = 0.5
    [[grain]]
    shape = "ball"
    position = [0.0, 0.0, 0.0]
    """)

# 40 hexapods poured into a box; an extra grain appended far above it (it falls freely,
# touching nothing) for the removal test.
POURED = (ROOT / "tests" / "python" / "test_simulation.py").read_text().split('CASE = textwrap.dedent("""\\\n')[1]
POURED = POURED.split('""")')[0]
FAR_GRAIN = '\n[[grain]]\nshape = "hexapod"\nposition = [0.0, 0.0, 1000.0]\n'


def simulation(tmp_path, text, name="case.toml"):
    path = tmp_path / name
    path.write_text(text)
    return rdem.Simulation(str(path))


def test_a_free_sphere_set_in_place_drifts_exactly(tmp_path):
    sim = simulation(tmp_path, BALLS)
    sim.set_positions(np.array([[5.0, -1.0, 2.0]]))
    sim.set_velocities(np.array([[1.0, 0.5, -0.25]]))
    sim.step(10)
    expected = np.array([5.0, -1.0, 2.0]) + 10 * sim.time_step * np.array([1.0, 0.5, -0.25])
    assert sim.positions[0] == pytest.approx(expected, abs=1e-14)


def test_an_added_sphere_is_in_the_next_steps_contacts_with_the_spring_force(tmp_path):
    sim = simulation(tmp_path, BALLS)
    s = 0.9  # centre distance; 2R = 1
    sim.add_grains([0], np.array([[s, 0.0, 0.0]]))
    assert len(sim) == 2 and list(sim.shape_indices) == [0, 0]
    sim.step(1)
    contacts = sim.contacts()
    assert len(contacts) == 1
    c = contacts[0]
    assert {int(c["i"]), int(c["j"])} == {0, 1}
    assert c["overlap"] == pytest.approx(s - 1.0, abs=1e-12)
    assert np.linalg.norm(c["force"]) == pytest.approx(1000.0 * (1.0 - s), rel=1e-9)
    assert abs(c["force"][0]) == pytest.approx(np.linalg.norm(c["force"]), rel=1e-12)


def test_removing_a_grain_keeps_the_others_order(tmp_path):
    sim = simulation(tmp_path, POURED)
    sim.step(400)
    before = np.array(sim.positions)
    sim.remove_grains([3, 17])
    assert len(sim) == 38
    assert np.array_equal(sim.positions, np.delete(before, [3, 17], axis=0))
    sim.step(200)  # the contacts and histories of the others go on


def test_removing_a_grain_that_touched_nothing_leaves_the_others_bit_for_bit(tmp_path):
    with_extra = simulation(tmp_path, POURED + FAR_GRAIN, "extra.toml")
    without = simulation(tmp_path, POURED, "plain.toml")
    assert len(with_extra) == len(without) + 1
    with_extra.step(8000)  # t = 4.1: the hexapods have landed on each other
    assert with_extra.positions[0][2] > 900.0  # the case's [[grain]] comes before its insertion
    grain_contacts = with_extra.contacts()
    assert (grain_contacts["boundary"] == 0).sum() > 20  # friction histories to carry over
    with_extra.remove_grains([0])  # every other grain is renumbered
    with_extra.step(1000)
    without.step(9000)
    assert np.array_equal(with_extra.positions, without.positions)
    assert np.array_equal(with_extra.velocities, without.velocities)


def test_a_view_from_before_grains_came_keeps_that_moment_and_never_dangles(tmp_path):
    sim = simulation(tmp_path, POURED)
    sim.step(100)
    old = sim.positions
    snapshot = old.copy()
    sim.remove_grains([0])
    sim.add_grains([0, 0], np.array([[0.0, 0.0, 20.0], [0.0, 0.0, 22.0]]))
    for k in range(20):  # churn the allocator
        sim.step(10)
        sim.add_grains([0], np.array([[0.0, 0.0, 30.0 + 2.0 * k]]))
        sim.remove_grains([len(sim) - 1])
    assert np.array_equal(old, snapshot)
    assert sim.positions.shape == (41, 3)
    assert type(old.base).__name__ == "StateGeneration"
    view = sim.positions
    del sim
    gc.collect()
    assert view.shape == (41, 3) and np.isfinite(view).all()
    assert np.array_equal(old, snapshot)


def test_views_through_an_inlet_and_an_outlet(tmp_path):
    sim = rdem.Simulation(str(ROOT / "examples" / "hopper" / "case.toml"))
    first = sim.positions
    snapshot = first.copy()
    sim.step(200)
    assert np.array_equal(first, snapshot)
    assert sim.positions.shape == (len(sim), 3)


def test_bad_grain_changes_raise_and_change_nothing(tmp_path):
    sim = simulation(tmp_path, BALLS)
    with pytest.raises(ValueError, match="grain 5 does not exist"):
        sim.remove_grains([5])
    with pytest.raises(ValueError, match="grain 0 is given twice"):
        sim.remove_grains([0, 0])
    with pytest.raises(ValueError, match="shape 2 does not exist"):
        sim.add_grains([2], np.zeros((1, 3)))
    with pytest.raises(ValueError, match="positions of new grain 0 is not finite"):
        sim.add_grains([0], np.array([[math.nan, 0.0, 0.0]]))
    with pytest.raises(ValueError, match=r"shape \(1, 3\)"):
        sim.add_grains([0], np.zeros((2, 3)))
    with pytest.raises(ValueError, match="set_positions: the value of grain 0 is not finite"):
        sim.set_positions(np.array([[math.inf, 0.0, 0.0]]))
    assert len(sim) == 1 and np.array_equal(sim.positions, [[0.0, 0.0, 0.0]])


def test_a_shapes_surface_is_a_closed_mesh_on_its_swept_surface():
    r = 0.5
    points, triangles = rdem.shapes.sphere(radius=r).surface(resolution=24)
    assert np.linalg.norm(points, axis=1) == pytest.approx(r, abs=1e-12)
    a, b, c = (points[triangles[:, k]] for k in range(3))
    volume = np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6.0  # outward triangles: > 0
    exact = 4.0 / 3.0 * math.pi * r**3
    # Inscribed: below the ball, within the O((2 pi / 24)^2) of the chords.
    assert 0.95 * exact < volume < exact
    cube_points, cube_triangles = rdem.shapes.cube(edge=1.0, radius=0.1).surface()
    assert cube_triangles.max() < len(cube_points) and cube_triangles.shape[1] == 3
    with pytest.raises(ValueError, match="resolution"):
        rdem.shapes.sphere(radius=r).surface(resolution=2)


def test_a_rockable_library_shape_is_read():
    cube = rdem.shapes.shp(ROOT / "fuzz" / "rockable_library.shp", "cube")
    assert cube.name == "cube" and cube.vertices.shape == (8, 3)
    with pytest.raises(rdem.InputError, match="cube"):
        rdem.shapes.shp(ROOT / "fuzz" / "rockable_library.shp", "no_such_shape")
