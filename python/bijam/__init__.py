"""Read bijam's results with Debian's h5py, numpy and pandas (and ase, optionally).

    import bijam
    run = bijam.load_run("run.h5")
    run.result["phi_J1"], run.traces["decompression"], run.states["J1"]
    run.traces["decompression"].attrs["units"]   # {column: unit}, in every DataFrame
    run.to_ase("J1")                 # the state as an ase.Atoms (python3-ase)
    sweep = bijam.load_sweep("sweep.h5")
    sweep.table                      # one row per task, a pandas DataFrame
    sweep.run(7)                     # the full run of task 7 (when the sweep stored it)
    bijam.load_convergence("conv.h5"), bijam.load_scaling("sc.h5")
    bijam.load_equivalence("eq/")    # the report folder of bijam equivalence
    a = bijam.load_analysis("a.h5")  # bijam analyse -o: a.summary["input"]["Z"], a.states
    bijam.load(path)                 # any of them, by the file's kind
    bijam.describe("run.h5")         # units and description of every dataset

Traces come in their branch's order by default (the states a bisection added, which
bijam stores after the regular steps, in place by phi; column bisection marks them):
load_run(path, order="stored") gives the file's order.
"""

__version__ = "0.1.0"

from .reader import (PackingAnalysis, Run, Sweep, describe, load_analysis, load_run, load_sweep,
                     wrap_positions)
from .studies import (Analysis, Convergence, Equivalence, Scaling, load, load_convergence,
                      load_equivalence, load_scaling)

__all__ = ["Analysis", "Convergence", "Equivalence", "PackingAnalysis", "Run", "Scaling", "Sweep",
           "describe", "load", "load_analysis", "load_convergence", "load_equivalence",
           "load_run", "load_scaling", "load_sweep", "wrap_positions", "__version__"]
