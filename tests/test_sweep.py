"""`halfcar sweep --shard` under batch engines, as README.md shows it: its Dask example (a
LocalCluster whose tasks run shards through the `halfcar` binary, path in HALFCAR_BIN) run
as written, and its Slurm job array run task by task without Slurm. The merged shards must
equal the single run byte for byte."""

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


def readme_slurm_scripts():
    """The job-array script and the merge script of README.md."""
    with open(os.path.join(ROOT, "README.md"), encoding="utf-8") as f:
        readme = f.read()
    blocks = re.findall(r"```sh\n(.*?)```", readme, re.S)
    array = [b for b in blocks if "#SBATCH --array" in b]
    merge = [b for b in blocks if "shard-1.csv > study.csv" in b]
    assert len(array) == 1 and len(merge) == 1, "the Slurm example of README.md"
    return array[0], merge[0]


def test_the_readme_slurm_array_merges_shards_into_the_single_run(reference_binary, tmp_path):
    array, merge = readme_slurm_scripts()
    tasks = int(re.search(r"#SBATCH --array=1-(\d+)", array).group(1))
    # `halfcar` on the PATH, as on a cluster node; Slurm's variables as it sets them.
    bin_dir = tmp_path / "bin"
    bin_dir.mkdir()
    (bin_dir / "halfcar").symlink_to(reference_binary)
    env = {**os.environ, "PATH": f"{bin_dir}{os.pathsep}{os.environ['PATH']}",
           "SLURM_CPUS_PER_TASK": "2"}
    for task in range(1, tasks + 1):
        subprocess.run(["bash", "-c", array], cwd=tmp_path, check=True,
                       env={**env, "SLURM_ARRAY_TASK_ID": str(task)})
    subprocess.run(["bash", "-c", merge], cwd=tmp_path, check=True, env=env)
    merged = (tmp_path / "study.csv").read_text()
    study = re.search(r"halfcar sweep (.*?) \\\n\s+--csv", array, re.S).group(1).split()
    single = subprocess.run([reference_binary, "sweep", *study, "--csv"],
                            capture_output=True, text=True, check=True).stdout
    assert merged == single
    assert len(single.splitlines()) == 1 + 100 * 100
