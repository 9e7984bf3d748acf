"""Every Python program that the README, fmu/README.md or an example's README names is run by
a test as a user runs it: a script the documents point users to must not rot unseen."""

import glob
import os
import re

from conftest import ROOT

DOCUMENTS = ["README.md", "fmu/README.md", *sorted(
    os.path.relpath(p, ROOT) for p in glob.glob(os.path.join(ROOT, "examples", "*", "README.md")))]


def named_programs():
    """(document, path) of every .py file a document names that is a program (it runs
    something under `if __name__ == "__main__"`), the path relative to the root."""
    found = set()
    for document in DOCUMENTS:
        with open(os.path.join(ROOT, document), encoding="utf-8") as f:
            text = f.read()
        folder = os.path.dirname(document)
        for name in set(re.findall(r"[\w./-]+\.py\b", text)):
            for candidate in (name, os.path.join(folder, name)):
                path = os.path.normpath(os.path.join(ROOT, candidate))
                if os.path.isfile(path):
                    with open(path, encoding="utf-8") as f:
                        if '__name__ == "__main__"' in f.read():
                            found.add((document, os.path.relpath(path, ROOT)))
                    break
    return sorted(found)


def test_the_documents_name_the_programs_this_test_knows():
    # If this fails, the documents name a new script (or dropped one): give it a test that
    # runs it and add it here.
    assert {path for _, path in named_programs()} == {
        "tests/compare_scipy.py", "examples/active-suspension/ride.py"}


def test_every_named_program_is_run_by_a_test():
    tests = {}
    for path in glob.glob(os.path.join(ROOT, "tests", "test_*.py")):
        if os.path.basename(path) != os.path.basename(__file__):
            with open(path, encoding="utf-8") as f:
                tests[os.path.basename(path)] = f.read()
    for document, program in named_programs():
        runners = [name for name, text in tests.items()
                   if program in text and "subprocess.run" in text]
        assert runners, f"{document} names {program}, which no test runs"
