"""road.source = External: the road comes from fmpy's inputs. A sine gives the core's
frequency response; input derivatives make the input a straight line over each step."""

import math

import numpy as np
import pytest
from fmpy import simulate_fmu

from conftest import initialized

EXTERNAL = 6
STATES = ["body.bounce", "body.pitch", "front.wheelDisplacement", "rear.wheelDisplacement",
          "body.bounceVelocity", "body.pitchRate", "front.wheelVelocity", "rear.wheelVelocity"]
CHECKED = STATES[:4] + ["body.bounceAcceleration", "front.tireForce", "rear.suspensionTravel"]


@pytest.mark.parametrize("frequency, tolerance", [(1.3, 2e-4), (8.5, 3e-3)])
def test_a_sine_road_gives_the_core_frequency_response(make, vr, reference, frequency,
                                                       tolerance):
    amplitude, speed, wheelbase, dt = 0.01, 20.0, 1.16 + 1.68, 1e-3
    delay = wheelbase / speed
    omega = 2 * math.pi * frequency
    h = reference.response(frequency)
    # Start on the analytic steady state (x(0) of A|H|sin(wt + arg H)), so that no slow
    # body transient (time constant about 4 s) has to die away first.
    start = {s: amplitude * h[s][0] * math.sin(h[s][1]) for s in STATES}
    fmu = initialized(make("cs"), reals=start, integers={"road.source": EXTERNAL}, vr=vr)

    def road(t):
        return [amplitude * math.sin(omega * t), amplitude * math.sin(omega * (t - delay))]

    # The master's input: the samples every dt joined linearly (value and slope per step),
    # as fmpy's Input does with set_input_derivatives.
    inputs = [vr["front.roadElevationInput"], vr["rear.roadElevationInput"]]
    outputs = [vr[s] for s in CHECKED + ["front.roadElevation", "rear.roadElevation"]]
    n = 3000
    time = np.arange(n + 1) * dt
    result = np.zeros((n + 1, len(outputs)))
    for k in range(n + 1):
        u0 = road(time[k])
        fmu.setReal(inputs, u0)
        if k < n:
            u1 = road(time[k + 1])
            fmu.setRealInputDerivatives(inputs, [1, 1], [(u1[0] - u0[0]) / dt,
                                                        (u1[1] - u0[1]) / dt])
        result[k] = fmu.getReal(outputs)
        if k < n:
            fmu.doStep(time[k], dt)
    expected_road = np.array([road(t) for t in time])
    assert np.allclose(result[:, -2:], expected_road, rtol=0, atol=1e-15)
    basis = np.column_stack([np.sin(omega * time), np.cos(omega * time)])
    for i, s in enumerate(CHECKED):
        magnitude, phase = amplitude * h[s][0], h[s][1]
        expected = magnitude * np.sin(omega * time + phase)
        # The road is joined linearly between 1 ms samples: an O((w*dt)^2) difference.
        assert np.max(np.abs(result[:, i] - expected)) <= tolerance * magnitude, s
        (a, b), *_ = np.linalg.lstsq(basis, result[:, i], rcond=None)
        assert abs(math.hypot(a, b) / magnitude - 1) < tolerance, s
        assert abs(math.remainder(math.atan2(b, a) - phase, 2 * math.pi)) < tolerance, s


def test_fmpy_simulate_fmu_drives_the_external_road(fmu_path):
    t = np.arange(0.0, 1.0 + 1e-12, 1e-3)
    signals = np.zeros(len(t), dtype=[("time", float), ("front.roadElevationInput", float),
                                      ("rear.roadElevationInput", float)])
    signals["time"] = t
    signals["front.roadElevationInput"] = 0.01 * np.sin(2 * math.pi * 2 * t)
    signals["rear.roadElevationInput"] = 0.01 * np.sin(2 * math.pi * 2 * (t - 0.142))
    result = simulate_fmu(fmu_path, stop_time=1.0, output_interval=1e-3, input=signals,
                          start_values={"road.source": EXTERNAL},
                          output=["front.roadElevation", "rear.roadElevation", "body.bounce"])
    # fmpy records after each step, before it applies the next input: without input
    # derivatives the input set at t - h is held over the step and shows at t.
    assert np.allclose(result["front.roadElevation"][1:],
                       signals["front.roadElevationInput"][:-1], rtol=0, atol=1e-15)
    assert np.max(np.abs(result["body.bounce"])) > 1e-3


def external(make, vr):
    return initialized(make("cs"), integers={"road.source": EXTERNAL}, vr=vr)


def test_input_derivatives_make_the_input_a_line_over_the_step(make, vr):
    inputs = [vr["front.roadElevationInput"], vr["rear.roadElevationInput"]]
    outputs = [vr[s] for s in CHECKED]
    a, b = np.array([0.002, -0.001]), np.array([0.05, 0.08])  # u = a + b t, m and m/s

    one = external(make, vr)
    one.setReal(inputs, list(a))
    one.setRealInputDerivatives(inputs, [1, 1], list(b))
    one.doStep(0.0, 0.2)
    single = np.array(one.getReal(outputs))
    assert one.getReal(inputs) == list(a)
    assert np.allclose(one.getReal([vr["front.roadElevation"], vr["rear.roadElevation"]]),
                       a + b * 0.2, rtol=0, atol=1e-15)

    many = external(make, vr)
    for k in range(200):
        t = k * 1e-3
        many.setReal(inputs, list(a + b * t))
        many.setRealInputDerivatives(inputs, [1, 1], list(b))
        many.doStep(t, 1e-3)
    stepped = np.array(many.getReal(outputs))
    assert np.all(np.abs(single - stepped) <= 1e-9 * np.abs(stepped) + 1e-15)

    held = external(make, vr)
    for k in range(200):
        t = k * 1e-3
        held.setReal(inputs, list(a + b * t))
        held.doStep(t, 1e-3)
    staircase = np.array(held.getReal(outputs))
    # Without derivatives the input is held over each step: a visibly different answer.
    assert np.max(np.abs(staircase - stepped) / np.abs(stepped)) > 1e-4


def test_output_derivatives_are_the_time_derivatives(make, vr):
    fmu = external(make, vr)
    inputs = [vr["front.roadElevationInput"], vr["rear.roadElevationInput"]]
    fmu.setReal(inputs, [0.01, 0.0])
    fmu.setRealInputDerivatives(inputs, [1, 1], [0.3, -0.2])
    for k in range(50):
        fmu.doStep(k * 1e-3, 1e-3)
    names = ["body.bounce", "body.bounceVelocity", "front.wheelDisplacement",
             "front.roadElevation", "rear.roadElevation"]
    derivatives = fmu.getRealOutputDerivatives([vr[n] for n in names], [1] * len(names))
    values = fmu.getReal([vr["body.bounceVelocity"], vr["body.bounceAcceleration"],
                          vr["front.wheelVelocity"]])
    assert derivatives[:3] == values
    assert derivatives[3:] == pytest.approx([0.3, -0.2], abs=1e-15)


def test_the_internal_road_ignores_the_inputs(make, vr):
    plain = initialized(make("cs"), vr=vr)
    pushed = initialized(make("cs"), vr=vr)
    inputs = [vr["front.roadElevationInput"], vr["rear.roadElevationInput"]]
    pushed.setReal(inputs, [0.5, -0.5])
    for k in range(100):
        plain.doStep(k * 1e-3, 1e-3)
        pushed.doStep(k * 1e-3, 1e-3)
    outputs = [vr[s] for s in CHECKED]
    assert plain.getReal(outputs) == pushed.getReal(outputs)
