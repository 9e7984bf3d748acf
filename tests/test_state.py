"""Saved states (get/set/serialize), reset, directional derivatives and several
instances in one process."""

import threading
from ctypes import byref, c_double

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

from conftest import initialized
from test_simulate import SIGNALS


def outputs(fmu, vr):
    return fmu.getReal([vr[s] for s in SIGNALS])


def advance(fmu, vr, start, steps, h=1e-3):
    rows = []
    for k in range(steps):
        fmu.doStep(start + k * h, h)
        rows.append(outputs(fmu, vr))
    return rows


def test_restoring_a_saved_state_continues_bit_for_bit(make, vr):
    fmu = initialized(make("cs"), vr=vr)
    advance(fmu, vr, 0.0, 400)
    state = fmu.getFMUstate()
    uninterrupted = advance(fmu, vr, 0.4, 600)
    advance(fmu, vr, 1.0, 37, h=7.3e-3)  # wander off
    fmu.setFMUstate(state)
    assert fmu.getReal([vr["time"]]) == [pytest.approx(0.4, abs=1e-12)]
    assert advance(fmu, vr, 0.4, 600) == uninterrupted
    # Overwriting a state in place (the same handle comes back), then freeing it.
    handle = state.value
    fmu.fmi2GetFMUstate(fmu.component, byref(state))
    assert state.value == handle
    fmu.setFMUstate(state)
    assert fmu.getReal([vr["time"]]) == [pytest.approx(1.0, abs=1e-12)]
    fmu.freeFMUstate(state)


def test_a_serialized_state_continues_bit_for_bit_in_another_instance(make, vr):
    first = initialized(make("cs"), reals={"body.mass": 1650.0},
                        integers={"road.source": 2}, vr=vr)
    advance(first, vr, 0.0, 250)
    state = first.getFMUstate()
    data = first.serializeFMUstate(state)
    uninterrupted = advance(first, vr, 0.25, 300)

    second = initialized(make("cs"), vr=vr)  # default parameters
    restored = second.deSerializeFMUstate(data)
    second.setFMUstate(restored)
    assert second.getReal([vr["body.mass"]]) == [1650.0]
    assert second.getInteger([vr["road.source"]]) == [2]
    assert advance(second, vr, 0.25, 300) == uninterrupted
    second.freeFMUstate(restored)
    first.freeFMUstate(state)


def test_foreign_bytes_are_not_a_state(make, vr, log):
    fmu = initialized(make("cs", log=log), vr=vr)
    state = fmu.getFMUstate()
    good = bytes(fmu.serializeFMUstate(state))
    tampered_version = good[:8] + bytes([good[8] + 1]) + good[9:]
    for data, why in [
        (b"not a state at all", "tag"),
        (good[:-3], "ends after"),
        (good + b"\0", "follow the end"),
        (tampered_version, "format version"),
    ]:
        log.clear()
        with pytest.raises(FMICallException) as error:
            fmu.deSerializeFMUstate(bytes(data))
        assert error.value.status == 3
        assert "not a serialized state of this FMU" in log.last() and why in log.last()
    fmu.doStep(0.0, 1e-3)  # still usable
    fmu.freeFMUstate(state)


def test_reset_restores_every_start_value_and_the_time(make, vr):
    fresh = initialized(make("cs"), vr=vr)
    expected = advance(fresh, vr, 0.0, 200)

    fmu = make("cs")
    initialized(fmu, start=3.0, reals={"body.mass": 2000.0, "body.bounce": 0.05},
                integers={"road.harmonics": 7}, vr=vr)
    advance(fmu, vr, 3.0, 50)
    fmu.terminate()
    fmu.reset()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    assert fmu.getReal([vr["body.mass"], vr["body.bounce"], vr["time"]]) == [1500.0, 0.0, 0.0]
    assert fmu.getInteger([vr["road.harmonics"]]) == [50]
    fmu.exitInitializationMode()
    assert advance(fmu, vr, 0.0, 200) == expected


def test_two_instances_stepped_alternately_equal_each_alone(make, vr):
    alone_a = advance(initialized(make("cs"), vr=vr), vr, 0.0, 300)
    alone_b = advance(initialized(make("cs"), reals={"body.mass": 1800.0},
                                  integers={"road.source": 2}, vr=vr), vr, 0.0, 300)
    a = initialized(make("cs"), vr=vr)
    b = initialized(make("cs"), reals={"body.mass": 1800.0}, integers={"road.source": 2},
                    vr=vr)
    rows_a, rows_b = [], []
    for k in range(300):
        rows_a += advance(a, vr, k * 1e-3, 1)
        rows_b += advance(b, vr, k * 1e-3, 1)
    assert rows_a == alone_a and rows_b == alone_b
    assert rows_a != rows_b


def test_two_instances_in_two_threads_equal_each_alone(make, vr):
    settings = [({}, {}), ({"front.damping": 900.0}, {"road.source": 2, "road.isoClass": 5})]
    alone = [advance(initialized(make("cs"), reals=r, integers=i, vr=vr), vr, 0.0, 2000)
             for r, i in settings]
    instances = [initialized(make("cs"), reals=r, integers=i, vr=vr) for r, i in settings]
    results = [None, None]

    def work(j):
        results[j] = advance(instances[j], vr, 0.0, 2000)

    threads = [threading.Thread(target=work, args=(j,)) for j in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert results == alone


STATE_VRS = list(range(1, 9))


def test_directional_derivatives_are_the_state_space_matrices(make, vr):
    fmu = make("me")
    fmu.setupExperiment(startTime=0.0)
    fmu.setInteger([vr["road.source"]], [6])  # External: the inputs count
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    fmu.enterContinuousTimeMode()
    derivative_vrs = [vr[f"der({s})"] for s in SIGNALS[:8]]
    output_vrs = [vr[s] for s in SIGNALS]
    inputs = [vr["front.roadElevationInput"], vr["rear.roadElevationInput"]]
    rng = np.random.default_rng(5)
    x = rng.normal(scale=1e-2, size=8)
    u = rng.normal(scale=1e-2, size=2)

    def evaluate(x, u):
        fmu.setContinuousStates((c_double * 8)(*x), 8)
        fmu.setReal(inputs, list(u))
        dx = (c_double * 8)()
        fmu.getDerivatives(dx, 8)
        return np.array(dx), np.array(fmu.getReal(output_vrs))

    base_d, base_y = evaluate(x, u)
    for j in range(10):
        seed = np.zeros(10)
        seed[j] = 1.0
        d, y = evaluate(x + seed[:8], u + seed[8:])
        known = STATE_VRS + inputs
        column_d = fmu.getDirectionalDerivative(derivative_vrs, known, list(seed))
        column_y = fmu.getDirectionalDerivative(output_vrs, known, list(seed))
        # The model is linear: a unit change is exactly a column of [A B] and [C D].
        assert np.allclose(column_d, d - base_d, rtol=1e-9, atol=1e-6)
        assert np.allclose(column_y, y - base_y, rtol=1e-9, atol=1e-6)
    evaluate(x, u)
    nominals, states = (c_double * 8)(), (c_double * 8)()
    fmu.getNominalsOfContinuousStates(nominals, 8)
    fmu.getContinuousStates(states, 8)
    assert list(nominals) == [1e-3] * 4 + [1e-2] * 4
    assert list(states) == list(x)


def test_model_exchange_without_external_road_ignores_inputs_in_derivatives(make, vr):
    fmu = initialized(make("me"), vr=vr)
    inputs = [vr["front.roadElevationInput"], vr["rear.roadElevationInput"]]
    column = fmu.getDirectionalDerivative([vr["der(front.wheelVelocity)"]], inputs, [1.0, 1.0])
    assert column == [0.0]
