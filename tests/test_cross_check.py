"""The FMI Cross-Check bundle of `cargo xtask cross-check` (path in HALFCAR_CROSS_CHECK):
fmpy's validation of a vendor repository finds no problem, and fmpy simulating each FMU
with its `_ref.opt` (and `_in.csv` where there is one) reproduces its `_ref.csv`, the
core's numbers, within the cross-check's band and, for co-simulation, to rounding."""

import glob
import os

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.cross_check import validate_result
from fmpy.cross_check.validate_vendor_repo import read_csv, validate_repo
from fmpy.util import read_ref_opt_file

# fmpy's band check imports scipy.ndimage.filters, deprecated in SciPy 1.x: not ours.
pytestmark = pytest.mark.filterwarnings("ignore::DeprecationWarning:fmpy.cross_check")

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


@pytest.fixture(scope="session")
def bundle():
    path = os.environ.get("HALFCAR_CROSS_CHECK", os.path.join(ROOT, "target", "cross-check"))
    if not os.path.isdir(path):
        pytest.fail(f"{path} does not exist: run the tests with `cargo xtask test` (it "
                    f"writes the bundle and sets HALFCAR_CROSS_CHECK)")
    return path


def model_folders(bundle):
    return sorted(glob.glob(os.path.join(bundle, "fmus", "2.0", "*", "*", "HalfCar", "*", "*")))


def test_the_vendor_repository_validates(bundle):
    fmu_count, result_count, problems = validate_repo(bundle)
    assert problems == []
    folders = model_folders(bundle)
    assert fmu_count == len(folders) and result_count == 0
    layout = {tuple(f.split(os.sep)[-6:-3]) for f in folders}
    assert layout == {("2.0", i, p) for i in ("cs", "me") for p in ("linux64", "win64")}


def test_every_folder_holds_the_files_the_rules_ask_for(bundle):
    for folder in model_folders(bundle):
        model = os.path.basename(folder)
        names = set(os.listdir(folder))
        assert {f"{model}.fmu", f"{model}_ref.csv", f"{model}_ref.opt", f"{model}_cmp.csv",
                "ReadMe.txt"} <= names, folder
        with open(os.path.join(folder, f"{model}_ref.csv")) as f:
            header = f.readline().strip().split(",")
        with open(os.path.join(folder, f"{model}_cmp.csv")) as f:
            compared = [line.strip() for line in f if line.strip()]
        assert header[0] == '"time"' and header[1:] == compared
        assert len(compared) <= 10  # the rules' recommendation


@pytest.mark.parametrize("interface", ["cs", "me"])
def test_fmpy_reproduces_each_reference(bundle, interface):
    folders = [f for f in model_folders(bundle)
               if f.split(os.sep)[-5] == interface and f.split(os.sep)[-4] == "linux64"]
    assert folders
    for folder in folders:
        model = os.path.basename(folder)
        options = read_ref_opt_file(os.path.join(folder, f"{model}_ref.opt"))
        reference = read_csv(os.path.join(folder, f"{model}_ref.csv"))
        inputs = os.path.join(folder, f"{model}_in.csv")
        result = simulate_fmu(
            os.path.join(folder, f"{model}.fmu"),
            fmi_type="CoSimulation" if interface == "cs" else "ModelExchange",
            start_time=options["StartTime"], stop_time=options["StopTime"],
            step_size=options["StepSize"], relative_tolerance=options["RelTol"],
            output_interval=options["OutputIntervalLength"],
            input=read_csv(inputs) if os.path.exists(inputs) else None,
            output=list(reference.dtype.names[1:]))
        problem = validate_result(result=result, reference=reference,
                                  t_start=options["StartTime"], t_stop=options["StopTime"])
        assert problem is None, f"{folder}: {problem}"
        assert np.allclose(result["time"], reference["time"], rtol=0, atol=1e-9)
        for name in reference.dtype.names[1:]:
            peak = np.max(np.abs(reference[name]))
            error = np.max(np.abs(result[name] - reference[name])) / peak
            # Co-simulation steps exactly (seen: 0); model exchange is as good as CVode at
            # RelTol across the road's kinks every sample (seen: 3e-5 of the peak).
            assert error <= (1e-12 if interface == "cs" else 1e-4), f"{folder}: {name} {error:.3g}"
