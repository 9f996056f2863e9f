#!/usr/bin/python3
"""Tables of docs/paper-comparison.md from the collected data (make.sh collect).

    summarise.py DATA_DIR            the summary in Markdown on stdout
    summarise.py table STUDY.h5      a convergence study's per-run table as CSV on stdout

DATA_DIR holds what make.sh collects: <name>-claims.json (bijam diagram --json),
<grid>.csv (bijam table --csv) and rate-*.csv (this script's `table`).
"""
import csv
import glob
import json
import math
import os
import sys

DIAGRAMS = [("dem5000", "DEM, paper damping, N = 5000"),
            ("fire5000-corner", "FIRE, N = 5000 (corner)"),
            ("fire1000", "FIRE, N = 1000 (equivalence grid)")]
GRIDS = ["paper-dem", "paper-dem-corner", "paper-dem-valley", "paper-fire-corner", "crosscheck-fire"]


def sign_test_p(plus, minus):
    """Exact two-sided sign test of `plus` against `minus` discordant pairs."""
    n = plus + minus
    if n == 0:
        return 1.0
    k = min(plus, minus)
    tail = sum(math.comb(n, i) for i in range(k + 1)) / 2 ** n
    return min(1.0, 2 * tail)


def convergence_table(path):
    import h5py  # python3-h5py, only for this subcommand
    with h5py.File(path, "r") as f:
        t = f["table"]
        names = [n for n in ("seed", "backend", "damping", "rate", "status", "transitions",
                             "phi_J1", "phi_J2", "n_L1", "n_S1", "n_S2", "wall_s") if n in t]
        cols = []
        for n in names:
            v = t[n][()]
            cols.append([x.decode() if isinstance(x, bytes) else x for x in v])
    w = csv.writer(sys.stdout)
    w.writerow(names)
    for row in zip(*cols):
        w.writerow(row)


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def number(x):
    try:
        v = float(x)
        return v if math.isfinite(v) else None
    except (TypeError, ValueError):
        return None


def claims_section(data):
    loaded = []
    for name, label in DIAGRAMS:
        path = os.path.join(data, f"{name}-claims.json")
        if os.path.exists(path):
            with open(path) as f:
                loaded.append((name, label, json.load(f)))
    if not loaded:
        return "No diagram collected yet.\n\n"
    s = "## The paper's claims\n\n| claim | the paper | " + " | ".join(l for _, l, _ in loaded)
    s += " |\n| --- | --- |" + " --- |" * len(loaded) + "\n"
    ids = [c["id"] for c in loaded[0][2]["paper_claims"]]
    for k, cid in enumerate(ids):
        statement = loaded[0][2]["paper_claims"][k]["statement"]
        cells = []
        for _, _, j in loaded:
            c = j["paper_claims"][k]
            cells.append(f"**{c['verdict']}**: {c['measured']}".replace("|", "\\|"))
        s += f"| `{cid}` | {statement} | " + " | ".join(cells) + " |\n"
    s += "\nThe operational tests (thresholds fixed before any data, `diagram/paper_claims.hpp`):\n\n"
    for c in loaded[0][2]["paper_claims"]:
        s += f"- `{c['id']}`: {c['test']}\n"
    s += "\n### Verdicts that change under the other definitions\n\n"
    for name, label, j in loaded:
        ch = j.get("claims_changed_by_definition", [])
        s += f"**{label}** ({len(ch)} change(s) over {', '.join(j.get('other_definitions', []))}):\n\n"
        if ch:
            s += "| claim | definition | verdict there | measured there | the runs' verdict |\n"
            s += "| --- | --- | --- | --- | --- |\n"
            for c in ch:
                s += (f"| `{c['id']}` | {c['definition']} | {c['verdict']} | "
                      f"{c['measured'].replace('|', '/')} | {c['runs_verdict']} |\n")
        s += "\n"
    for name, label, j in loaded:
        e = j.get("emerging_point")
        where = (f"(X_S*, delta*) = ({e['xs']:.3f} ± {e['xs_error']:.3f}, {e['delta']:.3f} ± "
                 f"{e['delta_error']:.3f})" if e else "none")
        s += f"- {label}: emerging point {where}\n"
    return s + "\n"


def paired_section(data):
    """DEM (paper damping) against FIRE at N = 5000 on the same disks: the corner points and
    seeds both sweeps hold."""
    dem_rows, fire_rows = [], []
    for g in ("paper-dem", "paper-dem-corner"):
        path = os.path.join(data, f"{g}.csv")
        if os.path.exists(path):
            dem_rows += read_csv(path)
    path = os.path.join(data, "paper-fire-corner.csv")
    if os.path.exists(path):
        fire_rows = read_csv(path)
    if not dem_rows or not fire_rows:
        return ""
    key = lambda r: (round(float(r["delta"]), 4), round(float(r["xs_requested"]), 4), r["seed"])
    fire = {key(r): r for r in fire_rows if r["status"] != "failed"}
    pairs = [(r, fire[key(r)]) for r in dem_rows if r["status"] != "failed" and key(r) in fire]
    if not pairs:
        return ""
    s = ("## DEM against FIRE at N = 5000, same disks\n\nEvery (delta, X_S, seed) both the DEM "
         "grid and the FIRE corner hold:\n\n| delta | X_S | seed | DEM transitions | FIRE "
         "transitions | phi_J1 DEM | phi_J1 FIRE | DEM - FIRE | n_S1 DEM | n_S1 FIRE |\n"
         "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n")
    diffs, dem_extra, fire_extra = [], 0, 0
    for d, f in sorted(pairs, key=lambda p: key(p[0])):
        a, b = number(d["phi_J1"]), number(f["phi_J1"])
        diffs.append(a - b)
        dem_extra += d["transitions"] == "2" and f["transitions"] == "1"
        fire_extra += d["transitions"] == "1" and f["transitions"] == "2"
        s += (f"| {d['delta']} | {d['xs_requested']} | {d['seed']} | {d['transitions']} | "
              f"{f['transitions']} | {a:.4f} | {b:.4f} | {a - b:+.4f} | {number(d['n_S1']):.2f} | "
              f"{number(f['n_S1']):.2f} |\n")
    m = sum(diffs) / len(diffs)
    sd = math.sqrt(sum((x - m) ** 2 for x in diffs) / (len(diffs) - 1)) if len(diffs) > 1 else 0.0
    s += (f"\n{len(pairs)} pairs: DEM - FIRE of phi_J1 {m:+.4f} ± {sd / math.sqrt(len(diffs)):.4f} "
          f"(standard error); counts differ at {dem_extra + fire_extra} ({dem_extra} DEM's extra "
          f"second transition, {fire_extra} FIRE's; sign test p = "
          f"{sign_test_p(dem_extra, fire_extra):.2g}).\n\n")
    return s


def cost_section(data):
    s = "## Cost\n\nCPU seconds per run (one core, the portable build, `wall_s` of each run):\n\n"
    s += "| grid | runs | mean s | median s | max s | total h |\n| --- | --- | --- | --- | --- | --- |\n"
    for g in GRIDS:
        path = os.path.join(data, f"{g}.csv")
        if not os.path.exists(path):
            continue
        w = sorted(v for v in (number(r.get("wall_s")) for r in read_csv(path)) if v is not None)
        if not w:
            continue
        s += (f"| {g} | {len(w)} | {sum(w) / len(w):.0f} | {w[len(w) // 2]:.0f} | {w[-1]:.0f} | "
              f"{sum(w) / 3600:.2f} |\n")
    return s + "\n"


def rate_section(data, pattern="rate-d*.csv", title="paper damping, N = 1000, seeds 1-8"):
    files = sorted(glob.glob(os.path.join(data, pattern)))
    if not files:
        return ""
    s = (f"## The rate study ({title})\n\n"
         "Seeds with two transitions at each rate, FIRE on the same disks, and phi_J1 as the mean "
         "± standard error over the seeds (DEM - FIRE paired by seed).\n\n"
         "| point | eps_dot t_c | two (DEM) | two (FIRE) | DEM : FIRE differing | phi_J1 DEM | "
         "DEM - FIRE |\n| --- | --- | --- | --- | --- | --- | --- |\n")
    pooled = {}
    for path in files:
        rows = read_csv(path)
        name = os.path.basename(path)[:-4].split("-", 1)[1]
        fire = {r["seed"]: r for r in rows if r["backend"] == "fire" and r["status"] != "failed"}
        fire_two = sum(r["transitions"] == "2" for r in fire.values())
        rates = sorted({float(r["rate"]) for r in rows if r["backend"] == "dem"}, reverse=True)
        for rate in rates:
            dem = [r for r in rows if r["backend"] == "dem" and r["status"] != "failed"
                   and float(r["rate"]) == rate]
            two = sum(r["transitions"] == "2" for r in dem)
            plus = sum(r["transitions"] == "2" and fire.get(r["seed"], {}).get("transitions") == "1"
                       for r in dem)
            minus = sum(r["transitions"] == "1" and fire.get(r["seed"], {}).get("transitions") == "2"
                        for r in dem)
            phi = [number(r["phi_J1"]) for r in dem if number(r["phi_J1"]) is not None]
            diff = [number(r["phi_J1"]) - number(fire[r["seed"]]["phi_J1"]) for r in dem
                    if r["seed"] in fire and number(r["phi_J1"]) is not None
                    and number(fire[r["seed"]]["phi_J1"]) is not None]

            def mean_se(v):
                if not v:
                    return "–"
                m = sum(v) / len(v)
                if len(v) < 2:
                    return f"{m:.4f}"
                sd = math.sqrt(sum((x - m) ** 2 for x in v) / (len(v) - 1))
                return f"{m:+.4f} ± {sd / math.sqrt(len(v)):.4f}" if m < 0.5 else \
                    f"{m:.4f} ± {sd / math.sqrt(len(v)):.4f}"
            s += (f"| {name} | {rate:g} | {two}/{len(dem)} | {fire_two}/{len(fire)} | {plus} : "
                  f"{minus} | {mean_se(phi)} | {mean_se(diff)} |\n")
            p = pooled.setdefault(rate, [0, 0, 0, 0, 0])
            p[0] += two
            p[1] += len(dem)
            p[2] += plus
            p[3] += minus
            p[4] += 1
    s += ("\nPooled over the points (every seed of every point one pair; exact two-sided sign "
          "test on the seeds whose count differs from FIRE's):\n\n| eps_dot t_c | points | two "
          "(DEM) | DEM : FIRE differing | sign test p |\n| --- | --- | --- | --- | --- |\n")
    for rate in sorted(pooled, reverse=True):
        two, n, plus, minus, pts = pooled[rate]
        s += f"| {rate:g} | {pts} | {two}/{n} | {plus} : {minus} | {sign_test_p(plus, minus):.2g} |\n"
    return s + "\n"


def main():
    if len(sys.argv) == 3 and sys.argv[1] == "table":
        convergence_table(sys.argv[2])
        return
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    data = sys.argv[1]
    sys.stdout.write("<!-- written by docs/paper-comparison/summarise.py; do not edit -->\n"
                     "# The paper's experiment: collected numbers\n\n")
    sys.stdout.write(claims_section(data))
    sys.stdout.write(rate_section(data))
    sys.stdout.write(rate_section(data, "rate5000-d*.csv", "paper damping, N = 5000, seeds 1-4"))
    sys.stdout.write(paired_section(data))
    sys.stdout.write(cost_section(data))


if __name__ == "__main__":
    main()
