"""The layout bijam writes (see backbone/run_record.hpp and sweeps/sweep_file.hpp),
read into plain Python values, numpy arrays and pandas DataFrames."""

from dataclasses import dataclass, field

import h5py
import numpy as np
import pandas as pd


def _value(v):
    """An attribute as a plain Python value (str, bool, int, float)."""
    if isinstance(v, bytes):
        return v.decode("utf-8")
    if isinstance(v, np.bool_):
        return bool(v)
    if isinstance(v, np.integer):
        return int(v)
    if isinstance(v, np.floating):
        return float(v)
    if isinstance(v, np.ndarray) and v.shape == ():
        return _value(v[()])
    return v


def _attributes(obj):
    return {k: _value(v) for k, v in obj.attrs.items()}


# Schema 3 gave the trace columns and state attributes the summary's names (n_L1 in
# /result is n_L at phi_J1) and the per-disk contact number the configuration
# formats' name; older files are read under the new names.
_SCHEMA2_NAMES = {
    "pressure": "P", "energy_per_particle": "E", "kinetic_per_particle": "K",
    "z_mean": "Z", "z_backbone": "Z_backbone", "n_large": "n_L", "n_small": "n_S",
    "n_large_of_all": "n_L_of_all", "n_small_of_all": "n_S_of_all",
    "mean_overlap": "alpha", "max_overlap": "alpha_max", "rattler_fraction": "rattlers",
    **{f"{rule}_n_{old}{norm}": f"{rule}_n_{new}{norm}" for rule in ("pruned", "z4")
       for old, new in (("large", "L"), ("small", "S")) for norm in ("", "_of_all")},
}


def _renamed(name, schema, per_disk=False):
    if schema >= 3:
        return name
    if per_disk and name == "z":
        return "coordination"
    return _SCHEMA2_NAMES.get(name, name)


def describe(path):
    """{dataset path: (units, description)} for every dataset of a file."""
    out = {}
    with h5py.File(path, "r") as f:
        def visit(name, obj):
            if isinstance(obj, h5py.Dataset):
                out[name] = (_value(obj.attrs.get("units", b"")),
                             _value(obj.attrs.get("description", b"")))
        f.visititems(visit)
    return out


def _column(ds):
    """A 1-D dataset as a numpy array; strings decoded to str."""
    if h5py.check_string_dtype(ds.dtype) is not None:
        return np.array(ds.asstr()[()], dtype=object)
    return ds[()]


@dataclass
class Run:
    """One packing: what `bijam run -o` writes, or one task stored in a sweep."""

    path: str
    attributes: dict  # program, version, backend, seed, ... (the file's root)
    parameters: dict  # every parameter the run used
    result: dict  # the summary: phi_J1, phi_J2, n_L1, ... (null ones absent)
    transitions: dict
    # branch -> DataFrame, one row per state; column bisection is 1 for a state a
    # bisection appended after the regular steps (phi is then not monotonic)
    traces: dict = field(default_factory=dict)
    states: dict = field(default_factory=dict)  # "J1", "J2" -> DataFrame, one row per disk
    state_attributes: dict = field(default_factory=dict)  # "J1" -> box, phi, ...
    warnings: list = field(default_factory=list)


def _read_run(group, path):
    run = Run(
        path=path,
        attributes=_attributes(group),
        parameters=_attributes(group["parameters"]) if "parameters" in group else {},
        result=_attributes(group["result"]) if "result" in group else {},
        transitions=_attributes(group["transitions"]) if "transitions" in group else {},
    )
    schema = run.attributes.get("schema_version", 3)
    if "traces" in group:
        for branch, g in group["traces"].items():
            trace = pd.DataFrame({_renamed(k, schema): _column(d) for k, d in g.items()})
            if "bisection" not in trace:  # not flagged before schema 3
                trace["bisection"] = np.zeros(len(trace), dtype=np.uint8)
            run.traces[branch] = trace
    if "states" in group:
        for name, g in group["states"].items():
            columns = {}
            for k, d in g.items():
                data = d[()]
                if data.ndim == 2 and data.shape[1] == 2:
                    columns["x"], columns["y"] = data[:, 0], data[:, 1]
                else:
                    columns["radius" if k == "radii" else _renamed(k, schema, True)] = data
            run.states[name] = pd.DataFrame(columns)
            run.state_attributes[name] = {_renamed(k, schema): v
                                          for k, v in _attributes(g).items()}
    if "warnings" in group:
        run.warnings = list(_column(group["warnings"]))
    return run


def _is_sweep(f):
    return _value(f.attrs.get("kind", "")) == "sweep"


def load_run(path, task=None):
    """The run in a run file, or with task=K the run of task K inside a sweep file."""
    with h5py.File(path, "r") as f:
        if _value(f.attrs.get("program", "")) != "bijam":
            raise ValueError(f"{path} is not a bijam file")
        if _is_sweep(f):
            if task is None:
                raise ValueError(f"{path} is a sweep file: give task=K (or use load_sweep)")
            name = f"task-{int(task):06d}"
            if "runs" not in f or name not in f["runs"]:
                raise KeyError(f"{path} holds no stored run for task {task}")
            return _read_run(f["runs"][name], path)
        if task is not None:
            raise ValueError(f"{path} is a run file, not a sweep: it has no tasks")
        return _read_run(f, path)


@dataclass
class Sweep:
    """A sweep (or merged) file: its table and, when stored, every task's run."""

    path: str
    attributes: dict  # grid_text, grid_hash, shard, grid_tasks, ...
    table: pd.DataFrame  # one row per task, indexed by task
    stored_tasks: list  # the tasks whose full run is stored

    def run(self, task):
        return load_run(self.path, task=task)


def _table(group):
    columns = _value(group.attrs["columns"]).split(",")
    data = {}
    for name in columns:
        values = _column(group[name])
        # Integer columns mark an absent value (a failed task) with -1.
        if values.dtype.kind == "i" and name != "task" and (values == -1).any():
            values = pd.array(np.where(values == -1, 0, values), dtype="Int64")
            values[_column(group[name]) == -1] = pd.NA
        data[name] = values
    return pd.DataFrame(data).set_index("task", drop=False)


def load_sweep(path):
    with h5py.File(path, "r") as f:
        if _value(f.attrs.get("program", "")) != "bijam" or not _is_sweep(f):
            raise ValueError(f"{path} is not a bijam sweep file")
        stored = sorted(int(k.split("-")[1]) for k in f["runs"]) if "runs" in f else []
        return Sweep(path=path, attributes=_attributes(f), table=_table(f["table"]),
                     stored_tasks=stored)
