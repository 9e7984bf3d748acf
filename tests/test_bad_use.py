"""Bad use through fmpy's low-level classes: every case answered with a status and a log
message that names the variable, the value and the rule; never a crash."""

import ctypes
import math
import os
import time
from ctypes import byref, c_double, c_int, c_void_p

import pytest
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave, fmi2CallbackLoggerTYPE, fmi2EventInfo

from conftest import Log, initialized

ERROR, FATAL = 3, 4


def fails(call, *args):
    with pytest.raises(FMICallException) as error:
        call(*args)
    return error.value.status


def raw_library(unzipped):
    return ctypes.CDLL(os.path.join(unzipped, "binaries", "linux64", "HalfCar.so"))


def slave(md, unzipped, guid=None):
    return FMU2Slave(guid=guid or md.guid, unzipDirectory=unzipped,
                     modelIdentifier="HalfCar", instanceName="bad")


def test_a_wrong_guid_gives_null_and_says_why(md, unzipped):
    log = Log()
    fmu = slave(md, unzipped, guid="{00000000-0000-0000-0000-000000000000}")
    with pytest.raises(Exception, match="Failed to instantiate"):
        fmu.instantiate(callbacks=log.callbacks)
    assert fmu.component is None
    assert "{00000000-0000-0000-0000-000000000000}" in log.last() and md.guid in log.last()
    assert "does not match" in log.last()
    # Importers keep calling with the NULL they got: every call answers fmi2Error.
    for call, args in [
        (fmu.setupExperiment, ()), (fmu.enterInitializationMode, ()),
        (fmu.exitInitializationMode, ()), (fmu.doStep, (0.0, 1e-3)), (fmu.terminate, ()),
        (fmu.reset, ()), (fmu.getReal, ([1],)), (fmu.setReal, ([101], [1.0])),
        (fmu.getInteger, ([115],)), (fmu.setInteger, ([115], [3])),
        (fmu.getFMUstate, ()), (fmu.setDebugLogging, (True, [])),
        (fmu.getDirectionalDerivative, ([19], [1], [1.0])),
        (fmu.setRealInputDerivatives, ([17], [1], [0.0])),
        (fmu.getRealOutputDerivatives, ([1], [1])), (fmu.cancelStep, ()),
        (fmu.getRealStatus, (2,)), (fmu.getBooleanStatus, (3,)),
    ]:
        assert fails(call, *args) == ERROR, call.__name__
    library = raw_library(unzipped)
    for name, args in [("fmi2SetTime", (c_double(0.0),)),
                       ("fmi2GetDerivatives", (None, 0)),
                       ("fmi2EnterContinuousTimeMode", ()),
                       ("fmi2GetFMUstate", (None,)),
                       ("fmi2SerializedFMUstateSize", (None, None))]:
        assert getattr(library, name)(None, *args) == ERROR, name
    fmu.freeInstance()  # NULL: nothing to free, no crash


def test_missing_callbacks_give_null(md, unzipped):
    no_allocator = Log()
    no_allocator.callbacks.allocateMemory = type(no_allocator.callbacks.allocateMemory)()
    fmu = slave(md, unzipped)
    with pytest.raises(Exception, match="Failed to instantiate"):
        fmu.instantiate(callbacks=no_allocator.callbacks)
    assert "allocateMemory and freeMemory must not be NULL" in no_allocator.last()

    no_logger = Log()
    no_logger.callbacks.logger = fmi2CallbackLoggerTYPE()
    fmu = slave(md, unzipped)
    with pytest.raises(Exception, match="Failed to instantiate"):
        fmu.instantiate(callbacks=no_logger.callbacks)
    assert fmu.component is None


def test_an_illegal_call_sequence_is_an_error_and_the_instance_carries_on(make, vr, log,
                                                                         unzipped):
    fmu = make("cs", log=log)
    assert fails(fmu.doStep, 0.0, 1e-3) == ERROR
    assert "illegal call sequence: fmi2DoStep is not allowed in the instantiated state" \
        in log.last()
    assert fails(fmu.exitInitializationMode) == ERROR
    assert fails(fmu.getReal, [vr["body.bounce"]]) == ERROR
    assert "fmi2GetReal" in log.last()
    initialized(fmu, vr=vr)
    assert fails(fmu.enterInitializationMode) == ERROR
    assert "step complete" in log.last()
    library = raw_library(unzipped)
    assert library.fmi2SetTime(c_void_p(fmu.component), c_double(0.5)) == ERROR
    assert "model-exchange function" in log.last()
    fmu.doStep(0.0, 1e-3)
    fmu.terminate()
    assert fails(fmu.doStep, 1e-3, 1e-3) == ERROR
    assert "terminated" in log.last()
    assert fmu.getBooleanStatus(3) == 1


def test_model_exchange_calls_check_their_mode_and_sizes(make, vr, log, unzipped):
    fmu = initialized(make("me", log=log), vr=vr)
    library = raw_library(unzipped)
    assert library.fmi2DoStep(c_void_p(fmu.component), c_double(0.0), c_double(1e-3),
                              1) == ERROR
    assert "co-simulation function" in log.last()
    assert fails(fmu.setContinuousStates, (c_double * 8)(), 8) == ERROR  # event mode
    info = fmi2EventInfo()
    fmu.fmi2NewDiscreteStates(fmu.component, byref(info))
    assert info.newDiscreteStatesNeeded == 0 and info.nextEventTimeDefined == 0
    fmu.enterContinuousTimeMode()
    assert fails(fmu.setContinuousStates, (c_double * 7)(), 7) == ERROR
    assert "nx = 7, but the model has 8 continuous states" in log.last()
    assert fails(fmu.getEventIndicators, (c_double * 2)(), 2) == ERROR
    assert "no event indicators" in log.last()
    assert fails(fmu.setTime, math.nan) == ERROR
    enter, stop = c_int(1), c_int(1)
    fmu.fmi2CompletedIntegratorStep(fmu.component, 1, byref(enter), byref(stop))
    assert (enter.value, stop.value) == (0, 0)


@pytest.mark.parametrize("name, kind, value, words", [
    ("body.mass", "real", -1.0, ["body.mass", "-1", "greater than 0"]),
    ("body.mass", "real", math.nan, ["body.mass", "NaN", "finite"]),
    ("front.damping", "real", -0.5, ["front.damping", "-0.5", "greater than or equal to 0"]),
    ("road.speed", "real", math.inf, ["road.speed", "inf", "finite"]),
    ("road.sampleInterval", "real", 0.0, ["road.sampleInterval", "0", "greater than 0"]),
    ("road.harmonics", "integer", 0, ["road.harmonics", "0", "from 1 to 100000"]),
    ("road.source", "integer", 9, ["road.source", "9", "1 (Gillespie)", "6 (External)"]),
    ("road.isoClass", "integer", 0, ["road.isoClass", "0", "8 (H)"]),
    ("body.bounce", "real", math.inf, ["body.bounce", "inf", "finite"]),
])
def test_invalid_values_are_refused_naming_variable_value_and_rule(make, vr, log, name, kind,
                                                                   value, words):
    fmu = make("cs", log=log)
    setter, getter = ((fmu.setReal, fmu.getReal) if kind == "real"
                      else (fmu.setInteger, fmu.getInteger))
    assert fails(setter, [vr[name]], [value]) == ERROR
    message = log.last()
    for word in words:
        assert word in message, (word, message)
    initialized(fmu, vr=vr)
    before = getter([vr[name]])
    assert fails(setter, [vr[name]], [value]) == ERROR  # and after initialization too
    assert getter([vr[name]]) == before
    fmu.doStep(0.0, 1e-3)  # the last good value stays; the instance is usable


def test_unknown_references_and_wrong_types_are_named(make, vr, log):
    fmu = initialized(make("cs", log=log), vr=vr)
    assert fails(fmu.getReal, [9999]) == ERROR
    assert "no Real variable has value reference 9999" in log.last()
    assert fails(fmu.setReal, [vr["road.harmonics"]], [3.0]) == ERROR
    assert (f"value reference {vr['road.harmonics']} is road.harmonics, of type Integer, "
            "not Real") in log.last()
    assert fails(fmu.getInteger, [vr["body.mass"]]) == ERROR
    assert "is body.mass, of type Real, not Integer" in log.last()
    assert fails(fmu.getBoolean, [1]) == ERROR
    assert "is body.bounce, of type Real, not Boolean" in log.last()
    assert fails(fmu.setString, [1], ["x"]) == ERROR
    assert fmu.getBoolean([]) == []


def test_fixed_parameters_and_outputs_cannot_be_set_after_initialization(make, vr, log):
    fmu = initialized(make("cs", log=log), vr=vr)
    assert fails(fmu.setReal, [vr["body.mass"]], [1600.0]) == ERROR
    message = log.last()
    assert "body.mass" in message and "1600" in message and "fixed parameter" in message
    assert fmu.getReal([vr["body.mass"]]) == [1500.0]
    assert fails(fmu.setReal, [vr["body.bounceAcceleration"]], [1.0]) == ERROR
    assert "body.bounceAcceleration" in log.last()
    assert fails(fmu.setReal, [vr["body.bounce"]], [0.1]) == ERROR
    assert "only inputs and tunable parameters" in log.last()
    fmu.setReal([vr["front.roadElevationInput"]], [0.01])  # inputs may be set


@pytest.mark.parametrize("step, words", [
    (0.0, ["communicationStepSize 0", "greater than 0"]),
    (-1e-3, ["communicationStepSize -0.001", "greater than 0"]),
    (math.nan, ["communicationStepSize NaN"]),
    (math.inf, ["communicationStepSize inf"]),
    (1e300, ["road samples", "at most"]),
    (5e4, ["road samples", "at most"]),
])
def test_bad_steps_are_refused_at_once(make, vr, log, step, words):
    fmu = initialized(make("cs", log=log), vr=vr)
    began = time.perf_counter()
    assert fails(fmu.doStep, 0.0, step) == ERROR
    assert time.perf_counter() - began < 0.5
    for word in words:
        assert word in log.last(), (word, log.last())
    fmu.doStep(0.0, 1e-3)


def test_communication_points_may_drift_by_rounding_but_not_more(make, vr, log):
    fmu = initialized(make("cs", log=log), vr=vr)
    t = 0.0
    for _ in range(1000):
        fmu.doStep(t, 0.1 / 1000 * 10)
        t += 0.1 / 1000 * 10  # accumulates rounding
    assert fails(fmu.doStep, t + 1e-3, 1e-3) == ERROR
    assert "is not the FMU's time" in log.last()
    fmu.doStep(t, 1e-3)


def test_status_queries(make, vr, log):
    fmu = initialized(make("cs", log=log), vr=vr)
    fmu.doStep(0.0, 0.25)
    assert fmu.getRealStatus(2) == pytest.approx(0.25)  # fmi2LastSuccessfulTime
    assert fmu.getBooleanStatus(3) == 0  # fmi2Terminated
    assert fails(fmu.getStatus, 0) == ERROR
    assert "never returns fmi2Pending" in log.last()
    assert fails(fmu.cancelStep) == ERROR
    assert fails(fmu.getRealOutputDerivatives, [vr["body.bounce"]], [2]) == ERROR
    assert "maxOutputDerivativeOrder is 1" in log.last()
    assert fails(fmu.setRealInputDerivatives, [vr["front.roadElevationInput"]], [2],
                 [1.0]) == ERROR
    assert "order 2" in log.last()
    assert fails(fmu.setRealInputDerivatives, [vr["body.mass"]], [1], [1.0]) == ERROR
    assert "not an input" in log.last()


def test_saved_state_handles_must_be_ours(make, vr, log):
    a = initialized(make("cs", log=log), vr=vr)
    b = initialized(make("cs", log=log), vr=vr)
    state = a.getFMUstate()
    assert fails(b.setFMUstate, state) == ERROR
    assert "was not created by this instance" in log.last()
    assert fails(a.setFMUstate, c_void_p(12345)) == ERROR
    a.freeFMUstate(state)
    assert state.value is None
    assert fails(a.fmi2SetFMUstate, a.component, c_void_p(0)) == ERROR


def test_logging_follows_set_debug_logging(make, vr):
    quiet, chatty = Log(), Log()
    initialized(make("cs", log=quiet, logging_on=False), vr=vr)
    assert quiet.messages == []
    fmu = initialized(make("cs", log=chatty, logging_on=True), vr=vr)
    categories = {m[2] for m in chatty.messages}
    assert "logEvents" in categories and "logAll" in categories
    # Some importers treat any warning during initialization as an error: there is none.
    assert all(m[1] == 0 for m in chatty.messages)
    chatty.clear()
    fmu.setDebugLogging(False, [])
    fmu.doStep(0.0, 1e-3)
    assert chatty.messages == []
    fmu.setDebugLogging(True, ["logEvents"])
    fmu.terminate()
    assert [m[2] for m in chatty.messages] == ["logEvents"]
    assert chatty.messages[0][0] == fmu.instanceName
    fmu.reset()
    assert fails(fmu.setDebugLogging, True, ["logEverything 100%"]) == ERROR
    raw = chatty.messages[-1]
    assert raw[2] == "logStatusError" and raw[1] == ERROR
    # The message is the format string: `%` doubled, so printf prints it as written.
    assert "logEverything 100%%" in raw[3] and "logStatusWarning" in raw[3]


def test_setup_without_stop_time_and_resources_are_optional(md, unzipped, vr):
    log = Log()
    fmu = slave(md, unzipped)
    fmu.component = fmu.fmi2Instantiate(b"no-resources", 1, md.guid.encode(), None,
                                        byref(log.callbacks), 0, 0)
    assert fmu.component
    fmu.setupExperiment(startTime=0.0, stopTime=None)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    fmu.doStep(0.0, 0.01)
    fmu.freeInstance()
    empty = slave(md, unzipped)
    empty.component = empty.fmi2Instantiate(b"empty", 1, md.guid.encode(), b"",
                                            byref(log.callbacks), 0, 0)
    assert empty.component
    empty.freeInstance()
    assert log.messages == []
