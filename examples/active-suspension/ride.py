"""Passive, active skyhook and semi-active skyhook on the same road, through the FMUs.

    python ride.py [--fmus DIR] [--out DIR] [--duration S]

--fmus defaults to the FMUs `cargo xtask fmu` writes (target/fmu/ of the workspace, or
$CARGO_TARGET_DIR/fmu/ when that is set); --out (created when missing) to the current folder.

HalfCar.fmu alone is the passive car. For the two controlled cars a small master couples
HalfCar.fmu with SuspensionController.fmu at the road's sample interval (1 ms): at each step
it reads the car's body and wheel velocities, passes them to the controller and feeds the
controller's strut forces back (the force is held over the step). It prints the ride table
and writes each run's time series as CSV.
"""

import argparse
import csv
import math
import os

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

GRAVITY = 9.81
VELOCITIES = ["front.bodyVelocity", "rear.bodyVelocity", "front.wheelVelocity",
              "rear.wheelVelocity"]
FORCES = ["front.actuatorForce", "rear.actuatorForce"]
RECORDED = ["body.bounce", "body.pitch", "body.bounceAcceleration", "front.suspensionTravel",
            "rear.suspensionTravel", "front.tireForce", "rear.tireForce"]
CASES = [("passive", None), ("active skyhook", False), ("semi-active skyhook", True)]


class Slave:
    """An FMU for co-simulation, its variables by name."""

    def __init__(self, path, name):
        md = read_model_description(path)
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.types = {v.name: v.type for v in md.modelVariables}
        self.start = {v.name: v.start for v in md.modelVariables}
        self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(path),
                             modelIdentifier=md.coSimulation.modelIdentifier,
                             instanceName=name)
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()

    def set(self, name, value):
        if self.types[name] == "Boolean":
            self.fmu.setBoolean([self.vr[name]], [value])
        elif self.types[name] in ("Integer", "Enumeration"):
            self.fmu.setInteger([self.vr[name]], [value])
        else:
            self.fmu.setReal([self.vr[name]], [value])

    def get(self, names):
        return self.fmu.getReal([self.vr[n] for n in names])

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


def wk_magnitude(f):
    """|W_k| of ISO 2631-1 (band limiting, acceleration-velocity transition, upward step)."""
    s = 2j * np.pi * f
    w = lambda hz: 2 * np.pi * hz
    high = 1 / (1 + np.sqrt(2) * w(0.4) / s + (w(0.4) / s) ** 2)
    low = 1 / (1 + np.sqrt(2) * s / w(100) + (s / w(100)) ** 2)
    transition = (1 + s / w(12.5)) / (1 + s / (0.63 * w(12.5)) + (s / w(12.5)) ** 2)
    step = (w(2.37) / w(3.35)) ** 2 * (1 + s / (0.91 * w(2.37)) + (s / w(2.37)) ** 2) / \
        (1 + s / (0.91 * w(3.35)) + (s / w(3.35)) ** 2)
    return np.abs(high * low * transition * step)


def weighted_rms(a, dt):
    """a_w: the RMS of the Wk-weighted acceleration, each DFT bin weighted exactly."""
    spectrum = np.fft.rfft(a - a.mean())
    f = np.fft.rfftfreq(len(a), dt)
    weights = np.zeros_like(f)
    weights[1:] = wk_magnitude(f[1:])
    power = np.abs(spectrum * weights) ** 2
    power[1:-1] *= 2  # the negative frequencies
    return np.sqrt(power.sum()) / len(a)


def run(fmus, semi_active, duration, dt):
    car = Slave(os.path.join(fmus, "HalfCar.fmu"), "car")
    params = {n: car.start[n] for n in ["body.mass", "body.frontDistance", "body.rearDistance",
                                        "front.unsprungMass", "rear.unsprungMass"]}
    controller = None
    if semi_active is not None:
        controller = Slave(os.path.join(fmus, "SuspensionController.fmu"), "controller")
        controller.set("control.law", 2)  # skyhook
        controller.set("control.semiActive", semi_active)
        controller.fmu.exitInitializationMode()
    car.fmu.exitInitializationMode()
    rows = []
    steps = int(round(duration / dt))
    for k in range(steps + 1):
        t = k * dt
        if controller is not None:
            for name, v in zip(VELOCITIES, car.get(VELOCITIES)):
                controller.set(name, v)
            for name, force in zip(FORCES, controller.get(FORCES)):
                car.set(name, force)
        rows.append([t] + car.get(RECORDED))
        if k < steps:
            car.fmu.doStep(t, dt)
            if controller is not None:
                controller.fmu.doStep(t, dt)
    car.close()
    if controller is not None:
        controller.close()
    return np.array(rows), {k: float(v) for k, v in params.items()}


def ride(data, p, dt):
    column = {name: data[:, i + 1] for i, name in enumerate(RECORDED)}
    wheelbase = p["body.frontDistance"] + p["body.rearDistance"]
    front_static = p["body.mass"] * GRAVITY * p["body.rearDistance"] / wheelbase + \
        p["front.unsprungMass"] * GRAVITY
    rear_static = p["body.mass"] * GRAVITY * p["body.frontDistance"] / wheelbase + \
        p["rear.unsprungMass"] * GRAVITY
    rms = lambda x: np.sqrt(np.mean(x ** 2))
    return {
        "a_w (m/s2)": weighted_rms(column["body.bounceAcceleration"], dt),
        "front travel RMS (mm)": 1e3 * rms(column["front.suspensionTravel"]),
        "rear travel RMS (mm)": 1e3 * rms(column["rear.suspensionTravel"]),
        "front tyre load RMS/static": rms(column["front.tireForce"]) / front_static,
        "rear tyre load RMS/static": rms(column["rear.tireForce"]) / rear_static,
    }


def default_fmus():
    """Where `cargo xtask fmu` writes the FMUs: `<target dir>/fmu` of this workspace."""
    root = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
    target = os.environ.get("CARGO_TARGET_DIR") or "target"
    return os.path.normpath(os.path.join(root, target, "fmu"))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--fmus", default=default_fmus(),
                        help="folder of HalfCar.fmu and SuspensionController.fmu")
    parser.add_argument("--out", default=".", help="folder for the CSV files (made if missing)")
    parser.add_argument("--duration", type=float, default=10.0, help="simulated time, s")
    args = parser.parse_args()
    missing = [name for name in ("HalfCar.fmu", "SuspensionController.fmu")
               if not os.path.isfile(os.path.join(args.fmus, name))]
    if missing:
        parser.error(f"no {' or '.join(missing)} in {args.fmus}: build the FMUs with "
                     f"`cargo xtask fmu`, or name their folder with --fmus")
    if not (math.isfinite(args.duration) and args.duration > 2.0):
        parser.error(f"--duration {args.duration:g}: must be a finite time above 2 s (the "
                     f"first 2 s, the start from rest, are left out of the ride table)")
    try:
        os.makedirs(args.out, exist_ok=True)
    except OSError as e:
        parser.error(f"--out {args.out}: cannot create the folder: {e.strerror}")
    dt = 1e-3
    table = {}
    for name, semi_active in CASES:
        data, p = run(args.fmus, semi_active, args.duration, dt)
        # The first two seconds are the start-up from rest: leave them out of the ride.
        table[name] = ride(data[int(2.0 / dt):], p, dt)
        path = os.path.join(args.out, name.replace(" ", "_") + ".csv")
        with open(path, "w", newline="") as f:
            writer = csv.writer(f)
            writer.writerow(["time"] + RECORDED)
            writer.writerows(data.tolist())
        print(f"wrote {path}")
    metrics = list(next(iter(table.values())))
    print(f"\n{'':30}" + "".join(f"{name:>22}" for name, _ in CASES))
    for metric in metrics:
        print(f"{metric:30}" + "".join(f"{table[name][metric]:22.4g}" for name, _ in CASES))


if __name__ == "__main__":
    main()
