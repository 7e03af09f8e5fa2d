"""Closed-loop Monte Carlo: how likely is the quadrotor to recover from the blast?

usage: python examples/survival.py [--fmu PATH] [--out DIR] [--draws N] [--workers N]
                                   [--scheduler ADDRESS] [--no-resume]

The sweep is examples/survival.json (docs/sweeps.md): stand-off d0 = 1.5 to 4.5 m x three
of the paper's directions (SPEC 8.3 cases 1 to 3: theta_B/phi_B = 90/150 and 60/120 above
the charge, 30/90 level with it; below the charge, cases 4 to 6, all 16 trial flights at
1.5 to 3 m with 10 and 20 kg recovered: the blast pushes the vehicle down, which thrust
can brake), each with
``draws`` charge masses drawn from a
lognormal around 10 kg TNT (common random numbers: draw j is the same mass at every grid
point). Each case is a 5 s flight: the 500 Hz cascaded controller of examples/control.py
(its Controller class and nominal gains, yaw_moment_coefficient = 0.02 m) holds hover at
the start point, the charge detonates at t = 1 s, and the controller has to bring the
vehicle back. The cases run in closed loop through quadblast_sweep on a local Dask
cluster (one worker process per core), the controller in Python on the workers.

"Recovered": from some time t_r on, every 2 ms control sample up to the end of the flight
(t = 5 s) is within POS_BOUND = 0.1 m of the hover point and within ATT_BOUND = 2 deg of
level attitude (control.py's bounds and attitude_error_deg), and t_r <= 5 s - HOLD_S
(HOLD_S = 0.2 s, so that a vehicle merely passing through the bounds at the end does not
count). t_r - 1 s is the recovery time. A case the FMU cannot run (an error row) counts as
not recovered (and is reported).

Writes to --out (default target/example/survival): survival.parquet / .csv / .json (the
sweep's table and description, one row per flight with the controller's columns
recovered, recovery_time_s, max_position_error_m, max_attitude_error_deg), survival.png
(probability of recovery against d0, one line per direction, Wilson 95 % bands) and
survival_summary.json (the figures printed).
"""

import argparse
import json
import math
import os
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

import cloudpickle  # noqa: E402

import control  # noqa: E402  (examples/control.py: the controller)
from control import ATT_BOUND, GAINS, POS_BOUND, RATE_HZ, Controller, attitude_error_deg  # noqa: E402

# The Dask workers need not import examples/: control.py's code goes to them by value with
# the controller (this script, as __main__ or loaded by quadblast-sweep --controller, too).
cloudpickle.register_pickle_by_value(control)

HOLD_S = 0.2
#: a flight not recovered whose attitude is still this far from level at 5 s is counted as
#: "tilted at the end" (the attitude loop did not settle), apart from the ones that are
#: level but not back at the hover point in time
TUMBLING_DEG = 10.0
VEHICLE = ["mass", "inertia_xx", "inertia_yy", "inertia_zz", "max_thrust", "gravity", "body_radius", "arm_length",
           "yaw_moment_coefficient"]
DIRECTION_NAMES = {(90.0, 150.0): "case 1: θ_B 90°, φ_B 150° (above)", (60.0, 120.0): "case 2: θ_B 60°, φ_B 120°",
                   (30.0, 90.0): "case 3: θ_B 30°, φ_B 90° (level)", (0.0, 60.0): "case 4: θ_B 0°, φ_B 60°",
                   (-30.0, 30.0): "case 5: θ_B -30°, φ_B 30°", (-60.0, 0.0): "case 6: θ_B -60°, φ_B 0° (below)"}


class _Flight:
    """One flight's controller: control.py's Controller plus the recovery bookkeeping."""

    def __init__(self, controller, hover, t_det):
        self.c = controller
        self.hover = np.asarray(hover, dtype=float)
        self.t_det = t_det
        self.last_bad = None  # time of the last sample outside the bounds (after detonation)
        self.max_pos = 0.0
        self.max_att = 0.0

    def _observe(self, t, o):
        if t < self.t_det:
            return
        perr = math.sqrt((o["x"] - self.hover[0]) ** 2 + (o["y"] - self.hover[1]) ** 2 + (o["z"] - self.hover[2]) ** 2)
        aerr = attitude_error_deg(o["qw"])
        self.max_pos = max(self.max_pos, perr)
        self.max_att = max(self.max_att, aerr)
        if perr > POS_BOUND or aerr > ATT_BOUND:
            self.last_bad = t

    def __call__(self, t, o):
        self._observe(t, o)
        thrust = self.c(np.array([o["x"], o["y"], o["z"]]), np.array([o["vx"], o["vy"], o["vz"]]),
                        np.array([o["qw"], o["qx"], o["qy"], o["qz"]]), np.array([o["p"], o["q"], o["r"]]))
        return {"thrust_1": thrust[0], "thrust_2": thrust[1], "thrust_3": thrust[2], "thrust_4": thrust[3]}

    def finish(self, t, o):
        self._observe(t, o)
        bad_at_end = self.last_bad is not None and self.last_bad >= t
        # back within from the first sample after the last violation: one control period later
        t_r = self.t_det if self.last_bad is None else self.last_bad + 1.0 / RATE_HZ
        recovered = (not bad_at_end) and t_r <= t - HOLD_S + 1e-9
        return {"recovered": 1.0 if recovered else 0.0,
                "recovery_time_s": (t_r - self.t_det) if recovered else math.nan,
                "max_position_error_m": self.max_pos, "max_attitude_error_deg": self.max_att}


class RecoveryController:
    """Controller factory (quadblast_sweep.run protocol): control.py's Controller with the
    given gains, hovering at the case's start point, plus the recovery figures."""

    columns = ["recovered", "recovery_time_s", "max_position_error_m", "max_attitude_error_deg"]

    def __init__(self, gains="nominal"):
        self.gains = gains

    def __call__(self, case, start):
        vehicle = {k: start[k] for k in VEHICLE}
        hover = (start["initial_x"], start["initial_y"], start["initial_z"])
        return _Flight(Controller(vehicle, hover, **GAINS[self.gains]), hover, start["detonation_time"])


#: ``quadblast-sweep examples/survival.json --controller examples/survival.py:controller --rate 500``
controller = RecoveryController()


def wilson(k, n, z=1.959963984540054):
    """Wilson score interval of a binomial proportion k / n (95 % by default)."""
    if n == 0:
        return math.nan, math.nan
    p = k / n
    den = 1.0 + z * z / n
    centre = (p + z * z / (2 * n)) / den
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / den
    return max(0.0, centre - half), min(1.0, centre + half)


def summarise(table, draws):
    cols = {n: table.column(n).to_pylist() for n in table.column_names}
    groups = {}
    for i in range(table.num_rows):
        key = (cols["theta_B"][i], cols["phi_B"][i])
        d0 = cols["d0"][i]
        g = groups.setdefault(key, {}).setdefault(d0, {"n": 0, "k": 0, "errors": 0, "times": [], "masses_failed": [],
                                                       "tumbling": 0})
        g["n"] += 1
        if cols["status"][i] != "ok":
            g["errors"] += 1
        elif cols["recovered"][i] == 1.0:
            g["k"] += 1
            g["times"].append(cols["recovery_time_s"][i])
        else:
            g["masses_failed"].append(cols["charge_mass"][i])
            # not recovered and still far from level at 5 s: the attitude loop did not settle
            if attitude_error_deg(cols["qw"][i]) > TUMBLING_DEG:
                g["tumbling"] += 1
    out = []
    for (theta, phi), by_d0 in groups.items():
        rows = []
        for d0 in sorted(by_d0):
            g = by_d0[d0]
            lo, hi = wilson(g["k"], g["n"])
            t = np.array(g["times"])
            rows.append({"d0_m": d0, "flights": g["n"], "recovered": g["k"], "errors": g["errors"],
                         "probability": g["k"] / g["n"], "wilson95": [lo, hi],
                         "recovery_time_median_s": float(np.median(t)) if t.size else None,
                         "recovery_time_quartiles_s": [float(np.percentile(t, 25)), float(np.percentile(t, 75))]
                         if t.size else None,
                         "lightest_charge_not_recovered_kg": min(g["masses_failed"]) if g["masses_failed"] else None,
                         "not_recovered_tilted_over_10deg_at_end": g["tumbling"]})
        out.append({"theta_B": theta, "phi_B": phi, "label": DIRECTION_NAMES.get((theta, phi), f"θ_B {theta:g}°, φ_B {phi:g}°"),
                    "by_d0": rows})
    return out


def plot(summary, doc, path, draws, wall):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(13, 6.0), gridspec_kw={"width_ratios": [3, 2]})
    markers = ["o", "s", "^", "D", "v", "P"]
    for i, d in enumerate(summary):
        d0 = np.array([r["d0_m"] for r in d["by_d0"]])
        p = np.array([r["probability"] for r in d["by_d0"]])
        lo = np.array([r["wilson95"][0] for r in d["by_d0"]])
        hi = np.array([r["wilson95"][1] for r in d["by_d0"]])
        color = f"C{i}"
        ax.fill_between(d0, lo, hi, color=color, alpha=0.12, lw=0)
        ax.plot(d0, lo, color=color, lw=0.6, alpha=0.6)
        ax.plot(d0, hi, color=color, lw=0.6, alpha=0.6)
        ax.plot(d0, p, marker=markers[i % len(markers)], color=color, lw=1.8, label=d["label"])
        med = np.array([r["recovery_time_median_s"] if r["recovery_time_median_s"] is not None else np.nan
                        for r in d["by_d0"]])
        q = [r["recovery_time_quartiles_s"] or [np.nan, np.nan] for r in d["by_d0"]]
        q1, q3 = np.array([a for a, _ in q]), np.array([b for _, b in q])
        ax2.errorbar(d0 + (i - 1) * 0.04, med, yerr=[med - q1, q3 - med], marker=markers[i % len(markers)],
                     color=color, lw=1.5, capsize=3, label=d["label"])
    ax.set_ylim(-0.03, 1.03)
    ax.set_xlabel("stand-off d0 [m]")
    ax.set_ylabel("probability of recovery")
    t_end = doc["stop_time"]
    ax.set_title(f"P(back within {POS_BOUND:g} m and {ATT_BOUND:g}° by t = {t_end - HOLD_S:g} s and staying there to "
                 f"{t_end:g} s)\n"
                 f"{draws} charge masses per point; bands: Wilson 95 % intervals", fontsize=10)
    ax.grid(alpha=0.3)
    ax2.set_xlabel("stand-off d0 [m]")
    ax2.set_ylabel("recovery time after detonation [s]")
    ax2.set_title("recovered flights: median and quartiles of the recovery time", fontsize=10)
    t_det = doc["parameters"]["detonation_time"]
    ax2.axhline(t_end - HOLD_S - t_det, color="0.4", ls="--", lw=1)
    ax2.text(ax2.get_xlim()[0], t_end - HOLD_S - t_det, "  latest that counts", va="bottom", fontsize=8, color="0.3")
    ax2.set_ylim(0, 4.2)
    ax2.grid(alpha=0.3)
    cm = doc["parameters"]["charge_mass"]["lognormal"]
    fig.suptitle(f"QuadBlast FMU in closed loop (examples/control.py's 500 Hz controller, nominal gains), "
                 f"detonation at t = {t_det:g} s, {t_end:g} s flights; charge mass lognormal: median {cm['median']:g} kg TNT, "
                 f"σ_ln {cm['sigma']:g}", fontsize=10.5)
    handles, labels = ax.get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=len(labels), fontsize=9, frameon=False,
               title="direction of the vehicle from the charge (SPEC 8.3 cases)", title_fontsize=9,
               bbox_to_anchor=(0.5, 0.065))
    tilted = sum(r["not_recovered_tilted_over_10deg_at_end"] for d in summary for r in d["by_d0"])
    failed = sum(r["flights"] - r["recovered"] - r["errors"] for d in summary for r in d["by_d0"])
    errors = sum(r["errors"] for d in summary for r in d["by_d0"])
    flights = sum(r["flights"] for d in summary for r in d["by_d0"])
    fig.text(0.5, 0.008, f"{flights} flights ({wall:.0f} s wall on a local Dask cluster), {failed} not recovered"
             + (f", {errors} FMU errors" if errors else "") + f":\n{failed - tilted} level but not back at the hover "
             f"point by {t_end - HOLD_S:g} s (the climb after a close or heavy blast), {tilted} still more than "
             f"{TUMBLING_DEG:g}° from level at {t_end:g} s (still tilted to brake back from a long excursion)",
             ha="center", va="bottom", fontsize=8, color="0.25", linespacing=1.4)
    fig.tight_layout(rect=(0, 0.17, 1, 0.95))
    fig.savefig(path, dpi=90)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--fmu", default=os.environ.get("QUADBLAST_FMU", os.path.join(HERE, "..", "target", "fmu",
                                                                                  "QuadBlast.fmu")))
    ap.add_argument("--out", default=os.path.join(HERE, "..", "target", "example", "survival"))
    ap.add_argument("--sweep", default=os.path.join(HERE, "survival.json"), help="the sweep file")
    ap.add_argument("--draws", type=int, help="charge masses per grid point (default: the sweep file's draws)")
    ap.add_argument("--workers", type=int, help="local cluster: worker processes (default one per core)")
    ap.add_argument("--scheduler", help="a Dask scheduler's address instead of a local cluster")
    ap.add_argument("--no-resume", action="store_true")
    args = ap.parse_args()

    from quadblast_sweep.cluster import run_sweep

    with open(args.sweep) as f:
        doc = json.load(f)
    if args.draws:
        doc["draws"] = args.draws
    draws = doc["draws"]
    t0 = time.perf_counter()
    res = run_sweep(doc, args.fmu, args.out, scheduler=args.scheduler, workers=args.workers, csv=True,
                    controller=controller, rate_hz=RATE_HZ, resume=not args.no_resume)
    wall = time.perf_counter() - t0
    summary = summarise(res.table, draws)
    png = os.path.join(args.out, "survival.png")
    plot(summary, doc, png, draws, wall)
    n_ok = res.cases - res.errors
    per_case = res.wall_time_s * res.cores / max(1, len(res.computed)) if res.computed else math.nan
    doc_out = {
        "sweep": os.path.abspath(args.sweep), "draws": draws, "cases": res.cases, "errors": res.errors,
        "definition": {"position_bound_m": POS_BOUND, "attitude_bound_deg": ATT_BOUND, "hold_s": HOLD_S,
                       "flight_s": doc["stop_time"], "detonation_time_s": doc["parameters"]["detonation_time"]},
        "wall_time_s": wall, "sweep_wall_time_s": res.wall_time_s, "cores": res.cores,
        "core_seconds_per_flight": per_case, "directions": summary,
    }
    with open(os.path.join(args.out, "survival_summary.json"), "w") as f:
        json.dump(doc_out, f, indent=2)
    print(f"\n{res.cases} flights of {doc['stop_time']:g} s ({n_ok} run, {res.errors} errors) in {wall:.1f} s wall "
          f"({res.wall_time_s:.1f} s of sweep on {res.cores} cores, {per_case:.2f} core-s per flight)")
    print(f"P(recovered within {POS_BOUND:g} m and {ATT_BOUND:g} deg), Wilson 95 % interval, {draws} charge masses "
          "per point:")
    for d in summary:
        print(f"  {d['label']}")
        for r in d["by_d0"]:
            lo, hi = r["wilson95"]
            med = r["recovery_time_median_s"]
            print(f"    d0 = {r['d0_m']:5.2f} m: {r['recovered']:3d}/{r['flights']:<3d} = {r['probability']:.2f} "
                  f"[{lo:.2f}, {hi:.2f}]" + (f", median recovery {med:.2f} s" if med is not None else "")
                  + (f", {r['not_recovered_tilted_over_10deg_at_end']} still tilted at the end"
                     if r["not_recovered_tilted_over_10deg_at_end"] else "")
                  + (f", {r['errors']} errors" if r["errors"] else ""))
    print(f"wrote {png}, {os.path.join(args.out, 'survival_summary.json')} and the sweep's table in {args.out}")


if __name__ == "__main__":
    main()
