#!/usr/bin/python3
"""Issue 24, "the rigid limit, cheaply": which cheap measure of a soft packing gives the Zc of
the same packing made with stiffer contacts? Three candidates, each measured on the final
state of `rdem compact --stiffness-level K` (DIR/state.toml, DIR/summary.json), against the
Zc of the stiffest run given:
  - a force threshold: Zc counting only contacts with f_n > eps <f_n> (the core grains'
    mean), eps in EPSILONS;
  - an extrapolation in k_n: Zc(k) = Zc_inf + A (p d / k)^(1/2) through the two softest runs
    (soft spheres: Z - Z_c grows as the square root of the overlap, which goes as p d / k);
  - stiffening: the softest packing continued with k_n x STIFFEN (time step / sqrt(STIFFEN),
    the membrane's terminal speed x sqrt(STIFFEN)) until the compaction's criterion holds
    again (E_kin < 1e-4 E_el and E_el steady within 1e-3 over 2 000 steps), its Zc then.

usage: PYTHONPATH=build/python python3 experiments/rigid_limit/rigid_limit.py [--stiffen 10]
           [--threads 2] DIR_SOFT DIR_MIDDLE DIR_STIFF
"""
import argparse
import json
import math
import pathlib
import re
import tomllib

import numpy as np

import rdem

EPSILONS = (0.0, 0.01, 0.03, 0.1, 0.2, 0.3)


def loaded(directory, threads=1, text=None):
    state = pathlib.Path(directory) / "state.toml"
    summary = json.loads((pathlib.Path(directory) / "summary.json").read_text())
    text = text if text is not None else state.read_text()
    sphere = tomllib.loads(text)["sphere"]
    sim = rdem.Simulation.from_text(text, str(state), threads)
    return sim, summary, sphere.get("center", [0.0, 0.0, 0.0])


def core_mean_force(sim, centre, core_radius):
    c = sim.contacts()
    grain = c[c["boundary"] == 0]
    x = sim.positions
    inside = np.linalg.norm(x - np.asarray(centre), axis=1) <= core_radius
    f = np.linalg.norm(grain["force"], axis=1)
    keep = inside[grain["i"]] & inside[grain["j"]] & (f > 0.0)
    return f[keep].mean()


def thresholded(sim, centre, core_radius):
    mean = core_mean_force(sim, centre, core_radius)
    return {eps: sim.coordination(centre=centre, core_radius=core_radius, force_threshold=eps * mean)["Zc"]
            for eps in EPSILONS}


def stiffened(directory, factor, threads):
    text = (pathlib.Path(directory) / "state.toml").read_text()
    def scale(key, by, text):
        return re.sub(rf"^{key} = (\S+)$", lambda m: f"{key} = {float(m.group(1)) * by!r}", text, count=1,
                      flags=re.M)
    text = scale("kn", factor, text)
    text = scale("time_step", 1.0 / math.sqrt(factor), text)
    text = scale("terminal_speed", math.sqrt(factor), text)
    sim, summary, centre = loaded(directory, threads, text)
    window, steps, history = 2000, 0, []
    previous = sim.elastic_energy()
    while steps < 400_000:
        sim.step(window)
        steps += window
        e_el, e_kin = sim.elastic_energy(), sim.kinetic_energy()
        zc = sim.coordination(centre=centre, core_radius=summary["core_radius"])["Zc"]
        history.append((steps, zc, e_kin / e_el))
        if e_kin < 1e-4 * e_el and abs(e_el - previous) < 1e-3 * e_el:
            break
        previous = e_el
    return steps, history


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("soft")
    parser.add_argument("middle")
    parser.add_argument("stiff")
    parser.add_argument("--stiffen", type=float, default=10.0)
    parser.add_argument("--threads", type=int, default=2)
    args = parser.parse_args()

    rows = {}
    for name in (args.soft, args.middle, args.stiff):
        sim, summary, centre = loaded(name)
        again = sim.coordination(centre=centre, core_radius=summary["core_radius"])["Zc"]
        assert again == summary["Zc"], (again, summary["Zc"])  # the state is the summary's packing
        rows[name] = (summary, thresholded(sim, centre, summary["core_radius"]))
    print("stiffness_level  steps  phi_core  Zc    " + "  ".join(f"eps={e:<5}" for e in EPSILONS[1:]))
    for name, (s, by_eps) in rows.items():
        print(f"{s['stiffness_level']:15.0f} {s['steps']:7d}  {s['phi_core']:.4f}  {s['Zc']:.3f} " +
              "  ".join(f"{by_eps[e]:9.3f}" for e in EPSILONS[1:]))
    (s1, _), (s2, _), (s3, _) = rows[args.soft], rows[args.middle], rows[args.stiff]
    x1, x2 = s1["stiffness_level"] ** -0.5, s2["stiffness_level"] ** -0.5
    slope = (s1["Zc"] - s2["Zc"]) / (x1 - x2)
    zc_inf = s2["Zc"] - slope * x2
    x3 = s3["stiffness_level"] ** -0.5
    print(f"extrapolation through the two softest: Zc_inf = {zc_inf:.3f}; at the stiffest's k it predicts "
          f"{zc_inf + slope * x3:.3f} (measured {s3['Zc']:.3f})")
    steps, history = stiffened(args.soft, args.stiffen, args.threads)
    for step, zc, ratio in history[:: max(1, len(history) // 8)] + history[-1:]:
        print(f"  stiffened x{args.stiffen:g}: step {step:6d}  Zc {zc:.3f}  E_kin/E_el {ratio:.2e}")
    print(f"stiffening the softest x{args.stiffen:g}: {steps} more steps, Zc {history[-1][1]:.3f} "
          f"(a run at that stiffness from the start: {s3['Zc']:.3f} in {s3['steps']} steps)")


if __name__ == "__main__":
    main()
