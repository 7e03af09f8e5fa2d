"""Your own rigid body, the blast's loads from QuadBlastLoads.fmu (run by
`cargo xtask example loads`).

A host with its own 6-DOF model wants only the blast's loads. This script is such a
host: a rigid body written here with numpy (Newton for the centre of mass, Euler's
equations for the rates, the attitude quaternion), stepped by RK4 with the loads held
over each communication step, and QuadBlastLoads stepped by fmpy's FMU2Slave:

    for each step [t, t + h]:
        set the body's state at t as the FMU's inputs (pose, velocity, body rates)
        fmi2DoStep(t, h)
        read the loads, advance the body over [t, t + h] with them held

It flies the default scenario (10 kg TNT, the vehicle hovering 5 m away, QuadBlast's
vehicle and hover thrust read from QuadBlast.fmu) to 90 ms at several host steps h, once
with the step means the FMU returns (`mean_*`: each step's exact impulse) and once with
the instantaneous loads at the end of the step (what a host that samples would get). The
terminal velocity and roll rate are compared with QuadBlast.fmu's own run of the same
scenario.

Writes to --out: loads.json (the terminal states and their errors) and loads.png.
"""

import argparse
import json
import math
import os
import time

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from fmpy import extract, read_model_description, simulate_fmu  # noqa: E402
from fmpy.fmi2 import FMU2Slave  # noqa: E402

STOP = 0.09
STEPS = (1e-3, 5e-4, 2e-4, 1e-4, 5e-5, 2e-5, 1e-5)
POSE = ["x", "y", "z", "vx", "vy", "vz", "qw", "qx", "qy", "qz", "p", "q", "r"]
COMPARED = ("vy", "vz", "p")
LABELS = {"vy": "terminal $v_y$ (m/s)", "vz": "terminal $v_z$ (m/s)", "p": "terminal roll rate $p$ (rad/s)"}
#: Force in inertial axes and moment in body axes, blast and drag: (force names, moment names).
LOADS = {
    "mean": ([f"mean_{k}_force_{a}" for k in ("blast", "drag") for a in "xyz"],
             [f"mean_{k}_moment_{a}" for k in ("blast", "drag") for a in "xyz"]),
    "naive": ([f"{k}_force_{a}" for k in ("blast", "drag") for a in "xyz"],
              [f"{k}_moment_{a}" for k in ("blast", "drag") for a in "xyz"]),
}


def quat_mul(a, b):
    w1, v1 = a[0], a[1:]
    w2, v2 = b[0], b[1:]
    return np.concatenate(([w1 * w2 - v1 @ v2], w1 * v2 + w2 * v1 + np.cross(v1, v2)))


def rotation(q):
    """Body-to-inertial rotation matrix of the unit quaternion q (Hamilton, scalar first)."""
    w, x, y, z = q
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ])


class Vehicle:
    """The host's rigid body: NED inertial frame, gravity down, collective thrust along
    body -z, principal inertia. State vector: position, velocity, quaternion, body rates."""

    def __init__(self, mass, inertia, gravity, thrust):
        self.mass, self.inertia, self.gravity, self.thrust = mass, np.asarray(inertia), gravity, thrust

    def rates(self, s, force, moment):
        v, q, w = s[3:6], s[6:10], s[10:13]
        accel = (force + rotation(q) @ np.array([0.0, 0.0, -self.thrust])) / self.mass + np.array([0.0, 0.0, self.gravity])
        qdot = 0.5 * quat_mul(q, np.concatenate(([0.0], w)))
        wdot = (moment - np.cross(w, self.inertia * w)) / self.inertia
        return np.concatenate((v, accel, qdot, wdot))

    def advance(self, s, h, force, moment):
        k1 = self.rates(s, force, moment)
        k2 = self.rates(s + 0.5 * h * k1, force, moment)
        k3 = self.rates(s + 0.5 * h * k2, force, moment)
        k4 = self.rates(s + h * k3, force, moment)
        s = s + h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)
        s[6:10] /= np.linalg.norm(s[6:10])
        return s


def slave(path, name):
    md = read_model_description(path)
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(path), modelIdentifier=md.coSimulation.modelIdentifier,
                    instanceName=name)
    fmu.instantiate()
    return fmu, {v.name: v.valueReference for v in md.modelVariables}


def vehicle_from(quadblast):
    """QuadBlast's default vehicle and start state, as its FMU gives them in initialization."""
    fmu, vr = slave(quadblast, "vehicle")
    fmu.setupExperiment(startTime=0.0, stopTime=STOP)
    fmu.enterInitializationMode()
    names = ["mass", "inertia_xx", "inertia_yy", "inertia_zz", "gravity"] + [f"thrust_{i}" for i in range(1, 5)] + POSE
    v = dict(zip(names, fmu.getReal([vr[n] for n in names])))
    fmu.freeInstance()
    body = Vehicle(v["mass"], [v["inertia_xx"], v["inertia_yy"], v["inertia_zz"]], v["gravity"],
                   sum(v[f"thrust_{i}"] for i in range(1, 5)))
    return body, np.array([v[n] for n in POSE])


def fly(loads_fmu, body, start, h, kind):
    """The body from `start` to 90 ms at host step h, loads of `kind`; its terminal state."""
    fmu, vr = slave(loads_fmu, f"{kind} {h:g}")
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    pose = [vr[n] for n in POSE]
    forces, moments = ([vr[n] for n in names] for names in LOADS[kind])
    s = start.copy()
    for k in range(int(round(STOP / h))):
        fmu.setReal(pose, list(s))
        fmu.doStep(currentCommunicationPoint=k * h, communicationStepSize=h)
        f = np.array(fmu.getReal(forces))
        m = np.array(fmu.getReal(moments))
        s = body.advance(s, h, f[:3] + f[3:], m[:3] + m[3:])
    fmu.terminate()
    fmu.freeInstance()
    return dict(zip(POSE, s.tolist()))


def figure(rows, quadblast, path):
    fig, axes = plt.subplots(2, 3, figsize=(13, 7.5), sharex=True)
    style = {"mean": dict(color="C0", marker="o", label="step means (mean_*)"),
             "naive": dict(color="C3", marker="s", label="instantaneous loads, sampled")}
    for j, name in enumerate(COMPARED):
        top, bottom = axes[0, j], axes[1, j]
        for kind in ("mean", "naive"):
            hs = [r["h"] for r in rows if r["kind"] == kind]
            top.plot(hs, [r[name] for r in rows if r["kind"] == kind], **style[kind])
            bottom.plot(hs, [r["error"][name] for r in rows if r["kind"] == kind], **style[kind])
        top.axhline(quadblast[name], color="k", ls="--", lw=1, label="QuadBlast.fmu")
        top.set_ylabel(LABELS[name])
        h = np.array(STEPS)
        first = rows[0]["error"][name] * h / STEPS[0]
        bottom.plot(h, first, color="0.6", ls=":", label="first order")
        bottom.axhline(0.05, color="0.3", ls="-.", lw=1, label="5 %")
        bottom.set_yscale("log")
        bottom.set_ylabel(f"relative error of {name} at 90 ms")
        bottom.set_xlabel("host communication step h (s)")
        bottom.set_xscale("log")
        top.grid(True, which="both", alpha=0.3)
        bottom.grid(True, which="both", alpha=0.3)
    handles, labels = axes[0, 0].get_legend_handles_labels()
    more, more_labels = axes[1, 0].get_legend_handles_labels()
    fig.legend(handles + more[2:], labels + more_labels[2:], loc="upper center", ncol=5, fontsize=9,
               bbox_to_anchor=(0.5, 0.955), frameon=False)
    fig.suptitle("A host's own rigid body with QuadBlastLoads.fmu: 10 kg TNT at 5 m, state at 90 ms against host step")
    fig.tight_layout(rect=(0, 0, 1, 0.93))
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fmu", required=True, help="QuadBlast.fmu (the vehicle and the reference run)")
    ap.add_argument("--loads-fmu", required=True, help="QuadBlastLoads.fmu")
    ap.add_argument("--out", required=True)
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)

    body, start = vehicle_from(args.fmu)
    result = simulate_fmu(args.fmu, stop_time=STOP, output_interval=1e-4, output=list(COMPARED))
    quadblast = {n: float(result[n][-1]) for n in COMPARED}

    rows = []
    t0 = time.perf_counter()
    for kind in ("mean", "naive"):
        for h in STEPS:
            state = fly(args.loads_fmu, body, start, h, kind)
            error = {n: abs(state[n] - quadblast[n]) / abs(quadblast[n]) for n in COMPARED}
            rows.append({"kind": kind, "h": h, **{n: state[n] for n in COMPARED}, "error": error})
    seconds = time.perf_counter() - t0

    print(f"QuadBlast.fmu at 90 ms: vy {quadblast['vy']:.6f} m/s, vz {quadblast['vz']:.6f} m/s, p {quadblast['p']:.6f} rad/s")
    print(f"{'h (s)':>8}  {'loads':<6} {'vy':>10} {'vz':>10} {'p':>10}   relative errors")
    for r in rows:
        e = r["error"]
        print(f"{r['h']:>8g}  {r['kind']:<6} {r['vy']:>10.5f} {r['vz']:>10.5f} {r['p']:>10.5f}   "
              f"{e['vy']:.2e} {e['vz']:.2e} {e['p']:.2e}")
    orders = {}
    for n in COMPARED:
        mean = [r["error"][n] for r in rows if r["kind"] == "mean"]
        orders[n] = math.log(mean[0] / mean[-1]) / math.log(STEPS[0] / STEPS[-1])
    print("observed order of the step means from 1e-3 to 1e-5 s: " + ", ".join(f"{n} {orders[n]:.2f}" for n in COMPARED))
    print(f"{len(rows)} co-simulations in {seconds:.1f} s")

    with open(os.path.join(args.out, "loads.json"), "w") as f:
        json.dump({"stop_time": STOP, "quadblast": quadblast, "runs": rows, "observed_order": orders,
                   "seconds": seconds}, f, indent=1)
    figure(rows, quadblast, os.path.join(args.out, "loads.png"))
    print(f"wrote {os.path.join(args.out, 'loads.json')} and loads.png")


if __name__ == "__main__":
    main()
