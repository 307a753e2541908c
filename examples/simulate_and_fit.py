#!/usr/bin/env python3
"""Simulate, fit and plot with the shipfit Python package (docs/python.md).

Run from the repository root after building:
    PYTHONPATH=build/python /usr/bin/python3 examples/simulate_and_fit.py [--plot out.png]

1. Simulate the shipped Mariner's 35 deg turning circle and print its characteristics.
2. Make a synthetic "measured" trial: a 20/20 zigzag of a Mariner whose Nr is 15 % larger, with
   a little measurement noise, as numpy arrays (what a notebook user has after reading a log).
3. Fit Nr and Nv of the published Mariner to that trial (printing the solver's progress) and
   compare with the truth; result.report is the FIT.json dict of `shipfit fit --report`.
4. How sensitive the turn is to the fitted coefficients (the SENS.json dict).
5. A Python autopilot (a PD heading controller) as the rudder programme: the slow path.
6. Plot the trial, the published and the fitted model, and the autopilot (when matplotlib is
   installed).
"""
import argparse
import pathlib

import numpy as np

import shipfit

ROOT = pathlib.Path(__file__).resolve().parents[1]
MARINER = str(ROOT / "coefficients" / "mariner.xml")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--plot", help="write the figure to this file instead of showing it")
    args = parser.parse_args()

    # 1. A turning circle.
    db = shipfit.Database.load(MARINER)
    turn = shipfit.simulate(db, manoeuvre="turn:35")
    c = turn.characteristics
    print(f"{c['ship']} turn:35  advance {c['advance_m']:.1f} m, tactical diameter {c['tactical_diameter_m']:.1f} m")

    # 2. A synthetic trial from a perturbed ship.
    truth = db.copy()
    nr = truth.ships[0].sets[0]["Nr"]
    nr.value *= 1.15
    zz = shipfit.simulate(truth, manoeuvre="zigzag:20/20", duration=400.0)
    rng = np.random.default_rng(1)
    trial = shipfit.Trial.from_arrays(
        t=zz.t, x=zz.x + rng.normal(0, 0.5, len(zz)), y=zz.y + rng.normal(0, 0.5, len(zz)),
        psi=zz.psi + rng.normal(0, 0.05, len(zz)), r=zz.r, delta=zz.delta, name="zigzag-20-20",
    )

    # 3. The fit.
    def progress(iteration, cost):  # called with the GIL held after every solver iteration
        print(f"  iteration {iteration}: cost {cost:.6g}")

    result = shipfit.fit(db, [trial], free=["Nr", "Nv"], sigma={"x": 0.5, "y": 0.5, "psi": 0.05},
                         progress=progress)
    print(result.summary)
    print(f"FIT.json: {result.report['iterations']:.0f} iterations, final cost {result.report['final_cost']:.6g}")
    for coefficient in result.coefficients:
        true_value = truth.ships[0].sets[0][coefficient["name"]].value
        print(f"{coefficient['name']}: start {coefficient['start']:.6g}, fitted {coefficient['value']:.6g} "
              f"+- {coefficient['std_error'] or float('nan'):.2g}, truth {true_value:.6g}")
    # result.save("mariner-tuned.xml") would write the tuned database (provenance "fitted").

    # 4. Elasticities of the turn's tactical diameter to the fitted coefficients.
    sens = shipfit.sensitivity(result.database, manoeuvre="turn:35", coefficients=["Nr", "Nv"],
                               metrics=["tactical_diameter_m"])
    for e in sens["elasticities"]:
        print(f"d ln {e['metric']} / d ln {e['coefficient']} = {e['elasticity']:.3f}")

    # 5. An autopilot in Python: delta_c(t, state) in degrees; state in the run file's units.
    def autopilot(t, state):
        heading = 0.0 if t < 100.0 else 30.0  # a 30 deg course change at t = 100 s
        return -3.0 * (state["psi"] - heading) - 20.0 * state["r"]

    course = shipfit.simulate(result.database, manoeuvre=autopilot, duration=600.0)
    print(f"autopilot: heading {course.psi[-1]:.2f} deg at t = {course.t[-1]:.0f} s, "
          f"largest rudder {np.max(np.abs(course.delta)):.1f} deg")

    # 6. The plot.
    try:
        import matplotlib
        if args.plot:
            matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib is not installed: no plot (apt-get install python3-matplotlib)")
        return
    published = shipfit.simulate(db, manoeuvre="zigzag:20/20", duration=400.0)
    fitted = shipfit.simulate(result.database, manoeuvre="zigzag:20/20", duration=400.0)
    fig, (ax1, ax2, ax3) = plt.subplots(1, 3, figsize=(15, 4))
    ax1.plot(trial.t, trial.psi, ".", ms=2, label="trial")
    ax1.plot(published.t, published.psi, label="published")
    ax1.plot(fitted.t, fitted.psi, "--", label="fitted")
    ax1.plot(zz.t, zz.delta, ":", label="rudder [deg]")
    ax1.set_xlabel("t [s]")
    ax1.set_ylabel("heading [deg]")
    ax1.legend()
    ax2.plot(turn.y, turn.x)
    ax2.set_aspect("equal")
    ax2.set_xlabel("y east [m]")
    ax2.set_ylabel("x north [m]")
    ax2.set_title("turn:35")
    ax3.plot(course.t, course.psi, label="heading [deg]")
    ax3.plot(course.t, course["delta_c_deg"], ":", label="autopilot command [deg]")
    ax3.set_xlabel("t [s]")
    ax3.set_title("Python autopilot")
    ax3.legend()
    fig.tight_layout()
    if args.plot:
        fig.savefig(args.plot, dpi=120)
        print(f"wrote {args.plot}")
    else:
        plt.show()


if __name__ == "__main__":
    main()
