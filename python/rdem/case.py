"""rdem.Case: a case built in Python, table by table, with the keys of a case file (README,
"Case file (TOML)"). It is written as TOML and read by the reader `rdem run` uses, so every
key is checked as in a file: a bad one raises rdem.InputError naming the table's key and the
line of case.to_toml() it is on.

    case = rdem.Case(duration=2.0, gravity=[0, 0, -9.81])      # [simulation]
    case.set("material", kn=1e4, en=0.5, mu=0.3)                # a [table]
    case.shape("bead", rdem.shapes.sphere(radius=0.05))         # an rdem.Shape, or kind=...
    case.add("insert", shape="bead", count=200, box_min=[0, 0, 0], box_max=[1, 1, 2])
    case.add("wall", point=[0, 0, 0], normal=[0, 0, 1])         # a [[table]], once per call
    sim = case.simulation(threads=2)                            # an rdem.Simulation
"""
import math
import numbers

import numpy as np

from ._rdem import Shape, Simulation


def _value(v, where):
    if isinstance(v, (bool, np.bool_)):
        return "true" if v else "false"
    if isinstance(v, numbers.Integral):
        return str(int(v))
    if isinstance(v, numbers.Real):
        if not math.isfinite(v):
            raise ValueError(f"rdem.Case: {where} is not a finite number ({v})")
        return repr(float(v))
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'
    if isinstance(v, np.ndarray):
        v = v.tolist()
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_value(x, where) for x in v) + "]"
    raise ValueError(f"rdem.Case: {where} has a value TOML cannot hold ({type(v).__name__})")


def _table(header, keys):
    lines = [header]
    for key, v in keys.items():
        lines.append(f"{key} = {_value(v, header.strip('[]') + '.' + key)}")
    return "\n".join(lines)


class Case:
    """A case file's tables: set(table, ...) for a [table], add(table, ...) for one more
    [[table]]; shape() and grains() for the shapes and explicit grains from Python objects."""

    def __init__(self, **simulation):
        self._tables = {"simulation": dict(simulation)}
        self._arrays = []  # (table, keys) in the order added

    def set(self, table, **keys):
        """Keys of a [table] (simulation, material, sphere, periodic_cell, output), merged."""
        self._tables.setdefault(table, {}).update(keys)
        return self

    def add(self, table, **keys):
        """One [[table]] (shape, grain, insert, wall, mesh_wall, inlet, outlet, material)."""
        self._arrays.append((table, dict(keys)))
        return self

    def shape(self, name, shape=None, **keys):
        """A [[shape]]: an rdem.Shape (its skeleton, radius and mass properties, as kind
        "explicit" in its principal frame), or the keys of a generator (kind="hexapod", ...)."""
        if shape is None:
            return self.add("shape", name=name, **keys)
        if not isinstance(shape, Shape):
            raise ValueError(f"rdem.Case.shape: {name!r} needs an rdem.Shape or keys, not {type(shape).__name__}")
        table = dict(name=name, kind="explicit", radius=shape.radius, vertices=shape.vertices,
                     volume=shape.volume, inertia_per_mass=list(shape.inertia_per_mass))
        if len(shape.edges):
            table["edges"] = shape.edges
        if shape.faces:
            table["faces"] = shape.faces
        return self.add("shape", **table, **keys)

    def grains(self, shape, positions, velocities=None, quaternions=None):
        """One [[grain]] per row of positions (k, 3), with optional velocities (k, 3) and
        quaternions (k, 4) as [x, y, z, w] (the order of Simulation.quaternions)."""
        positions = np.asarray(positions, dtype=float).reshape(-1, 3)
        for k, x in enumerate(positions):
            table = dict(shape=shape, position=x)
            if velocities is not None:
                table["velocity"] = np.asarray(velocities, dtype=float).reshape(-1, 3)[k]
            if quaternions is not None:
                q = np.asarray(quaternions, dtype=float).reshape(-1, 4)[k]
                table["orientation"] = [q[3], q[0], q[1], q[2]]
            self.add("grain", **table)
        return self

    def to_toml(self):
        """The case file this case is."""
        parts = [_table(f"[{name}]", keys) for name, keys in self._tables.items()]
        parts += [_table(f"[[{name}]]", keys) for name, keys in self._arrays]
        return "\n\n".join(parts) + "\n"

    def write(self, path):
        """Writes the case file (for `rdem run path`)."""
        with open(path, "w") as f:
            f.write(self.to_toml())

    def simulation(self, threads=1, name="<rdem.Case>"):
        """An rdem.Simulation of this case, set up as `rdem run` sets up its file."""
        return Simulation.from_text(self.to_toml(), name, threads)
