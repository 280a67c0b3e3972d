#!/usr/bin/env python3
"""A trade study in Python: gimbal freedom × magnitude limit → largest gap and attitude σ.

    make python                                   # builds and installs the wheel in a venv
    target/python-venv/bin/python examples/python/trade_study.py --out trade
    # → trade.png and trade.svg; --small for a 3 × 2 grid (seconds); --workers N to spread the
    #   points over N local processes with Dask (the same code runs on a remote cluster:
    #   pass its scheduler address with --scheduler tcp://host:8786).

Every point is one `pads.trade` design point (`pads trade --vary … --metrics …` on the CLI);
the plot shows one line per magnitude limit. Runs headless (matplotlib's Agg backend).
"""

import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import pads  # noqa: E402

METRICS = ["max_gap_deg", "rss_mean_sigma_arcsec", "pass"]


def run(scenario, vary, workers=0, scheduler=None):
    """The study's result, serially or sharded over Dask workers (the same points either way)."""
    study = pads.trade(scenario, vary=vary, metrics=METRICS, points=[])  # the plan, no point
    n = int(np.prod(study["shape"]))
    if not workers and not scheduler:
        return pads.trade(scenario, vary=vary, metrics=METRICS)
    from distributed import Client, LocalCluster

    cluster = None if scheduler else LocalCluster(n_workers=workers, threads_per_worker=1)
    with Client(scheduler or cluster) as client:
        step = max(1, n // (4 * max(workers, 1)))
        shards = [range(s, min(n, s + step)) for s in range(0, n, step)]
        futures = client.map(
            lambda r: pads.trade(scenario, vary=vary, metrics=METRICS, points=r)["points"], shards
        )
        study["points"] = [p for part in client.gather(futures) for p in part]
    if cluster:
        cluster.close()
    return study


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--out", default="trade_study", help="output path without extension")
    ap.add_argument("--small", action="store_true", help="a 3 × 2 grid (seconds)")
    ap.add_argument("--workers", type=int, default=0, help="local Dask worker processes")
    ap.add_argument("--scheduler", help="address of a running Dask scheduler")
    args = ap.parse_args()

    scenario = {"orbit": {"preset": "geo"}}
    gimbals = "20,40,60" if args.small else "15:90:5"
    mags = [3.5, 4.0] if args.small else [3.0, 3.5, 4.0, 4.5]
    vary = {"tracker.mag_limit": mags, "tracker.gimbal_freedom_deg": gimbals}
    study = run(scenario, vary, args.workers, args.scheduler)

    mag_axis, gimbal_axis = study["axes"]
    x = np.asarray(gimbal_axis["values"], dtype=float)
    gap = pads.trade_grid(study, "max_gap_deg")
    sigma = pads.trade_grid(study, "rss_mean_sigma_arcsec")
    passes = pads.trade_grid(study, "pass")

    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 4), constrained_layout=True)
    for i, mag in enumerate(mag_axis["values"]):
        ax1.plot(x, gap[i], marker="o", label=f"mag ≤ {mag}")
        ax2.plot(x, sigma[i], marker="o", label=f"mag ≤ {mag}")
        ok = passes[i] == 1
        ax2.scatter(x[ok], sigma[i][ok], s=80, facecolors="none", edgecolors="green")
    ax1.set(xlabel=f"{gimbal_axis['label']} ({gimbal_axis['unit']})", ylabel="largest gap (deg)",
            title="Star availability")
    ax2.set(xlabel=f"{gimbal_axis['label']} ({gimbal_axis['unit']})", ylabel="RSS mean σ (arcsec)",
            title="Attitude σ (circled: budget met)", yscale="log")
    for ax in (ax1, ax2):
        ax.grid(True, alpha=0.3)
        ax.legend()
    fig.savefig(f"{args.out}.png", dpi=100)
    fig.savefig(f"{args.out}.svg")
    print(f"{len(study['points'])} design points → {args.out}.png, {args.out}.svg")


if __name__ == "__main__":
    main()
