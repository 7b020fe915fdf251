"""Compare auvplan's solvers on a test function and on a leg-shaping problem.

    python examples/compare_solvers.py
"""

import numpy as np

import auvplan as ap


def shape_leg(field, vehicle, start, goal, solver, seed):
    """Choose the two inner control points of a cubic B-spline leg to minimise C_℘."""
    start, goal = np.asarray(start, float), np.asarray(goal, float)
    span = np.linalg.norm(goal - start)
    lo = np.minimum(start, goal) - 0.5 * span
    hi = np.maximum(start, goal) + 0.5 * span
    bounds = np.column_stack([np.tile(lo[:2], 2), np.tile(hi[:2], 2)])
    depth = np.linspace(start[2], goal[2], 4)[1:3]

    def cost(x):
        inner = np.column_stack([x.reshape(2, 2), depth])
        spline = ap.BSpline(np.vstack([start, inner, goal]))
        return ap.evaluate_path(spline.sample_arc_length(60), field, vehicle).cost

    return ap.minimize(cost, bounds, solver=solver, seed=seed,
                       **({"population": 20, "iterations": 60} if solver == "foa" else {"max_evaluations": 1220}))


def main():
    print(f"{'solver':<22}{'10-D rastrigin':>16}{'leg cost (s)':>14}{'evaluations':>13}")
    field = ap.LambVortexField.random(11, seed=4, peak_speed_ratio=0.6)
    vehicle = ap.Vehicle.paper()
    start, goal = [1000, 1000, 20], [8000, 7000, 60]
    straight = ap.straight_leg_time(start, goal, field, vehicle.speed)
    for solver in ("foa", "nlopt:GN_CRS2_LM", "nlopt:GN_ISRES", "nlopt:LN_BOBYQA"):
        r = ap.minimize("rastrigin", np.tile([-5.12, 5.12], (10, 1)), solver=solver, seed=1,
                        **({"iterations": 499} if solver == "foa" else {"max_evaluations": 20000}))
        leg = shape_leg(field, vehicle, start, goal, solver, seed=1)
        print(f"{solver:<22}{r.cost:>16.3f}{leg.cost:>14.1f}{leg.evaluations:>13}")
    print(f"straight leg time: {straight:.1f} s")


if __name__ == "__main__":
    main()
