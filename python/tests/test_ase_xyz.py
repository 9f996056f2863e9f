"""ctest: bijam's extended XYZ as ASE (Debian's python3-ase) reads it: the box, pbc,
types, radii, contact numbers and the comment line's phi, delta and state."""

import os
import subprocess
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(__file__), ".."))
try:
    import ase.io
    import numpy as np
    import bijam
except ImportError as e:
    print(f"SKIPPED: needs python3-ase, python3-h5py, python3-numpy, python3-pandas: {e}")
    sys.exit(77)

BIJAM = os.environ["BIJAM_EXECUTABLE"]


class AseTest(unittest.TestCase):
    def test_ase_reads_the_exported_state(self):
        with tempfile.TemporaryDirectory() as d:
            run = lambda *a: subprocess.run([BIJAM, *a], cwd=d, check=True, capture_output=True)
            run("run", "--delta", "0.5", "--xs", "0.3", "-N", "40", "--seed", "2", "--quiet",
                "-o", "run.h5")
            run("export", "run.h5", "--state", "J1", "-o", "j1.xyz")
            atoms = ase.io.read(os.path.join(d, "j1.xyz"), format="extxyz")
            stored = bijam.load_run(os.path.join(d, "run.h5"))
        disks = stored.states["J1"]
        box = stored.state_attributes["J1"]["box"]
        self.assertEqual(len(atoms), len(disks))
        self.assertAlmostEqual(atoms.cell[0, 0], box, places=12)
        self.assertAlmostEqual(atoms.cell[1, 1], box, places=12)
        self.assertEqual(list(atoms.pbc), [True, True, False])
        np.testing.assert_array_equal(atoms.arrays["radius"], disks["radius"])
        # Types 1 (large) and 2 (small), as in the LAMMPS files.
        np.testing.assert_array_equal(atoms.arrays["type"], disks["species"] + 1)
        np.testing.assert_array_equal(atoms.arrays["coordination"], disks["coordination"])
        np.testing.assert_array_equal(atoms.arrays["class"], disks["class"])
        # Positions are wrapped into the box.
        self.assertTrue((atoms.positions[:, :2] >= 0).all())
        self.assertTrue((atoms.positions[:, :2] < box).all())
        self.assertAlmostEqual(atoms.info["phi"], stored.result["phi_J1"], places=12)
        self.assertAlmostEqual(atoms.info["delta"], stored.result["delta"], places=12)
        self.assertEqual(atoms.info["state"], "J1")


if __name__ == "__main__":
    unittest.main()
