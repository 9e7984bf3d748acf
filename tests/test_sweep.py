"""`halfcar sweep --shard` under a batch engine: the README's Dask example (a LocalCluster
whose tasks run shards through the `halfcar` binary, path in HALFCAR_BIN) is run as
written, and the merged shards must equal the single run byte for byte."""

import os
import re
import subprocess

from conftest import ROOT


def readme_dask_example():
    """The Python block of README.md that starts a LocalCluster."""
    with open(os.path.join(ROOT, "README.md"), encoding="utf-8") as f:
        readme = f.read()
    blocks = [b for b in re.findall(r"```python\n(.*?)```", readme, re.S) if "LocalCluster" in b]
    assert len(blocks) == 1, f"{len(blocks)} Dask examples in README.md"
    return blocks[0]


def test_the_readme_dask_example_merges_shards_into_the_single_run(reference_binary, tmp_path,
                                                                    monkeypatch):
    monkeypatch.setenv("HALFCAR_BIN", reference_binary)
    monkeypatch.chdir(tmp_path)
    namespace = {"__name__": "__main__"}
    exec(compile(readme_dask_example(), "README.md (Dask example)", "exec"), namespace)
    merged = (tmp_path / "study.csv").read_text()
    single = subprocess.run([reference_binary, "sweep", *namespace["STUDY"], "--csv"],
                            capture_output=True, text=True, check=True).stdout
    assert merged == single
    lines = single.splitlines()
    assert len(lines) == 1 + 26 * 26
    assert [line.split(",", 1)[0] for line in lines[1:]] == [str(i) for i in range(26 * 26)]
    # Each shard was its own slice: a merge of fewer shards would miss rows.
    assert namespace["SHARDS"] > 1
