"""The Python package `pads` against the `pads` command line.

What is compared with what:
- each analysis (availability of two tracker kinds, covariance, budget, compare, simulate,
  trade) on the same scenario and options as the CLI: the result, its numpy arrays turned back
  into lists (`pads.to_json`), equals the CLI's JSON exactly — both are the same Rust code, so
  any difference (a default option, a conversion that loses a bit) is a defect; no tolerance;
- invalid input raises `pads.PadsError` carrying the field, value, allowed range and reason the
  CLI prints for it (every invalid field, in the same order);
- the histories are numpy arrays of the documented shapes;
- a trade grid sharded over a Dask LocalCluster of worker *processes* equals the serial grid
  exactly (each point is computed independently of which process or shard computes it);
- analyses release the GIL: another Python thread keeps running during one;
- examples/python/trade_study.py runs headless on a small grid and writes its PNG and SVG.

The CLI is `PADS_BIN` (default: target/debug/pads of the workspace, built by
scripts/test-python.sh).
"""

import json
import math
import os
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest

import pads

ROOT = Path(__file__).resolve().parents[3]
PADS_BIN = os.environ.get("PADS_BIN", str(ROOT / "target" / "debug" / "pads"))

#: A scenario off the defaults in several sections (the orbit, the tracker, the run).
SCENARIO = {
    "orbit": {"altitude_km": 1000.0},
    "tracker": {"mag_limit": 4.0, "gimbal_min_deg": -60.0, "gimbal_max_deg": 60.0},
    "filter": {"duration_s": 40000.0},
}
VARY = {"tracker.mag_limit": "3:4:0.5", "tracker.gimbal_max_deg": [30, 45, 60]}
METRICS = ["sightings_per_orbit", "max_gap_deg", "mean_sigma_arcsec", "pass"]


def cli(*args, scenario=None, expect_error=False):
    """Runs the CLI with `scenario` on standard input; its JSON output (or error document)."""
    text = "" if scenario is None else json.dumps(scenario)
    p = subprocess.run([PADS_BIN, *args], input=text.encode(), capture_output=True, check=False)
    if expect_error:
        assert p.returncode == 2, p.stderr.decode()
        return json.loads(p.stderr)
    assert p.returncode == 0, p.stderr.decode()
    return json.loads(p.stdout)


@pytest.mark.parametrize(
    "scenario", [None, SCENARIO, {"tracker": {"kind": "fixed_head"}}], ids=["default", "custom", "fixed_head"]
)
def test_availability_equals_cli(scenario):
    got = pads.availability(scenario)
    assert pads.to_json(got) == cli("availability", scenario=scenario)


def test_covariance_equals_cli_and_histories_are_arrays():
    got = pads.covariance(SCENARIO, dense_points=200)
    assert pads.to_json(got) == cli("covariance", "--dense-points", "200", scenario=SCENARIO)
    dense = got["dense"]
    assert isinstance(dense["t_s"], np.ndarray) and dense["t_s"].shape == (200,)
    assert dense["sigma_arcsec"].shape == (200, 3) and dense["sigma_arcsec"].dtype == np.float64
    assert got["mean_sigma_arcsec"].shape == (3,)


def test_covariance_default_options_equal_cli():
    assert pads.to_json(pads.covariance()) == cli("covariance")


def test_budget_equals_cli():
    assert pads.to_json(pads.budget(SCENARIO)) == cli("budget", scenario=SCENARIO)


def test_compare_equals_cli():
    assert pads.to_json(pads.compare(SCENARIO)) == cli("compare", scenario=SCENARIO)


def test_simulate_equals_cli():
    got = pads.simulate(SCENARIO, runs=3, seed=7)
    assert pads.to_json(got) == cli("simulate", "--runs", "3", "--seed", "7", scenario=SCENARIO)
    run = got["first_run"]
    n = run["t_s"].shape[0]
    assert n > 10 and run["error_arcsec"].shape == (n, 3) and run["post_update"].dtype == bool


def test_trade_equals_cli():
    got = pads.trade(SCENARIO, vary=VARY, metrics=METRICS)
    args = ["--vary", "tracker.mag_limit=3:4:0.5", "--vary", "tracker.gimbal_max_deg=30,45,60"]
    want = cli("trade", *args, "--metrics", ",".join(METRICS), scenario=SCENARIO)
    del want["timing"]
    assert got["shape"].tolist() == [3, 3]
    assert pads.to_json({k: v for k, v in got.items() if k != "shape"}) == want
    grid = pads.trade_grid(got, "mean_sigma_arcsec")
    assert grid.shape == (3, 3, 3)
    # Grid order: row-major, the last axis fastest (point 5 = mag 3.5, gimbal 60).
    assert grid[1, 2].tolist() == want["points"][5]["metrics"]["mean_sigma_arcsec"]


def test_trade_point_errors_are_points():
    # A gimbal_max below gimbal_min is invalid at that point only.
    got = pads.trade({"tracker": {"gimbal_min_deg": -40.0}}, vary={"tracker.gimbal_max_deg": [-50, 40]},
                     metrics=["max_gap_deg"])
    bad, good = got["points"]
    assert bad["error"]["field"] == "tracker.gimbal_max_deg" and "metrics" in good
    grid = pads.trade_grid(got, "max_gap_deg")
    assert math.isnan(grid[0]) and grid[1] == good["metrics"]["max_gap_deg"]


def test_user_catalog_equals_cli(tmp_path):
    """A user catalog (the shipped one to V = 5, written by `pads catalog` as CSV) given as text
    equals the CLI's --catalog-csv FILE; a bad row's error names its line and column."""
    csv = subprocess.run([PADS_BIN, "catalog", "--mag-limit", "5"], capture_output=True, check=True).stdout
    path = tmp_path / "user.csv"
    path.write_bytes(csv)
    scenario = {"catalog": "user", "tracker": {"mag_limit": 5.0}}
    got = pads.availability(scenario, catalog_csv=csv.decode())
    want = cli("availability", "--catalog-csv", str(path), scenario=scenario)
    assert len(got["sightings"]) > 100
    # The catalog's name is the file's stem on the CLI and "user" here; the rest is equal.
    got_json, want_json = pads.to_json(got), want
    assert got_json["catalog"].pop("name") == "user" and want_json["catalog"].pop("name") == "user"
    assert got_json == want_json
    bad = csv.decode().splitlines()
    bad[3] = bad[3].replace(bad[3].split(",")[2], "north", 1)
    with pytest.raises(pads.PadsError) as info:
        pads.availability(scenario, catalog_csv="\n".join(bad))
    assert info.value.kind == "catalog" and info.value.field.startswith("(catalog line 4)")


def test_errors_carry_the_field():
    bad = {"tracker": {"gimbal_max_deg": 500}, "orbit": {"altitude_km": -5}}
    with pytest.raises(pads.PadsError) as info:
        pads.covariance(bad)
    e = info.value
    want = cli("covariance", scenario=bad, expect_error=True)["error"]["details"]
    assert [x["field"] for x in e.errors] == [x["field"] for x in want]
    assert e.errors == want and e.kind == "validation"
    first = want[0]
    assert (e.field, e.value, e.allowed, e.reason) == (
        first["field"], first["value"], first["allowed"], first["reason"])
    assert {x["field"] for x in want} == {"tracker.gimbal_max_deg", "orbit.altitude_km"}
    assert isinstance(e, ValueError) and e.field in str(e)


def test_unknown_field_and_bad_arguments():
    with pytest.raises(pads.PadsError) as info:
        pads.availability({"tracker": {"gimbal_freedom": 10}})
    assert info.value.field == "tracker.gimbal_freedom" and info.value.reason.startswith("unknown field")
    with pytest.raises(pads.PadsError) as info:
        pads.trade({}, vary={"tracker.no_such_input": "1:2:1"})
    assert "vary" in info.value.field
    with pytest.raises(pads.PadsError) as info:
        pads.trade({}, vary={"tracker.mag_limit": "3:4:0.5"}, points=range(2, 9))
    assert info.value.field == "range"
    with pytest.raises(pads.PadsError) as info:
        pads.availability({"catalog": "user"})
    assert info.value.kind == "no_user_catalog" and info.value.field == "catalog"


def _shard(args):
    """One shard of a study, as a Dask task runs it in a worker process."""
    import pads as p

    scenario, vary, metrics, start, count = args
    return p.trade(scenario, vary=vary, metrics=metrics, points=range(start, start + count))["points"]


def test_trade_sharded_on_dask_processes_equals_serial():
    distributed = pytest.importorskip("distributed")
    serial = pads.trade(SCENARIO, vary=VARY, metrics=METRICS)
    n = len(serial["points"])
    shards = [(SCENARIO, VARY, METRICS, s, min(4, n - s)) for s in range(0, n, 4)]
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    ) as cluster, distributed.Client(cluster) as client:
        pids = set(client.run(os.getpid).values())
        assert len(pids) == 2 and os.getpid() not in pids
        parts = client.gather(client.map(_shard, shards))
    points = [p for part in parts for p in part]
    assert [p["index"] for p in points] == list(range(n))
    assert pads.to_json(points) == pads.to_json(serial["points"])
    for m in ("max_gap_deg", "mean_sigma_arcsec"):
        assert np.array_equal(pads.trade_grid(serial, m, points), pads.trade_grid(serial, m), equal_nan=True)


def test_analyses_release_the_gil():
    """While one thread runs an analysis, another runs Python: the largest pause of the second
    thread is a small part of the analysis (holding the GIL, it would be all of it)."""
    scenario = {"filter": {"duration_s": 150000.0}}
    done = {}

    def work():
        t0 = time.perf_counter()
        pads.simulate(scenario, runs=1)
        done["seconds"] = time.perf_counter() - t0

    t = threading.Thread(target=work)
    last = time.perf_counter()
    t.start()
    gap = 0.0
    while t.is_alive():
        now = time.perf_counter()
        gap = max(gap, now - last)
        last = now
    t.join()
    assert done["seconds"] > 0.05, done
    assert gap < 0.8 * done["seconds"], (gap, done)


def test_trade_study_example_runs(tmp_path):
    out = tmp_path / "trade"
    p = subprocess.run(
        [sys.executable, str(ROOT / "examples" / "python" / "trade_study.py"), "--small", "--out", str(out)],
        capture_output=True, check=False, env={**os.environ, "MPLBACKEND": "Agg"},
    )
    assert p.returncode == 0, p.stderr.decode()
    png = (out.with_suffix(".png")).read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 5000
    assert "<svg" in out.with_suffix(".svg").read_text()
