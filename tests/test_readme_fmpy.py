"""The fmpy example of README.md and fmu/README.md ("fmpy in ten lines"), run as a user runs
it: saved as a script and started with python from a folder where `target/fmu/HalfCar.fmu`
is the built FMU. Its plot_result (fmpy's `plot` extra, plotly) opens the figure in the
browser named by BROWSER: here a stand-in that fetches the page from plotly's one-shot local
server into a file, so that the test sees what a browser would show."""

import math
import os
import re
import stat
import subprocess
import sys
import time

import pytest

from conftest import ROOT

SIGNALS = ["body.bounce", "body.pitch", "body.bounceAcceleration", "front.tireForce"]

# Called by Python's webbrowser as `browser URL`: it must return at once (plotly starts
# serving the page only after the browser call returns), so the fetch runs in a child.
BROWSER = """#!{python}
import os, sys, urllib.request
if os.fork() == 0:
    page = urllib.request.urlopen(sys.argv[1], timeout=60).read()
    with open({page!r} + ".part", "wb") as f:
        f.write(page)
    os.rename({page!r} + ".part", {page!r})
"""


def fmpy_example(document):
    with open(os.path.join(ROOT, document), encoding="utf-8") as f:
        blocks = re.findall(r"```python\n(.*?)```", f.read(), re.S)
    found = [b for b in blocks if "simulate_fmu(" in b]
    assert len(found) == 1, f"{len(found)} fmpy examples in {document}"
    return found[0]


def test_both_documents_show_the_same_example():
    assert fmpy_example("README.md") == fmpy_example("fmu/README.md")


@pytest.mark.parametrize("document", ["README.md", "fmu/README.md"])
def test_the_fmpy_example_prints_the_body_acceleration_and_plots_the_signals(document,
                                                                             fmu_path,
                                                                             tmp_path):
    script = tmp_path / "example.py"
    script.write_text(fmpy_example(document), encoding="utf-8")
    (tmp_path / "target" / "fmu").mkdir(parents=True)
    (tmp_path / "target" / "fmu" / "HalfCar.fmu").symlink_to(fmu_path)
    page = tmp_path / "shown.html"
    browser = tmp_path / "browser"
    browser.write_text(BROWSER.format(python=sys.executable, page=str(page)))
    browser.chmod(browser.stat().st_mode | stat.S_IXUSR)
    env = {k: v for k, v in os.environ.items() if k != "PLOTLY_RENDERER"}
    run = subprocess.run([sys.executable, str(script)], cwd=tmp_path,
                         env={**env, "BROWSER": str(browser)},
                         capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stderr
    match = re.fullmatch(r"RMS body acceleration: (\S+) m/s2\n", run.stdout)
    assert match, run.stdout
    # A class D road at 25 m/s shakes the body: well above 0, a finite figure.
    rms = float(match.group(1))
    assert math.isfinite(rms) and rms > 0.1, rms
    # plotly served the page before the script ended; the stand-in may still be writing it.
    deadline = time.monotonic() + 30
    while not page.exists() and time.monotonic() < deadline:
        time.sleep(0.05)
    html = page.read_text(encoding="utf-8")
    assert "Plotly.newPlot" in html
    for name in SIGNALS:
        assert f'"{name}"' in html, name
