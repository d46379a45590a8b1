"""The Dask recipe of README with a real `dask.distributed.LocalCluster` of two worker
processes: runs submitted one by one (each `Run` comes back pickled), and a sweep's shards
computed by the workers and merged where the client runs. Skipped without dask.distributed."""

import tempfile

import pytest

import plate_impact


def test_local_cluster_runs_and_shards_as_readme_shows():
    distributed = pytest.importorskip("dask.distributed")
    speeds = [2.0, 6.0]
    # processes=True (the default): the workers are other processes, so every argument and
    # result crosses a pickle, as on a cluster. One thread each keeps the two within 2 cores.
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        futures = [client.submit(plate_impact.run, alpha_deg=8.6, v_m_s=v, modes=2, pure=False)
                   for v in speeds]
        runs = client.gather(futures)
        with tempfile.TemporaryDirectory() as d:
            n = 2
            shards = client.map(plate_impact.sweep_shard, ["ci-small"] * n,
                                [f"{k}/{n}" for k in range(1, n + 1)], [d] * n, threads=1)
            merged = plate_impact.merge(client.gather(shards))
    for v, r in zip(speeds, runs):
        assert r.to_json() == plate_impact.run(alpha_deg=8.6, v_m_s=v, modes=2).to_json()
    assert merged.to_json() == plate_impact.sweep("ci-small").to_json()
