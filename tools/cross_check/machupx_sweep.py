#!/usr/bin/env python3
# Not part of the build or the tests: the peer side of bench/compare_machupx.md. Only the input is ours;
# MachUpX is neither copied nor a dependency.
# The sweep that `aerobat sweep planforms/rectangular_ar6.yaml --section-law flat_plate -n 80` runs: a flat
# rectangular wing of 1.2 m x 0.2 m (AR 6), section law c_l = pi sin(2 a) (MachUpX's "functional" airfoil),
# no drag or moment, at alpha = START:STOP:STEP deg with MachUpX's nonlinear solver (its defaults) and N horseshoes per
# semispan (aerobat's 80 stations over the span are N = 40). Arguments: [N] [START STOP STEP].
# Prints alpha_deg,CL,converged per angle and, on stderr, how many angles failed.
#
# The scene and its aircraft are built once and each angle is set with Scene.set_aircraft_state, as a
# MachUpX user sweeps: building the aircraft integrates its geometry (scipy quad, about 0.05 s a build),
# which is no part of solving an angle. solve_forces starts every angle from MachUpX's linear solution
# at that angle (its default initial_guess), not from the previous answer. MACHUPX_SCENE_PER_ANGLE=1 builds a new scene for every angle
# instead, which is how this script ran for docs/performance.md's issue-19 first and second passes.
import math
import os
import sys

# MACHUP_DIR holds machupX/ and airfoil_db/ from snapshots of usuaero/MachUpX and usuaero/AirfoilDatabase,
# and stubs/ an empty stl module (numpy-stl is only used to export meshes).
root = os.environ.get("MACHUP_DIR", "/tmp/machup")
sys.path[:0] = [os.path.join(root, "stubs"), root]
import numpy as np  # noqa: E402
import machupX as MX  # noqa: E402

N = int(sys.argv[1]) if len(sys.argv) > 1 else 40
start, stop, step = (float(v) for v in sys.argv[2:5]) if len(sys.argv) > 4 else (0.0, 90.0, 1.0)

airplane = {
    "CG": [0, 0, 0], "weight": 1.0,
    "reference": {"area": 0.24, "longitudinal_length": 0.2, "lateral_length": 1.2},
    "airfoils": {"flat": {"type": "functional",
                          "CL": lambda **k: math.pi * np.sin(2.0 * np.asarray(k.get("alpha", 0.0))),
                          "CD": lambda **k: 0.0 * np.asarray(k.get("alpha", 0.0)),
                          "Cm": lambda **k: 0.0 * np.asarray(k.get("alpha", 0.0))}},
    "wings": {"wing": {"ID": 1, "side": "both", "is_main": True, "semispan": 0.6, "chord": 0.2,
                       "airfoil": "flat", "grid": {"N": N}}},
}

per_angle = os.environ.get("MACHUPX_SCENE_PER_ANGLE", "0") == "1"


def new_scene(alpha):
    # MachUpX's own solver defaults (convergence 1e-10, relaxation 1, at most 100 iterations).
    scene = MX.Scene({"solver": {"type": "nonlinear"}, "units": "SI", "scene": {}})
    scene.add_aircraft("plane", airplane, state={"velocity": 10.0, "alpha": alpha, "beta": 0.0})
    return scene


failed = 0
print("alpha_deg,CL,converged")
count = int(round((stop - start) / step)) + 1
scene = None if per_angle else new_scene(start)
for i in range(count):
    alpha = start + i * step
    if per_angle:
        scene = new_scene(alpha)
    else:
        scene.set_aircraft_state(state={"velocity": 10.0, "alpha": alpha, "beta": 0.0}, aircraft="plane")
    try:
        fm = scene.solve_forces(dimensional=False, non_dimensional=True, verbose=False)
        CL = fm["plane"]["total"]["CL"]
        ok = math.isfinite(CL)
    except Exception:  # MachUpX raises when its nonlinear solver does not converge
        CL, ok = float("nan"), False
    failed += not ok
    print(f"{alpha:g},{CL:.10g},{int(ok)}")
mode = "a new scene per angle" if per_angle else "one scene"
print(f"machupx_sweep: {failed} of {count} angles failed (N = {N} per semispan, {mode})", file=sys.stderr)
