#!/usr/bin/python3
"""Seed statistics of whole FIRE runs for the three mixtures of issue 10.

Runs `BIJAM run --backend fire` for every (mixture, seed), prints one line per
run and, per mixture, the mean phi_J1 and phi_J2 with their standard errors,
the distribution of the transition count, the mean force evaluations and the
mean CPU time (this process's children, so the figure holds on a shared
machine). With --compare FILE (a TSV written by --tsv of another binary) it also
prints the difference of the means in units of their combined standard error:
the check that a speed change leaves the phi_J distribution alone.

  bench/fire_seed_stats.py BIJAM [-N 1000] [--seeds 1-10] [--mixtures all]
                           [--tsv OUT.tsv] [--compare BASE.tsv] [-- extra run options]
"""
import argparse
import json
import math
import os
import resource
import subprocess
import sys
import tempfile

MIXTURES = {
    "d0.15x0.1": ["--delta", "0.15", "--xs", "0.1"],
    "d0.5x0.5": ["--delta", "0.5", "--xs", "0.5"],
    "50:50": ["--delta", "0.714285714", "--fn", "0.5"],
}


def seed_list(text):
    seeds = []
    for part in text.split(","):
        lo, _, hi = part.partition("-")
        seeds.extend(range(int(lo), int(hi or lo) + 1))
    return seeds


def children_cpu():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def mean_se(xs):
    if not xs:
        return float("nan"), float("nan")
    m = sum(xs) / len(xs)
    if len(xs) < 2:
        return m, float("nan")
    var = sum((x - m) ** 2 for x in xs) / (len(xs) - 1)
    return m, math.sqrt(var / len(xs))


def run_one(bijam, mixture, seed, n, extra, workdir):
    out = os.path.join(workdir, "run.h5")
    cmd = [bijam, "run", "--backend", "fire", *MIXTURES[mixture], "-N", str(n), "--seed",
           str(seed), "--json", "-o", out, "--force", *extra]
    c0 = children_cpu()
    done = subprocess.run(cmd, capture_output=True, text=True)
    cpu = children_cpu() - c0
    if done.returncode != 0:
        sys.exit(f"{' '.join(cmd)} failed: {done.stderr.strip()}")
    j = json.loads(done.stdout)
    return {"mixture": mixture, "seed": seed, "transitions": j["transitions"],
            "phi_J1": j.get("phi_J1") or float("nan"), "phi_J2": j.get("phi_J2") or float("nan"),
            "evals": j["force_evaluations"], "cpu": cpu}


def read_tsv(path):
    rows = []
    with open(path) as f:
        header = f.readline().split()
        for line in f:
            v = dict(zip(header, line.split()))
            rows.append({"mixture": v["mixture"], "seed": int(v["seed"]),
                         "transitions": int(v["transitions"]), "phi_J1": float(v["phi_J1"]),
                         "phi_J2": float(v["phi_J2"]), "evals": int(v["evals"]),
                         "cpu": float(v["cpu"])})
    return rows


def summary(rows):
    j1 = [r["phi_J1"] for r in rows if r["transitions"] > 0]
    j2 = [r["phi_J2"] for r in rows if r["transitions"] == 2]
    counts = {k: sum(1 for r in rows if r["transitions"] == k) for k in (0, 1, 2)}
    return {"j1": mean_se(j1), "j2": mean_se(j2), "counts": counts,
            "evals": sum(r["evals"] for r in rows) / len(rows),
            "cpu": sum(r["cpu"] for r in rows) / len(rows), "runs": len(rows)}


def z(a, b):
    se = math.hypot(a[1], b[1])
    return (a[0] - b[0]) / se if se > 0 else float("nan")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("bijam")
    ap.add_argument("-N", type=int, default=1000)
    ap.add_argument("--seeds", default="1-10")
    ap.add_argument("--mixtures", default="all")
    ap.add_argument("--tsv")
    ap.add_argument("--compare")
    # The run options after "--" are passed on; argparse refuses them as positionals.
    argv = sys.argv[1:]
    extra = argv[argv.index("--") + 1:] if "--" in argv else []
    a = ap.parse_args(argv[:argv.index("--")] if "--" in argv else argv)
    a.extra = extra
    mixtures = list(MIXTURES) if a.mixtures == "all" else a.mixtures.split(",")
    rows = []
    print(f"{'mixture':10} {'seed':>4} {'tr':>2} {'phi_J1':>10} {'phi_J2':>10} {'evals':>8} "
          f"{'cpu_s':>6}", flush=True)
    with tempfile.TemporaryDirectory() as workdir:
        for m in mixtures:
            for s in seed_list(a.seeds):
                r = run_one(a.bijam, m, s, a.N, a.extra, workdir)
                rows.append(r)
                print(f"{m:10} {s:4d} {r['transitions']:2d} {r['phi_J1']:10.6f} "
                      f"{r['phi_J2']:10.6f} {r['evals']:8d} {r['cpu']:6.2f}", flush=True)
    if a.tsv:
        with open(a.tsv, "w") as f:
            f.write("mixture seed transitions phi_J1 phi_J2 evals cpu\n")
            for r in rows:
                f.write(f"{r['mixture']} {r['seed']} {r['transitions']} {r['phi_J1']!r} "
                        f"{r['phi_J2']!r} {r['evals']} {r['cpu']:.3f}\n")
    base = read_tsv(a.compare) if a.compare else []
    for m in mixtures:
        s = summary([r for r in rows if r["mixture"] == m])
        c = s["counts"]
        print(f"{m:10} phi_J1 {s['j1'][0]:.5f} ± {s['j1'][1]:.5f}  phi_J2 {s['j2'][0]:.5f} ± "
              f"{s['j2'][1]:.5f}  counts 0/1/2 {c[0]}/{c[1]}/{c[2]}  evals {s['evals']:.0f}  "
              f"cpu {s['cpu']:.2f} s")
        mine = [r for r in base if r["mixture"] == m]
        if mine:
            b = summary(mine)
            bc = b["counts"]
            print(f"{'':10} base   {b['j1'][0]:.5f} ± {b['j1'][1]:.5f}  phi_J2 {b['j2'][0]:.5f} ± "
                  f"{b['j2'][1]:.5f}  counts 0/1/2 {bc[0]}/{bc[1]}/{bc[2]}  evals "
                  f"{b['evals']:.0f}  cpu {b['cpu']:.2f} s")
            print(f"{'':10} diff   phi_J1 {s['j1'][0] - b['j1'][0]:+.5f} ({z(s['j1'], b['j1']):+.2f} "
                  f"SE)  phi_J2 {s['j2'][0] - b['j2'][0]:+.5f} ({z(s['j2'], b['j2']):+.2f} SE)  "
                  f"evals x{s['evals'] / b['evals']:.2f}  cpu x{s['cpu'] / b['cpu']:.2f}")


if __name__ == "__main__":
    main()
