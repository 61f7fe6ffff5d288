#!/usr/bin/python3
"""Writes packing.ipynb (the notebook's source is kept here, as plain Python, so that its
diffs read): python3 examples/python/make_notebook.py"""
import pathlib

import nbformat
from nbformat.v4 import new_code_cell, new_markdown_cell, new_notebook

cells = [
    new_markdown_cell("""# A packing with rdem from Python

This notebook builds a case (150 frictional spheres of three sizes poured into a box of five
walls under gravity), runs it with the engine itself (`import rdem`), shows the packing with
matplotlib and computes the distribution of the contact normals.
Run it from the repository with `PYTHONPATH=build/python jupyter notebook examples/python/packing.ipynb`."""),
    new_code_cell("""import numpy as np
import matplotlib.pyplot as plt
import rdem

sizes = {"small": 0.4, "middle": 0.5, "large": 0.6}   # radii
case = rdem.Case(duration=16.0, gravity=[0, 0, -1], seed=3)          # [simulation]
case.set("material", density=1.0, kn=5000.0, en=0.3, mu=0.4)
for name, r in sizes.items():
    case.shape(name, rdem.shapes.sphere(radius=r))
    case.add("insert", shape=name, count=50, box_min=[-2.4, -2.4, 0.6], box_max=[2.4, 2.4, 24.0])
for point, normal in [((0, 0, 0), (0, 0, 1)), ((-3, 0, 0), (1, 0, 0)), ((3, 0, 0), (-1, 0, 0)),
                      ((0, -3, 0), (0, 1, 0)), ((0, 3, 0), (0, -1, 0))]:
    case.add("wall", point=point, normal=normal)
sim = case.simulation(threads=1)          # the TOML of case.to_toml(), read as rdem run reads it
print(len(sim), "grains, time step", sim.time_step)"""),
    new_code_cell("""times, energies = [], []
def record(s):
    times.append(s.time)
    energies.append(s.kinetic_energy())
steps = sim.run(every=500, callback=record)
print(steps, "steps to t =", round(sim.time, 3), "; kinetic energy at the end", energies[-1])
plt.semilogy(times, energies)
plt.xlabel("time"); plt.ylabel("kinetic energy"); plt.title("the grains fall and settle")
plt.show()"""),
    new_code_cell("""x = sim.positions                                   # (n, 3) read-only view, no copy
radius = np.array([shape.radius for shape in sim.shapes])[sim.shape_indices]
fig = plt.figure(figsize=(6, 6))
ax = fig.add_subplot(projection="3d")
ax.scatter(x[:, 0], x[:, 1], x[:, 2], s=(60 * radius) ** 2, c=x[:, 2], cmap="viridis", alpha=0.9)
ax.set_box_aspect((1, 1, np.ptp(x[:, 2]) / 6.0))
ax.set_title(f"{len(sim)} spheres at t = {sim.time:.0f}, coloured by height")
plt.show()
solid = np.sum(4.0 / 3.0 * np.pi * radius ** 3)
height = x[:, 2].max() + radius.max()
print(f"bed height about {height:.2f}, mean packing fraction below it about {solid / (36.0 * height):.3f}")"""),
    new_markdown_cell("""The contact normals of the grain contacts that carry a force: the fabric tensor
F = ⟨n ⊗ n⟩ (trace 1; F = I/3 for isotropic normals) and the distribution of the normals'
angle to the vertical. For isotropic normals |cos θ| is uniform on [0, 1]; gravity makes the
vertical contacts more numerous."""),
    new_code_cell("""c = sim.contacts()                                   # structured array, a copy
grain = c[c["boundary"] == 0]
loaded = grain[np.linalg.norm(grain["force"], axis=1) > 0.0]
n = loaded["normal"]
fabric = n.T @ n / len(n)
print(len(loaded), "loaded grain contacts; coordination Z =", round(2 * len(loaded) / len(sim), 3))
print("fabric tensor:\\n", np.round(fabric, 3))
cos_theta = np.abs(n[:, 2])
plt.hist(cos_theta, bins=10, range=(0, 1), density=True, alpha=0.7, label="rdem")
plt.axhline(1.0, color="k", ls="--", label="isotropic")
plt.xlabel("|cos θ| (θ: angle of the normal to the vertical)"); plt.ylabel("density")
plt.legend(); plt.show()"""),
]
nb = new_notebook(cells=cells, metadata={"kernelspec": {"name": "python3", "display_name": "Python 3",
                                                        "language": "python"}})
nbformat.write(nb, pathlib.Path(__file__).with_name("packing.ipynb"))
