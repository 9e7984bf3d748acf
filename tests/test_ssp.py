"""ActiveHalfCar.ssp (written by `cargo xtask fmu` once SuspensionController.fmu exists, path
in HALFCAR_SSP): its SystemStructure.ssd against the SSP 1.0 schema that fmpy ships, what
fmpy's reader finds in it, and the closed loop run by fmpy's master: called with the path
alone, as the README shows it, and with the SSD's bindings passed by hand."""

import json
import os
import subprocess
import zipfile

import fmpy.ssp.ssd
import numpy as np
import pytest
from fmpy.ssp.simulation import simulate_ssp
from fmpy.ssp.ssd import Parameter, ParameterSet, read_ssd
from lxml import etree

SCHEMA = os.path.join(os.path.dirname(fmpy.ssp.ssd.__file__), "schema")
NS = fmpy.ssp.ssd.ns

VELOCITIES = ["front.bodyVelocity", "rear.bodyVelocity", "front.wheelVelocity",
              "rear.wheelVelocity"]
FORCES = ["front.actuatorForce", "rear.actuatorForce"]
SKYHOOK_DAMPING = 2500.0  # the controller's default control.skyhookDamping, N.s/m
CONTROLLER_FMU = "resources/SkyhookController.fmu"  # its start values are the skyhook law


@pytest.fixture(scope="module")
def ssd_tree(ssp_path):
    with zipfile.ZipFile(ssp_path) as z:
        return etree.fromstring(z.read("SystemStructure.ssd"))


def schema(name):
    return etree.XMLSchema(file=os.path.join(SCHEMA, name))


def errors(xsd, tree):
    return [f"line {e.line}: {e.message}" for e in xsd.error_log] if not xsd.validate(tree) \
        else []


def test_the_archive_holds_the_ssd_and_both_fmus(ssp_path):
    with zipfile.ZipFile(ssp_path) as z:
        assert sorted(z.namelist()) == ["SystemStructure.ssd", "resources/HalfCar.fmu",
                                        CONTROLLER_FMU]


def test_the_ssd_is_valid_against_the_ssp_schema(ssd_tree):
    assert errors(schema("SystemStructureDescription.xsd"), ssd_tree) == []


def test_the_inline_parameter_sets_are_valid_against_the_ssv_schema(ssd_tree):
    # The SSD schema (XML Schema 1.0) takes ParameterValues' content as a lax wildcard and
    # does not import the ssv schema, so validate each inline ParameterSet on its own.
    sets = ssd_tree.findall(".//ssd:ParameterBinding/ssd:ParameterValues/ssv:ParameterSet",
                            namespaces=NS)
    assert len(sets) == 1
    xsd = schema("SystemStructureParameterValues.xsd")
    for parameter_set in sets:
        assert errors(xsd, etree.fromstring(etree.tostring(parameter_set))) == []


def test_fmpy_reads_the_components_connections_and_bindings(ssp_path):
    ssd = read_ssd(ssp_path)  # validates against the schema too
    assert ssd.version == "1.0"
    system = ssd.system
    components = {c.name: c for c in system.elements}
    assert list(components) == ["car", "controller"]
    assert components["car"].source == "resources/HalfCar.fmu"
    assert components["controller"].source == CONTROLLER_FMU
    assert all(c.type == "application/x-fmu-sharedlibrary" for c in components.values())

    kinds = {(c.name, k.name): k.kind for c in components.values() for k in c.connectors}
    for name in VELOCITIES:
        assert kinds[("car", name)] == "output"
        assert kinds[("controller", name)] == "input"
    for name in FORCES:
        assert kinds[("controller", name)] == "output"
        assert kinds[("car", name)] == "input"
    for name in ["control.law", "control.semiActive", "control.skyhookDamping",
                 "control.groundhookDamping", "control.minDamping", "control.maxDamping"]:
        assert kinds[("controller", name)] == "parameter"

    wires = {(c.startElement, c.startConnector, c.endElement, c.endConnector)
             for c in system.connections}
    assert wires == ({("car", v, "controller", v) for v in VELOCITIES}
                     | {("controller", f, "car", f) for f in FORCES})

    assert components["car"].parameterBindings == []
    [binding] = components["controller"].parameterBindings
    assert binding.source is None  # inline
    [parameter_set] = binding.parameterValues
    values = {p.name: (p.type, p.value) for p in parameter_set.parameters}
    assert values == {"control.law": ("Integer", "2"),  # skyhook
                      "control.semiActive": ("Boolean", "false")}

    assert {"m/s", "N", "N.s/m"} <= {u.name for u in ssd.units}


def typed(parameter):
    """A parameter value as fmpy's set_value needs it: it sets a Boolean to `value != 0.0`,
    so the string "false" would become true."""
    if parameter.type == "Boolean":
        return parameter.value in ("true", "1")
    if parameter.type == "Integer":
        return int(parameter.value)
    return float(parameter.value)


def bindings_of(ssd):
    """The SSD's component-level bindings as the one ParameterSet simulate_ssp takes (it
    ignores ParameterBindings itself): names prefixed with the component's name."""
    parameters = []
    for component in ssd.system.elements:
        for binding in component.parameterBindings:
            for parameter_set in binding.parameterValues:
                for p in parameter_set.parameters:
                    parameters.append(Parameter(name=f"{component.name}.{p.name}",
                                                type=p.type, value=typed(p)))
    return ParameterSet(name="bindings", parameters=parameters)


def test_fmpy_runs_the_closed_loop_for_5_s_at_1_ms(ssp_path, controller_fmu_path):
    if controller_fmu_path is None:
        pytest.skip("SuspensionController.fmu is not built yet; this test runs once it is "
                    "(path in HALFCAR_CONTROLLER_FMU)")
    ssd = read_ssd(ssp_path)
    parameter_set = bindings_of(ssd)
    assert {p.name: p.value for p in parameter_set.parameters} == {
        "controller.control.law": 2, "controller.control.semiActive": False}

    result = simulate_ssp(ssp_path, start_time=0.0, stop_time=5.0, step_size=1e-3,
                          parameter_set=parameter_set)

    # fmpy accumulates time += step, so the count may be off by one.
    assert abs(len(result) - 5000) <= 1
    assert result["time"][0] == 0.0
    for name in result.dtype.names:
        assert np.all(np.isfinite(result[name])), name

    for name in VELOCITIES + FORCES:
        assert f"car.{name}" in result.dtype.names
        assert f"controller.{name}" in result.dtype.names
    # The loop is closed: what one side puts out, the other receives.
    for v in VELOCITIES:
        np.testing.assert_array_equal(result[f"controller.{v}"], result[f"car.{v}"])
    for f in FORCES:
        np.testing.assert_array_equal(result[f"car.{f}"], result[f"controller.{f}"])

    # The binding reached the controller: skyhook, fully active (F = -c_sky * v_body).
    # In fmpy's master the controller steps on the velocities of the previous row.
    for axle in ["front", "rear"]:
        v = result[f"controller.{axle}.bodyVelocity"]
        force = result[f"controller.{axle}.actuatorForce"]
        assert np.max(np.abs(v)) > 0.0, "the road moves the body"
        np.testing.assert_allclose(force[1:], -SKYHOOK_DAMPING * v[:-1], rtol=1e-9,
                                   atol=1e-9 * SKYHOOK_DAMPING * np.max(np.abs(v)))


def assert_skyhook_law(result, damping):
    """In fmpy's master every FMU steps on the values of the previous row, so the force of a
    row is the skyhook law F = -c_sky * v_b of the car's body velocity one row before."""
    for axle in ["front", "rear"]:
        v = result[f"car.{axle}.bodyVelocity"]
        force = result[f"controller.{axle}.actuatorForce"]
        assert np.max(np.abs(v)) > 0.0, "the road moves the body"
        assert np.min(np.abs(force[1:])) > 0.0, f"{axle}: a row without force"
        np.testing.assert_allclose(force[1:], -damping * v[:-1], rtol=1e-9,
                                   atol=1e-9 * damping * np.max(np.abs(v)))
        np.testing.assert_array_equal(result[f"car.{axle}.actuatorForce"], force)


def test_simulate_ssp_with_the_path_alone_runs_the_skyhook_loop(ssp_path, reference_binary):
    # As the README calls it: fmpy applies no ParameterBindings and reads no
    # DefaultExperiment, so this is every FMU at its start values, 0 to 1 s at 10 ms.
    result = simulate_ssp(ssp_path)
    assert len(result) == 100 and result["time"][0] == 0.0
    for name in result.dtype.names:
        assert np.all(np.isfinite(result[name])), name
    # The law of the core's defaults, read from the command line rather than the FMU.
    parameters = json.loads(subprocess.run([reference_binary, "params", "--json"], check=True,
                                           capture_output=True, text=True).stdout)
    damping = next(p["value"] for p in parameters["parameters"]
                   if p["key"] == "control.skyhookDamping")
    assert damping == SKYHOOK_DAMPING
    assert_skyhook_law(result, damping)


def test_applying_the_bindings_changes_nothing(ssp_path):
    """A master that applies the SSD's bindings (as OMSimulator does) runs the same loop as
    one that ignores them (fmpy): the bindings are the carried controller's start values."""
    ignored = simulate_ssp(ssp_path, stop_time=0.5, step_size=1e-3)
    applied = simulate_ssp(ssp_path, stop_time=0.5, step_size=1e-3,
                           parameter_set=bindings_of(read_ssd(ssp_path)))
    assert ignored.dtype == applied.dtype
    for name in ignored.dtype.names:
        np.testing.assert_array_equal(applied[name], ignored[name], err_msg=name)
    assert_skyhook_law(ignored, SKYHOOK_DAMPING)
