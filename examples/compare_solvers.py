"""Compare auvplan's solvers on a test function and on planning one leg through currents.

    python examples/compare_solvers.py
"""

import numpy as np

import auvplan as ap


def main():
    print(f"{'solver':<22}{'10-D rastrigin':>16}{'leg time (s)':>14}{'evaluations':>13}")
    field = ap.LambVortexField.random(11, seed=4, peak_speed_ratio=0.6)
    vehicle = ap.Vehicle.paper()
    start, goal = [1000, 1000, 20], [4000, 3000, 60]
    straight = ap.straight_leg_time(start, goal, field, vehicle.speed)
    for solver in ("foa", "nlopt:GN_CRS2_LM", "nlopt:GN_ISRES", "nlopt:LN_BOBYQA"):
        r = ap.minimize("rastrigin", np.tile([-5.12, 5.12], (10, 1)), solver=solver, seed=1,
                        **({"iterations": 499} if solver == "foa" else {"max_evaluations": 20000}))
        # Each solver alone on the leg's control-point problem (no reference seed, no polish).
        leg = ap.plan_local_path(start, goal, field, vehicle, solver=solver, seed=1, reference_seed=False, polish=None)
        print(f"{solver:<22}{r.cost:>16.3f}{leg.travel_time:>14.1f}{leg.evaluations:>13}")
    leg = ap.plan_local_path(start, goal, field, vehicle, seed=1)
    print(f"{'default planner':<22}{'':>16}{leg.travel_time:>14.1f}{leg.evaluations:>13}")
    print(f"straight leg time: {straight:.1f} s")


if __name__ == "__main__":
    main()
