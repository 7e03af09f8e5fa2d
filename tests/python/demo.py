"""QuadBlast demo (run by `cargo xtask demo`): the default scenario in fmpy.

Simulates the FMU's default experiment (FMI 2.0 Co-Simulation, 0 to 90 ms,
communication step 0.1 ms): a 10 kg TNT charge detonates at the origin at t = 0; a
2 kg quadrotor hovers 5 m away at (0, 2.5, -4.33) m (North-East-Down, so 4.33 m
above the charge and 2.5 m to the east). Prints a short table, writes every output
to <out>/default.csv and a four-panel figure to <out>/default.png.
"""

import argparse
import math
import os
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import fmpy  # noqa: E402

TRIPLES = ["blast_force", "blast_moment", "drag_force", "drag_moment", "blast_impulse", "wind"]
OUTPUTS = (
    ["x", "y", "z", "vx", "vy", "vz", "roll", "pitch", "yaw", "p", "q", "r", "qw", "qx", "qy", "qz"]
    + [f"{t}_{a}" for t in TRIPLES for a in "xyz"]
    + ["peak_blast_force", "peak_blast_moment", "overpressure"]
)


def magnitude(result, prefix):
    return np.sqrt(sum(result[f"{prefix}_{a}"] ** 2 for a in "xyz"))


def write_csv(path, result, units):
    names = result.dtype.names
    header = ",".join(f"{n} [{units.get(n) or '1'}]" if n != "time" else "time [s]" for n in names)
    np.savetxt(path, np.column_stack([result[n] for n in names]), delimiter=",", header=header, comments="", fmt="%.17g")


def table(result, arrival_time):
    end = result[-1]
    def deg(v):
        return math.degrees(v)

    def clean(v, digits):
        # Round-off around an exact 0 (the x axis and pitch/yaw vanish by symmetry).
        return 0.0 if abs(v) < 0.5 * 10.0 ** -digits else v

    rows = [
        ("position x, y, z", ", ".join(f"{clean(end[n], 6):.6f}" for n in ("x", "y", "z")), "m"),
        ("velocity vx, vy, vz", ", ".join(f"{clean(end[n], 6):.6f}" for n in ("vx", "vy", "vz")), "m/s"),
        ("roll, pitch, yaw", ", ".join(f"{clean(deg(end[n]), 4):.4f}" for n in ("roll", "pitch", "yaw")), "deg"),
        ("body rates p, q, r", ", ".join(f"{clean(deg(end[n]), 4):.4f}" for n in ("p", "q", "r")), "deg/s"),
        ("peak blast force", f"{end['peak_blast_force']:.2f}", "N"),
        ("peak blast moment", f"{end['peak_blast_moment']:.3f}", "N m"),
        ("blast arrival time at G", f"{arrival_time * 1e3:.4f}", "ms"),
    ]
    width = max(len(r[0]) for r in rows)
    print(f"\nQuadBlast default scenario, state at t = {result['time'][-1] * 1e3:.1f} ms")
    print("-" * (width + 48))
    for label, value, unit in rows:
        print(f"{label:<{width}}  {value:>36}  {unit}")
    print("-" * (width + 48))


def figure(path, r, fine, arrival_time):
    """Four panels over the 90 ms; the insets zoom on the load pulse with `fine`, the
    same experiment sampled every 2 us up to 8 ms."""
    t = r["time"] * 1e3  # ms
    tf = fine["time"] * 1e3
    ta = arrival_time * 1e3
    fig, axes = plt.subplots(2, 2, figsize=(13, 8.5), sharex=True, constrained_layout=True)
    fig.suptitle(
        "QuadBlast: 10 kg TNT detonated at the origin at t = 0, quadrotor hovering 5 m away\n"
        "at (0, 2.5, -4.33) m (North-East-Down: 4.33 m above the charge); FMU run in fmpy",
        fontsize=12,
    )

    def arrival(ax, label=False):
        ax.axvline(ta, color="0.35", ls="--", lw=1)
        if label:
            ax.annotate(
                f"dashed: blast front reaches the centre G\n(arrival_time = {ta:.2f} ms; the sphere\nnearest the charge is hit ~0.2 ms earlier)",
                xy=(ta, 0.97), xycoords=("data", "axes fraction"), xytext=(8, 0), textcoords="offset points",
                ha="left", va="top", fontsize=8, color="0.25",
            )

    def zoom(ax, bounds, title):
        inset = ax.inset_axes(bounds)
        inset.axvline(ta, color="0.35", ls="--", lw=1)
        inset.set_title(title, fontsize=8)
        inset.set_xlabel("time [ms]", fontsize=7)
        inset.tick_params(labelsize=7)
        inset.grid(True, alpha=0.3)
        inset.set_xlim(ta - 0.3, ta + 2.0)
        return inset

    window = (tf >= ta - 0.3) & (tf <= ta + 2.0)

    ax = axes[0, 0]
    x0 = r[0]
    for n, label in [("x", "north (x)"), ("y", "east (y)"), ("z", "down (z)")]:
        ax.plot(t, (r[n] - x0[n]) * 100, label=label)
    ax.set_title("Displacement from the hover point")
    ax.set_ylabel("displacement [cm]")
    ax.legend(loc="lower left", fontsize=9)
    arrival(ax, label=True)

    ax = axes[0, 1]
    for n in ["roll", "pitch", "yaw"]:
        ax.plot(t, np.degrees(r[n]), label=n)
    ax.set_title("Attitude (3-2-1 Euler angles)")
    ax.set_ylabel("angle [deg]")
    ax.legend(loc="upper left", fontsize=9)
    arrival(ax)

    ax = axes[1, 0]
    for n, label in [("p", "p (roll rate)"), ("q", "q (pitch rate)"), ("r", "r (yaw rate)")]:
        ax.plot(t, np.degrees(r[n]), label=label)
    ax.set_title("Body angular rates")
    ax.set_ylabel("rate [deg/s]")
    ax.set_xlabel("time after detonation [ms]")
    ax.legend(loc="upper right", fontsize=9)
    arrival(ax)
    inset = zoom(ax, [0.35, 0.35, 0.6, 0.4], "roll rate p during the pulse, sampled every 2 us")
    inset.plot(tf[window], np.degrees(fine["p"][window]), color="tab:blue")
    inset.set_ylabel("[deg/s]", fontsize=7)

    ax = axes[1, 1]
    force = magnitude(r, "blast_force")
    moment = magnitude(r, "blast_moment")
    ax.plot(t, force, color="tab:red", label="|blast force|, all five spheres [N]")
    ax.plot(t, moment, color="tab:purple", lw=1, ls=":", label="|blast moment| about G [N m]")
    ax.set_title("Diffractive blast load on the vehicle")
    ax.set_ylabel("force [N] / moment [N m]")
    ax.set_xlabel("time after detonation [ms]")
    ax.legend(loc="upper right", fontsize=9)
    ax.text(
        0.98, 0.82,
        f"running peaks (exact, between samples):\n"
        f"{r['peak_blast_force'][-1]:.1f} N, {r['peak_blast_moment'][-1]:.1f} N m",
        transform=ax.transAxes, ha="right", va="top", fontsize=9,
    )
    arrival(ax)
    inset = zoom(ax, [0.35, 0.12, 0.6, 0.45], "the pulse, sampled every 2 us")
    inset.plot(tf[window], magnitude(fine, "blast_force")[window], color="tab:red", label="force [N]")
    inset.plot(tf[window], magnitude(fine, "blast_moment")[window], color="tab:purple", ls=":", label="moment [N m]")
    inset.legend(fontsize=7, loc="upper right")

    for a in axes.flat:
        a.grid(True, alpha=0.3)
        a.set_xlim(t[0], t[-1])
    fig.savefig(path, dpi=120)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--fmu", default=os.environ.get("QUADBLAST_FMU", "target/fmu/QuadBlast.fmu"))
    ap.add_argument("--out", default="target/demo")
    args = ap.parse_args()
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)

    md = fmpy.read_model_description(args.fmu)
    units = {v.name: v.unit or (v.declaredType.unit if v.declaredType is not None else None) for v in md.modelVariables}
    result = fmpy.simulate_fmu(
        args.fmu, fmi_type="CoSimulation", output_interval=1e-4, output=OUTPUTS + ["wind_x", "wind_y", "wind_z", "arrival_time"]
    )
    arrival_time = float(result["arrival_time"][-1])
    fine = fmpy.simulate_fmu(
        args.fmu, fmi_type="CoSimulation", output_interval=2e-6, stop_time=0.008,
        output=["p", "blast_force_x", "blast_force_y", "blast_force_z", "blast_moment_x", "blast_moment_y", "blast_moment_z"],
    )

    table(result, arrival_time)
    csv = out / "default.csv"
    png = out / "default.png"
    write_csv(csv, result, units)
    figure(png, result, fine, arrival_time)
    print(f"\nwrote {csv} ({len(result)} rows) and {png}")


if __name__ == "__main__":
    main()
