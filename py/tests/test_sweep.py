"""`tugsim.sweep` against `tugsim sweep`: the same table run here in threads and on a real Dask
cluster (a LocalCluster of two worker processes on the loopback interface)."""

from __future__ import annotations

import pandas as pd
import pytest
import tugsim
from conftest import REPO, ROUND_TRIP

# Relative to the repository root (the tests' working directory, and the workers'): the errors
# in the table name the base file by this path on both sides.
SMALL = "py/tests/fixtures/small_sweep.toml"


@pytest.fixture(scope="module")
def cli_table(tmp_path_factory, tugsim_bin):
    import subprocess

    out = tmp_path_factory.mktemp("cli_sweep")
    subprocess.run([str(tugsim_bin), "sweep", SMALL, "--jobs", "2", "--out", str(out)], cwd=REPO, capture_output=True, check=False)
    text = (out / "sweep.csv").read_text()
    return text, pd.read_csv(out / "sweep.csv", **ROUND_TRIP)


def test_local_sweep_equals_the_cli(cli_table, tmp_path):
    text, expected = cli_table
    table = tugsim.sweep(SMALL, jobs=2, out=tmp_path / "local")
    pd.testing.assert_frame_equal(table, expected, check_exact=True)
    assert (tmp_path / "local" / "sweep.csv").read_text() == text
    assert table["error"].isna().tolist() == [True, False] * 3
    assert table["error"][1].endswith("escort_controller[0].max_lever: must be in [0, 1], got 1.5")


def test_dask_sweep_on_a_local_cluster_equals_the_cli(cli_table, tmp_path):
    distributed = pytest.importorskip("distributed")
    text, expected = cli_table
    with (
        distributed.LocalCluster(n_workers=2, processes=True, threads_per_worker=1, host="127.0.0.1", dashboard_address=None) as cluster,
        distributed.Client(cluster) as client,
    ):
        workers = set(client.scheduler_info()["workers"])
        assert len(workers) == 2 and all(w.startswith("tcp://127.0.0.1:") for w in workers)
        with distributed.get_task_stream(client) as stream:
            table = tugsim.sweep(SMALL, client=client, out=tmp_path / "dask")
    pd.testing.assert_frame_equal(table, expected, check_exact=True)
    assert (tmp_path / "dask" / "sweep.csv").read_text() == text
    # Each case ran as its own task, on the workers.
    tasks = [t for t in stream.data if str(t["key"]).startswith("_run_case")]
    assert len(tasks) == 6, stream.data
    assert {t["worker"] for t in tasks} <= workers
    for case in range(6):
        assert (tmp_path / "dask" / "cases" / f"{case:04d}" / "row.json").is_file()


def test_a_bad_sweep_file_raises_located(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text('[sweep]\nname = "x"\nkind = "scenario"\nbase = "nowhere.toml"\n[parameters]\n[outputs]\ncollect = []\n')
    with pytest.raises(tugsim.ScenarioError) as err:
        tugsim.sweep(bad)
    assert f"{bad}:4:" in str(err.value)
