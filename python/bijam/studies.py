"""The studies' results: `bijam converge -o` and `bijam scaling -o` (HDF5 files) and
`bijam equivalence -o` (a report folder: report.md, maps.dat, maps.gp, maps.png;
equivalence writes no HDF5 file)."""

import os
import re
from dataclasses import dataclass, field

import h5py
import numpy as np
import pandas as pd

from .reader import (_attributes, _check_bijam, _frame, _indexed, _kind, _labelled,
                     _read_run)


@dataclass
class Analysis:
    """One analysed group of a study file.

    attributes: its summary numbers and words (a fit's limit and reason, a verdict,
    an exponent's mean ...), and for a group with attribute-only subgroups (a size
    fit's free_nu and fixed_nu) {subgroup: its attributes}; table: its 1-D datasets,
    one row per point (rate, N, seed ...), with attrs["units"] and
    attrs["descriptions"]."""

    attributes: dict
    table: pd.DataFrame


def _analysis(group):
    """An Analysis of one HDF5 group."""
    attributes = _attributes(group)
    for name, g in group.items():
        if isinstance(g, h5py.Group):
            attributes[name] = _attributes(g)
    return Analysis(attributes=attributes, table=_frame(group))


def _analyses(group):
    """{subgroup name: Analysis} for the subgroups of `group`."""
    return {name: _analysis(g) for name, g in group.items() if isinstance(g, h5py.Group)}


def _run_of(study, number, order, wrap):
    """The full run number `number` of a convergence or scaling study."""
    if number not in study.table.index:
        raise KeyError(f"{study.path} has no run {number}")
    group = study.table.loc[number, "group"]
    if not group:
        error = study.table.loc[number, "error"] if "error" in study.table else ""
        raise KeyError(f"{study.path}: run {number} is not stored (it failed: {error})")
    with h5py.File(study.path, "r") as f:
        return _read_run(f["runs"][group], study.path, order, wrap)


def _open_study(path, kind):
    """The open file at `path`, checked to be a bijam study of `kind`."""
    f = h5py.File(path, "r")
    try:
        _check_bijam(f, path)
        if _kind(f) != kind:
            raise ValueError(f"{path} is not a bijam {kind} file "
                             f"(its kind is {_kind(f) or 'run'!r})")
    except Exception:
        f.close()
        raise
    return f


def _array(f, name):
    """A root dataset of `f` as a numpy array (empty when absent)."""
    return f[name][()] if name in f else np.array([])


@dataclass
class Convergence:
    """A strain-rate convergence study (`bijam converge -o FILE`).

    attributes: the study's settings (delta, xs, N, contact, seeds, rates, damping,
    tolerance, runs, failed, ...). table: one row per run (FIRE and DEM at each rate
    and seed), indexed by run, with units. rates, seeds: the study's. fits:
    "overdamped_J1", "paper_J2", ... -> Analysis of phi_J against the rate (table:
    one row per rate; attributes: the rate-zero limit, outcome, reason, ...).
    verdicts: the same keys -> Analysis of DEM against FIRE (attributes: difference,
    agreement, verdict, ...; table: the per-seed differences)."""

    path: str
    attributes: dict
    table: pd.DataFrame
    rates: np.ndarray
    seeds: np.ndarray
    fits: dict = field(default_factory=dict)
    verdicts: dict = field(default_factory=dict)

    def run(self, number, *, order="branch", wrap=False):
        """The full run `number` of the study (a Run; the table's run column).

        order and wrap as for load_run; KeyError for a run that failed or is absent."""
        return _run_of(self, number, order, wrap)


def load_convergence(path):
    """A convergence study file (`bijam converge -o`) as a Convergence.

    Raises ValueError for a file that is not one."""
    with _open_study(path, "convergence") as f:
        return Convergence(
            path=path, attributes=_attributes(f),
            table=_indexed(_frame(f["table"]), "run"),
            rates=_array(f, "rates"), seeds=_array(f, "seeds"),
            fits=_analyses(f["fits"]) if "fits" in f else {},
            verdicts=_analyses(f["verdicts"]) if "verdicts" in f else {})


@dataclass
class Scaling:
    """A finite-size and critical scaling study (`bijam scaling -o FILE`).

    attributes: the study's settings (delta, xs, fn, contact, sizes, seeds,
    protocols, fixed_nu, z_iso, ...). table: one row per run (protocol, N, seed,
    phi_J1, phi_J2, status, ...), indexed by run, with units. sizes: "quench_J1",
    "decompress_J1", ... -> Analysis of phi_J against N (table: one row per N;
    attributes["free_nu"] and ["fixed_nu"]: the N -> infinity fits, phi_inf,
    phi_inf_error, nu, ok, reason). exponents: the same keys -> {"P": Analysis,
    "Z": Analysis}, the response exponents above the transition (table: one row per
    run; attributes: label, expected, mean, sem, count, min_N)."""

    path: str
    attributes: dict
    table: pd.DataFrame
    sizes: dict = field(default_factory=dict)
    exponents: dict = field(default_factory=dict)

    def run(self, number, *, order="branch", wrap=False):
        """The full run `number` of the study (a Run; the table's run column).

        Its traces include above_J1 (above_J2), the fresh minimisations above the
        transition. order and wrap as for load_run; KeyError for a failed run."""
        return _run_of(self, number, order, wrap)


def load_scaling(path):
    """A scaling study file (`bijam scaling -o`) as a Scaling.

    Raises ValueError for a file that is not one."""
    with _open_study(path, "scaling") as f:
        table = _frame(f["table"])
        attrs = table.attrs
        table = table[["run", *[c for c in table.columns if c != "run"]]]
        table.attrs = attrs
        return Scaling(
            path=path, attributes=_attributes(f), table=_indexed(table, "run"),
            sizes=_analyses(f["sizes"]) if "sizes" in f else {},
            exponents={k: _analyses(g) for k, g in f["exponents"].items()}
            if "exponents" in f else {})


# maps.dat has no attributes: its columns' units and meaning, from
# compare/equivalence_report.cpp.
_EQUIVALENCE_COLUMNS = {
    "delta": ("1", "size ratio r_S / r_L"),
    "X_S": ("1", "requested area fraction of the small disks X_S"),
    "od_dphi_J1": ("1", "overdamped DEM - FIRE phi_J1, mean of the per-seed differences "
                        "(NaN: not found at this point)"),
    "od_error": ("1", "standard error of od_dphi_J1 the verdict used (pooled, or the "
                      "point's own with --point-errors; NaN: none)"),
    "paper_dphi_J1": ("1", "paper-damped DEM - FIRE phi_J1 (NaN: no paper file or not "
                           "found)"),
    "paper_error": ("1", "standard error of paper_dphi_J1 (NaN: none)"),
    "od_counts_differ": ("flag", "1: the transition counts of overdamped DEM and FIRE "
                                 "disagree at this point (under --count-rule)"),
    "paper_counts_differ": ("flag", "1: the transition counts of paper-damped DEM and "
                                    "FIRE disagree at this point"),
}

_EQUIVALENCE_MARKER = "<!-- bijam equivalence report -->"


@dataclass
class Equivalence:
    """An equivalence report folder (`bijam equivalence -o FOLDER`).

    bijam equivalence writes no HDF5 file, only report.md, maps.dat, maps.gp and
    maps.png: points is maps.dat, one row per grid point (delta, X_S, DEM - FIRE of
    phi_J1 and its error per regime, count disagreements), with attrs["units"] and
    attrs["descriptions"]; report is report.md's text; verdict is the overall
    verdict of overdamped DEM ("equivalent" or "not shown equivalent")."""

    path: str
    points: pd.DataFrame
    report: str
    verdict: str

    @property
    def equivalent(self):
        """True when the report finds overdamped DEM equivalent to FIRE."""
        return self.verdict == "equivalent"


def load_equivalence(path):
    """An equivalence report (`bijam equivalence -o FOLDER`) as an Equivalence.

    path: the report folder (or its report.md or maps.dat). Raises ValueError for a
    folder that is not a bijam equivalence report."""
    folder = os.path.dirname(path) if os.path.isfile(path) else path
    report_path = os.path.join(folder, "report.md")
    data_path = os.path.join(folder, "maps.dat")
    if not (os.path.isfile(report_path) and os.path.isfile(data_path)):
        raise ValueError(f"{folder} is not a bijam equivalence report "
                         "(no report.md and maps.dat)")
    with open(report_path, encoding="utf-8") as f:
        report = f.read()
    if not report.startswith(_EQUIVALENCE_MARKER):
        raise ValueError(f"{report_path} is not a bijam equivalence report")
    with open(data_path, encoding="utf-8") as f:
        header = f.readline()
    if not header.startswith("#"):
        raise ValueError(f"{data_path} has no header line")
    columns = header[1:].split()
    points = pd.read_csv(data_path, sep=r"\s+", comment="#", header=None, names=columns,
                         na_values=["NaN", "nan"])
    for name in columns:
        if name.endswith("counts_differ"):
            points[name] = points[name].astype(np.uint8)
    _labelled(points, {k: u for k, (u, _) in _EQUIVALENCE_COLUMNS.items()},
              {k: d for k, (_, d) in _EQUIVALENCE_COLUMNS.items()})
    match = re.search(r"Verdict: \*\*(.+?)\*\*", report)
    return Equivalence(path=folder, points=points, report=report,
                       verdict=match.group(1) if match else "")


def load(path, **options):
    """Whatever bijam wrote at `path`, by its kind: a Run, Sweep, Convergence,
    Scaling, PackingAnalysis or (for a report folder) Equivalence.

    options go to load_run for a run file (order, wrap)."""
    from .reader import load_analysis, load_run, load_sweep

    if os.path.isdir(path):
        return load_equivalence(path)
    with h5py.File(path, "r") as f:
        _check_bijam(f, path)
        kind = _kind(f)
    loaders = {"": load_run, "sweep": load_sweep, "convergence": load_convergence,
               "scaling": load_scaling, "analysis": load_analysis}
    if kind not in loaders:
        raise ValueError(f"{path}: bijam file of unknown kind {kind!r}")
    return loaders[kind](path, **options) if kind == "" else loaders[kind](path)
