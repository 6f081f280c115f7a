"""Benchmark: the cost of the placement certificates per sensor count, on one core.

For r = 5, 12, 20 and both ensembles (training ``ensemble.nc``, held-out
``ensemble_test.nc``) it times each relaxation bound (``stochgram.placement.relax``:
working set, NumPy certificates) and the per-build kappa bounds
(``stochgram.placement.kappa``), on the node Gramians of the wing, and prints the bounds
with the working-set sizes. Building the node Gramians is timed separately. With
``--all`` it also times what an evaluation job does for its certificates, for every r of
the run: ``certify.certificates`` (all bounds on both ensembles, the rounding of each
relaxed design and the scoring of every design), on the stored node Gramians
(``results/placement/nodes/``) and the run's scored cases.

Run:  python benchmarks/certificates.py [results] [--all] [--json out.json]
"""

import os

for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(var, "1")

import argparse  # noqa: E402
import json  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

from stochgram.io import read_netcdf  # noqa: E402
from stochgram.models.wing.placement.certify import certificates  # noqa: E402
from stochgram.models.wing.placement.domain import PlacementProblem  # noqa: E402
from stochgram.placement.kappa import kappa_bounds  # noqa: E402
from stochgram.placement.relax import relax  # noqa: E402

OBJECTIVES = ("nu", "det_root", "log_det")
SENSORS = (5, 12, 20)


def timed(fn):
    t0 = time.perf_counter()
    out = fn()
    return out, time.perf_counter() - t0


def every_r(results: Path) -> list[dict]:
    """Seconds of ``certify.certificates`` per r of the run (what its evaluation job does)."""
    problems, nodes = {}, {}
    for name, stem in (("train", "ensemble"), ("test", "ensemble_test")):
        ens = read_netcdf(results / "wing" / f"{stem}.nc", ["xi_center", "xi_halfdiff"])
        problems[name] = PlacementProblem.from_ensemble(ens)
        W = read_netcdf(results / "placement" / "nodes" / f"{stem}.nc", ["W"])["W"]
        nodes[name] = problems[name].stored_node_gramians(W)
    rows = []
    sensors = sorted({int(f.name[1:].split("_")[0]) for f in results.glob("placement/r*_w*.json")})
    for r in sensors:
        cases = [
            json.loads(f.read_text()) for f in sorted(results.glob(f"placement/r{r}_w*.json"))
        ]
        table, sec = timed(lambda r=r, cases=cases: certificates(problems, r, cases, nodes))
        rows.append({"stage": "certificates", "r": r, "seconds": sec, "rows": len(table)})
        print(f"certificates r={r:2d}: {sec:6.2f} s ({len(table)} rows)")
    total = sum(x["seconds"] for x in rows)
    print(f"certificates of all {len(sensors)} r: {total:.1f} s")
    return rows


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("results", nargs="?", default="results", type=Path)
    ap.add_argument("--json", type=Path, help="also write the figures as JSON")
    ap.add_argument("--all", action="store_true", help="time the certificates of every r")
    args = ap.parse_args()
    rows = []
    if args.all:
        rows += every_r(args.results)
    for name, file in (("train", "ensemble.nc"), ("test", "ensemble_test.nc")):
        ens = read_netcdf(args.results / "wing" / file, variables=["xi_center", "xi_halfdiff"])
        Wn, t_nodes = timed(lambda ens=ens: PlacementProblem.from_ensemble(ens).node_gramians())
        print(f"{name}: node Gramians {Wn.shape} in {t_nodes:.2f} s")
        rows.append({"ensemble": name, "stage": "node_gramians", "seconds": t_nodes})
        for r in SENSORS:
            for obj in OBJECTIVES:
                res, sec = timed(lambda W=Wn, r=r, obj=obj: relax(W, r, obj))
                size = res["working_set"]
                rows.append(
                    {"ensemble": name, "stage": obj, "r": r, "seconds": sec, "bound": res["bound"]}
                )
                print(f"  r={r:2d} {obj:9s} {sec:7.3f} s  bound {res['bound']:.6g}  set {size}")
            kb, sec = timed(lambda W=Wn, r=r: kappa_bounds(W, r))
            rows.append(
                {"ensemble": name, "stage": "kappa", "r": r, "seconds": sec, "bound": kb.mean()}
            )
            print(f"  r={r:2d} {'kappa':9s} {sec:7.3f} s  mean bound {kb.mean():.6g}")
    total = sum(x["seconds"] for x in rows if x["stage"] != "certificates")
    print(f"total {total:.1f} s for {len(SENSORS)} sensor counts and both ensembles")
    if args.json:
        args.json.write_text(json.dumps(rows, indent=2))


if __name__ == "__main__":
    main()
