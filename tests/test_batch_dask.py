"""Chunks on dask.distributed give the same bits as chunks run in this process."""
from __future__ import annotations

import json
import os

from pathlib import Path

import dask.distributed as distributed
import numpy as np

from blocks.batch.batch import PartStore, run_sweep
from blocks.batch.variants import SweepSpec, parse_arg
from blocks.core.load.loader import load


NOISY = (Path(__file__).parent / "data" / "noisy_dive.yaml").read_text()


def parts(out):
    plan = json.loads((out / "noisy_dive_sweep.parts" / "plan.json").read_text())
    store = PartStore(out, "noisy_dive", plan["fingerprint"])
    return [store.load(i) for i in sorted(store.done())]


def same_bits(here, there, out_here, out_there):
    for name in here.metrics:
        assert here.metrics[name].tobytes() == there.metrics[name].tobytes(), name
    for key in here.band:
        assert np.asarray(here.band[key]).tobytes() == np.asarray(there.band[key]).tobytes()
    for a, b in zip(parts(out_here), parts(out_there), strict=True):
        assert a.keys() == b.keys()
        for key in a:
            assert a[key].tobytes() == b[key].tobytes(), key
    assert ((out_here / "noisy_dive_sweep.csv").read_bytes()
            == (out_there / "noisy_dive_sweep.csv").read_bytes())


def test_local_cluster_of_two_processes_is_bit_identical_to_in_process(tmp_path):
    path = tmp_path / "noisy_dive.yaml"
    path.write_text(NOISY)
    df = load(path)
    spec = SweepSpec(axes=[parse_arg("k.k=0.2:0.6:3"), parse_arg("plant.k_Mq=uniform(0.8,1.2)")],
                     samples=4)
    here = run_sweep(df, spec, tmp_path / "none", scheduler="none", chunk=3, plot=False)
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                       dashboard_address=None, silence_logs=40)
    try:
        with distributed.Client(cluster) as client:
            pids = set(client.run(os.getpid).values())
        remote = run_sweep(df, spec, tmp_path / "dask", scheduler=cluster.scheduler_address,
                           chunk=3, plot=False)
    finally:
        cluster.close()
    assert len(pids) == 2 and os.getpid() not in pids
    assert remote.scheduler.startswith("tcp://") and len(remote.ran) == 4
    same_bits(here, remote, tmp_path / "none", tmp_path / "dask")
    # --scheduler local: divesim's own LocalCluster
    local = run_sweep(df, spec, tmp_path / "local", scheduler="local", workers=2, chunk=3,
                      plot=False)
    assert local.scheduler == "local" and len(local.ran) == 4
    same_bits(here, local, tmp_path / "none", tmp_path / "local")
