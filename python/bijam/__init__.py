"""Read bijam's HDF5 results with Debian's h5py, numpy and pandas.

    import bijam
    run = bijam.load_run("run.h5")
    run.result["phi_J1"], run.traces["decompression"], run.states["J1"]
    sweep = bijam.load_sweep("sweep.h5")
    sweep.table                      # one row per task, a pandas DataFrame
    sweep.run(7)                     # the full run of task 7 (when the sweep stored it)
    bijam.describe("run.h5")         # units and description of every dataset
"""

from .reader import Run, Sweep, describe, load_run, load_sweep

__all__ = ["Run", "Sweep", "describe", "load_run", "load_sweep"]
