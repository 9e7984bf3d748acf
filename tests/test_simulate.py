"""Simulation in co-simulation and model exchange, equal to the core's exact simulation,
whatever communication steps the master takes."""

import math
import random

import numpy as np
import pytest
from fmpy import simulate_fmu

from conftest import initialized

SIGNALS = [
    "body.bounce", "body.pitch", "front.wheelDisplacement", "rear.wheelDisplacement",
    "body.bounceVelocity", "body.pitchRate", "front.wheelVelocity", "rear.wheelVelocity",
    "body.bounceAcceleration", "body.pitchAcceleration", "front.suspensionTravel",
    "rear.suspensionTravel", "front.tireForce", "rear.tireForce", "front.roadElevation",
    "rear.roadElevation",
]


def assert_close(actual, expected, relative, what=""):
    """|actual - expected| <= relative * peak |expected|, per signal."""
    for name in SIGNALS:
        a, e = np.asarray(actual[name]), np.asarray(expected[name])
        peak = np.max(np.abs(e))
        assert peak > 0, name
        error = np.max(np.abs(a - e))
        assert error <= relative * peak, f"{what} {name}: error {error} vs peak {peak}"


def test_co_simulation_equals_the_core_simulation(fmu_path, reference):
    result = simulate_fmu(fmu_path, output_interval=1e-3, output=SIGNALS)
    expected = reference.simulate(dt=1e-3, duration=5.0)
    assert len(result) == len(expected) == 5001
    assert np.allclose(result["time"], expected["time"], rtol=0, atol=1e-12)
    assert_close(result, expected, 1e-9)


@pytest.mark.parametrize("settings, start_values", [
    ([("road.source", "iso8608"), ("road.isoClass", "D"), ("body.mass", 1800),
      ("road.seed", 7)],
     {"road.source": 2, "road.isoClass": 4, "body.mass": 1800.0, "road.seed": 7}),
    ([("road.source", "bump"), ("road.eventHeight", 0.04), ("road.eventShape", "halfSine"),
      ("road.speed", 10)],
     {"road.source": 3, "road.eventHeight": 0.04, "road.eventShape": 1, "road.speed": 10.0}),
    ([("front.damping", 0), ("road.harmonics", 200), ("road.G0", 1e-5)],
     {"front.damping": 0.0, "road.harmonics": 200, "road.G0": 1e-5}),
    # road.nuMin (value reference 131) silences the lines below 0.02 cycles/m.
    ([("road.length", 400), ("road.harmonics", 200), ("road.nuMin", 0.02)],
     {"road.length": 400.0, "road.harmonics": 200, "road.nuMin": 0.02}),
])
def test_parameters_and_enumerations_reach_the_core(fmu_path, reference, settings,
                                                    start_values):
    result = simulate_fmu(fmu_path, stop_time=2.0, output_interval=1e-3, output=SIGNALS,
                          start_values=start_values)
    expected = reference.simulate(dt=1e-3, duration=2.0, settings=settings)
    assert_close(result, expected, 1e-9, str(settings))


def test_the_road_sample_interval_is_the_simulate_step(fmu_path, reference):
    result = simulate_fmu(fmu_path, stop_time=2.0, output_interval=2e-3, output=SIGNALS,
                          start_values={"road.sampleInterval": 2e-3})
    expected = reference.simulate(dt=2e-3, duration=2.0)
    assert_close(result, expected, 1e-9)


def run_steps(make, vr, steps, reals=None, integers=None):
    """Steps through `steps` (list of h); returns {rounded time in 0.1 ms: outputs}."""
    fmu = initialized(make("cs"), reals=reals, integers=integers, vr=vr)
    vrs = [vr[s] for s in SIGNALS]
    t = 0.0
    record = {0: np.array(fmu.getReal(vrs))}
    for h in steps:
        fmu.doStep(t, h)
        t += h  # accumulated, as many masters do: drifts by rounding
        record[round(t * 1e4)] = np.array(fmu.getReal(vrs))
    return record


def test_results_do_not_depend_on_the_communication_step(make, vr):
    duration = 3.65  # a multiple of 1, 7.3 and 50 ms
    fine = run_steps(make, vr, [1e-3] * 3650)
    for h, shared in ((7.3e-3, 51), (50e-3, 74)):  # points every 73 ms, every 50 ms
        n = round(duration / h)
        coarse = run_steps(make, vr, [h] * n)
        common = [k for k in coarse if k in fine]
        assert len(common) == shared
        peak = np.max(np.abs(np.array(list(fine.values()))), axis=0)
        for k in common:
            assert np.all(np.abs(coarse[k] - fine[k]) <= 1e-9 * peak), (h, k / 1e4)
    rng = random.Random(3)
    steps, total = [], 0
    while total < 36500:
        k = min(rng.randint(1, 200), 36500 - total)  # 0.1 ms to 20 ms
        steps.append(k * 1e-4)
        total += k
    varying = run_steps(make, vr, steps)
    common = [k for k in varying if k in fine]
    assert len(common) > 20
    peak = np.max(np.abs(np.array(list(fine.values()))), axis=0)
    for k in common:
        assert np.all(np.abs(varying[k] - fine[k]) <= 1e-9 * peak), k / 1e4


def test_model_exchange_integrates_the_same_model(fmu_path, reference):
    result = simulate_fmu(fmu_path, fmi_type="ModelExchange", stop_time=2.0,
                          output_interval=1e-3, relative_tolerance=1e-8, output=SIGNALS)
    expected = reference.simulate(dt=1e-3, duration=2.0)
    # A variable-step solver across the road's kinks every millisecond: close, not exact.
    assert_close(result, expected, 2e-3, "model exchange")


def test_start_time_other_than_zero_shifts_the_run(fmu_path, reference):
    result = simulate_fmu(fmu_path, start_time=10.0, stop_time=11.0, output_interval=1e-3,
                          output=SIGNALS)
    expected = reference.simulate(dt=1e-3, duration=1.0)
    assert np.allclose(result["time"] - 10.0, expected["time"], atol=1e-9)
    assert_close(result, expected, 1e-9)


@pytest.mark.parametrize("kind", ["cs", "me"])
def test_every_variable_reads_back_its_start_value(make, md, vr, kind):
    # Compliance checkers read every variable, not only the outputs.
    fmu = make(kind)
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    for phase in ("initialization", "after"):
        for v in md.modelVariables:
            if v.type == "Real":
                value = fmu.getReal([v.valueReference])[0]
            elif v.type == "Boolean":
                value = float(fmu.getBoolean([v.valueReference])[0])
            else:
                value = fmu.getInteger([v.valueReference])[0]
            assert math.isfinite(value), v.name
            if v.start is not None:
                start = v.start
                if v.type == "Boolean":
                    start = 1.0 if str(start).lower() in ("true", "1") else 0.0
                assert value == float(start), (phase, v.name)
        if phase == "initialization":
            fmu.exitInitializationMode()
