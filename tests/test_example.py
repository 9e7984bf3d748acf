"""examples/active-suspension/ride.py, run as its README names it, on the built FMUs: it
finds what skyhook is for (less body acceleration than the passive car), writes its CSV
into a folder it creates, and refuses what it cannot run in one line."""

import os
import re
import shlex
import subprocess
import sys

import pytest

from conftest import ROOT

EXAMPLE = os.path.join(ROOT, "examples", "active-suspension")


def readme_command():
    """The command line of the example's README that runs ride.py, as words."""
    with open(os.path.join(EXAMPLE, "README.md"), encoding="utf-8") as f:
        blocks = re.findall(r"```sh\n(.*?)```", f.read(), re.S)
    lines = [line.split("#")[0].strip() for block in blocks for line in block.splitlines()]
    [command] = [line for line in lines if "ride.py" in line]
    return shlex.split(command)


def run_example(arguments, fmu_path, **kwargs):
    # The README runs it from the workspace root after `cargo xtask fmu`, which writes the
    # FMUs into <target dir>/fmu: CARGO_TARGET_DIR says where that is.
    env = {**os.environ, "CARGO_TARGET_DIR": os.path.dirname(os.path.dirname(fmu_path))}
    return subprocess.run([sys.executable, *arguments], cwd=ROOT, env=env,
                          capture_output=True, text=True, **kwargs)


def test_the_readme_command_prints_the_ride_table_into_a_new_folder(fmu_path,
                                                                     controller_fmu_path,
                                                                     tmp_path):
    if controller_fmu_path is None:
        pytest.skip("SuspensionController.fmu is not built")
    python, script, *arguments = readme_command()
    assert python == "tests/.venv/bin/python" and script == \
        "examples/active-suspension/ride.py", "the README's command changed: update this test"
    assert arguments[:1] == ["--out"], arguments
    out = tmp_path / "not" / "yet" / "there"
    arguments[1] = str(out)
    run = run_example([script, *arguments], fmu_path)
    assert run.returncode == 0, run.stderr
    for name in ["passive.csv", "active_skyhook.csv", "semi-active_skyhook.csv"]:
        assert (out / name).stat().st_size > 1000, name
    row = next(line for line in run.stdout.splitlines() if line.startswith("a_w"))
    passive, active, semi_active = (float(v) for v in row.split()[-3:])
    assert active < passive and semi_active < passive, row


@pytest.mark.parametrize("arguments, message", [
    (["--fmus", "{tmp}"], "no HalfCar.fmu or SuspensionController.fmu in {tmp}: build the FMUs "
                          "with `cargo xtask fmu`, or name their folder with --fmus"),
    (["--out", "{tmp}/file"], "--out {tmp}/file: cannot create the folder"),
    (["--duration", "1"], "--duration 1: must be a finite time above 2 s"),
    (["--duration", "inf"], "--duration inf: must be a finite time above 2 s"),
], ids=["no FMUs in --fmus", "--out is a file", "--duration too short", "--duration inf"])
def test_what_the_example_cannot_run_is_one_line_naming_it(fmu_path, tmp_path, arguments,
                                                           message):
    (tmp_path / "file").write_text("a file, not a folder")
    arguments = [a.replace("{tmp}", str(tmp_path)) for a in arguments]
    run = run_example(["examples/active-suspension/ride.py", *arguments], fmu_path,
                      timeout=60)
    assert run.returncode == 2, run.stderr
    assert "Traceback" not in run.stderr
    assert message.replace("{tmp}", str(tmp_path)) in run.stderr.splitlines()[-1], run.stderr
