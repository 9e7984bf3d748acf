"""HalfCar.fmu as a plant: its force inputs against the core's frequency response, and closed
loops with SuspensionController.fmu (by hand, and as ActiveHalfCar.ssp through fmpy's
master) against the core's own closed loop from `halfcar simulate`."""

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

FORCES = ["front.actuatorForce", "rear.actuatorForce", "body.verticalForce",
          "body.pitchMoment"]
VELOCITIES = ["front.bodyVelocity", "rear.bodyVelocity", "front.wheelVelocity",
              "rear.wheelVelocity"]
BODY = ["body.bounce", "body.pitch", "body.bounceAcceleration", "body.pitchAcceleration"]


class Slave:
    """One FMU2Slave with its value references by name."""

    def __init__(self, path, tmp, name, start=()):
        self.md = read_model_description(path)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.kind = {v.name: v.type for v in self.md.modelVariables}
        self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=extract(path, str(tmp / name)),
                             modelIdentifier=self.md.coSimulation.modelIdentifier,
                             instanceName=name)
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        for key, value in start:
            self.set(key, value)
        self.fmu.exitInitializationMode()

    def set(self, key, value):
        kind = self.kind[key]
        if kind == "Real":
            self.fmu.setReal([self.vr[key]], [float(value)])
        elif kind == "Boolean":
            self.fmu.setBoolean([self.vr[key]], [bool(value)])
        else:
            self.fmu.setInteger([self.vr[key]], [int(value)])

    def get(self, keys):
        return self.fmu.getReal([self.vr[k] for k in keys])

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


# A well-damped car on a flat external road: the start-up transient is gone in a few
# seconds, so a short run reaches the periodic steady state.
DAMPED = [("front.damping", 3000.0), ("rear.damping", 3000.0), ("road.source", 6)]


def fit(t, y, frequency):
    """Amplitude and phase (rad) of the sine at `frequency` in y(t), by least squares."""
    w = 2 * np.pi * frequency
    basis = np.column_stack([np.cos(w * t), np.sin(w * t), np.ones_like(t)])
    (a, b, _), *_ = np.linalg.lstsq(basis, y, rcond=None)
    return np.hypot(a, b), np.arctan2(-b, a)


@pytest.mark.parametrize("force", FORCES)
@pytest.mark.parametrize("frequency", [1.3, 8.0])
def test_a_sine_on_a_force_input_gives_the_core_frequency_response(fmu_path, reference, tmp_path,
                                                                   force, frequency):
    car = Slave(fmu_path, tmp_path, "car", DAMPED)
    dt, settle, length = 1e-3, 6.0, round(4 * frequency) / frequency
    w = 2 * np.pi * frequency
    n = int(round((settle + length) / dt))
    rows = []
    for k in range(n):
        t = k * dt
        # The value and its slope: the FMU joins the input linearly over the step.
        car.fmu.setReal([car.vr[force]], [np.sin(w * t)])
        car.fmu.setRealInputDerivatives([car.vr[force]], [1], [w * np.cos(w * t)])
        if t >= settle:
            rows.append([t] + car.get(BODY))
        car.fmu.doStep(t, dt)
    car.close()
    data = np.array(rows)
    expected = reference.response_to(force, frequency, settings=DAMPED[:2] +
                                     [("road.source", "external")])
    for column, signal in enumerate(BODY, start=1):
        magnitude, phase = expected[signal]
        got_magnitude, got_phase = fit(data[:, 0], data[:, column], frequency)
        assert abs(got_magnitude - magnitude) <= 3e-3 * magnitude, (signal, got_magnitude,
                                                                    magnitude)
        # A sine is sin = cos(· − π/2): the response's phase relative to the input's.
        error = np.angle(np.exp(1j * (got_phase + np.pi / 2 - phase)))
        assert abs(error) <= 3e-3, (signal, got_phase + np.pi / 2, phase)


def cosimulate(fmu_path, controller_path, tmp_path, dt, duration, control):
    """HalfCar.fmu and SuspensionController.fmu at step dt, by hand: read the velocities,
    pass them to the controller, feed its forces back, step both."""
    car = Slave(fmu_path, tmp_path, f"car{dt}")
    controller = Slave(controller_path, tmp_path, f"controller{dt}", control)
    rows = []
    for k in range(int(round(duration / dt)) + 1):
        t = k * dt
        for key, value in zip(VELOCITIES, car.get(VELOCITIES)):
            controller.set(key, value)
        for key, value in zip(["front.actuatorForce", "rear.actuatorForce"],
                              controller.get(["front.actuatorForce", "rear.actuatorForce"])):
            car.set(key, value)
        rows.append([t] + car.get(BODY))
        if k * dt < duration - dt / 2:
            car.fmu.doStep(t, dt)
            controller.fmu.doStep(t, dt)
    car.close()
    controller.close()
    return np.array(rows)


def test_semi_active_cosimulation_equals_halfcar_simulate(fmu_path, controller_fmu_path,
                                                           reference, tmp_path):
    if controller_fmu_path is None:
        pytest.skip("SuspensionController.fmu is not built")
    control = [("control.law", 2), ("control.semiActive", True)]
    got = cosimulate(fmu_path, controller_fmu_path, tmp_path, 1e-3, 2.0, control)
    expected = reference.simulate(dt=1e-3, duration=2.0,
                                  settings=[("control.law", "skyhook"),
                                            ("control.semiActive", "true")])
    for column, signal in enumerate(BODY, start=1):
        peak = np.max(np.abs(expected[signal]))
        assert np.max(np.abs(got[:, column] - expected[signal])) <= 1e-9 * peak, signal


def test_the_ssp_closed_loop_converges_to_the_continuous_one(ssp_path, reference):
    """ActiveHalfCar.ssp through fmpy's master follows the core's exact active skyhook loop
    within 1 % of each body signal's peak at a 1 ms step, and the error halves with the step
    (the master holds each force over a step and feeds it back one step late). No parameter
    is passed: the controller the SSP carries starts with the skyhook law."""
    from fmpy.ssp.simulation import simulate_ssp

    signals = ["body.bounce", "body.pitch", "body.bounceAcceleration"]
    expected = reference.simulate(dt=1e-3, duration=5.0, settings=[("control.law", "skyhook")])
    errors = {}
    for dt in [1e-3, 5e-4]:
        result = simulate_ssp(ssp_path, start_time=0.0, stop_time=5.0, step_size=dt)
        # fmpy's master records, in the row of time t, the outputs after the step from t.
        every = int(round(1e-3 / dt))
        end_times = result["time"] + dt
        keep = np.isclose((end_times / 1e-3) % 1, 0, atol=1e-6) | \
            np.isclose((end_times / 1e-3) % 1, 1, atol=1e-6)
        samples = np.rint(end_times[keep] / 1e-3).astype(int)
        samples_ok = samples < len(expected)
        errors[dt] = {}
        for signal in signals:
            got = result[f"car.{signal}"][keep][samples_ok]
            want = expected[signal][samples[samples_ok]]
            peak = np.max(np.abs(expected[signal]))
            errors[dt][signal] = np.max(np.abs(got - want)) / peak
        assert every >= 1
    print("co-simulation error / peak:", errors)
    for signal in signals:
        assert errors[1e-3][signal] < 0.01, (signal, errors)
        ratio = errors[1e-3][signal] / errors[5e-4][signal]
        assert 1.6 < ratio < 2.5, (signal, ratio, errors)
