"""scripts/eigen_compare.py on a small case made by the granwave binary under test: a
regular and a Da = 2 delta 4x4x20 periodic bar, each relaxed once into a packing file that
both `granwave eigen` and `granwave run` load. On the regular bar the eigen ridge must be
the Bloch branch to round-off; the command exits 0 with finite numbers, and refuses (exit
2, a message naming the reason) a run of another packing or a file that is not a run.

Environment: GRANWAVE_BINARY (granwave), GRANWAVE_SOURCE_DIR, GRANWAVE_WORK (scratch)."""
import json
import math
import os
import shutil
import subprocess
import sys
import unittest

BINARY = os.environ.get("GRANWAVE_BINARY", "")
SOURCE = os.environ.get("GRANWAVE_SOURCE_DIR", "")
WORK = os.environ.get("GRANWAVE_WORK", "")
SMALL = ["--set", "packing.layers=20"]


def granwave(*args):
    subprocess.run([BINARY, *args], cwd=WORK, check=True, stdout=subprocess.DEVNULL)


def compare(*args):
    script = os.path.join(SOURCE, "scripts", "eigen_compare.py")
    return subprocess.run([sys.executable, script, *args], cwd=WORK, capture_output=True,
                          text=True)


def make_bar(name, eigen_input):
    """packing file, eigen file and run file of one bar, all from the one packing."""
    inputs = os.path.join(SOURCE, "inputs")
    granwave("relax", os.path.join(inputs, eigen_input), *SMALL, "--out", f"pk_{name}.h5")
    loaded = ["--set", "packing.type=file", "--set", f"packing.path=pk_{name}.h5"]
    granwave("eigen", os.path.join(inputs, eigen_input), *loaded, "--set", "relax.enabled=false",
             "--out", f"eigen_{name}.h5")
    granwave("run", os.path.join(inputs, "fcc_p_wave.toml"), *loaded,
             "--set", "source.velocity=[0.01,0.0,0.01]", "--set", "run.duration=4e-4",
             "--set", "output.interval=5e-6", "--set", "output.progress=false", "--out", f"run_{name}.h5")


class EigenCompare(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        if not (BINARY and SOURCE and WORK):
            raise RuntimeError("GRANWAVE_BINARY, GRANWAVE_SOURCE_DIR and GRANWAVE_WORK must be set")
        shutil.rmtree(WORK, ignore_errors=True)
        os.makedirs(WORK)
        make_bar("regular", "eigen_fcc_regular.toml")
        make_bar("poly", "eigen_fcc_poly.toml")
        granwave("lattice", os.path.join(SOURCE, "inputs", "eigen_fcc_regular.toml"),
                 "--points", "201", "--out", "lattice.h5")

    def numbers(self, name, *extra):
        result = compare(f"eigen_{name}.h5", f"run_{name}.h5", "--lattice", "lattice.h5",
                         "--reference", "eigen_regular.h5", "--json", *extra)
        self.assertEqual(result.returncode, 0, result.stderr)
        return json.loads(result.stdout)

    def test_regular_eigen_ridge_is_the_bloch_branch(self):
        ridges = self.numbers("regular")["ridges"]
        for branch in ("P", "S"):
            bloch = ridges[branch]["eigen_vs_bloch"]
            self.assertEqual(bloch["columns"], 10, branch)  # every N_l = 1 .. 10
            # the lattice file at 201 points holds every N_l's k exactly (k = j pi / 10 h)
            self.assertLess(bloch["rms_over_fmax"], 1e-8, branch)
            # the transient ridge of a 0.4 ms run resolves the branch to a few bins
            self.assertLess(ridges[branch]["transient_vs_bloch"]["rms_over_fmax"], 0.05, branch)

    def test_both_bars_give_finite_numbers_and_figures(self):
        figures = os.path.join(WORK, "figures")
        for name in ("regular", "poly"):
            out = self.numbers(name, "--figures", figures)
            for branch in ("P", "S"):
                for pair in out["ridges"][branch].values():
                    self.assertTrue(pair["columns"] > 0 and math.isfinite(pair["rms_hz"]), pair)
            for key in ("correlation_power_dos", "correlation_power_visible_dos"):
                self.assertTrue(math.isfinite(out["dos"][key]), key)
            loc = out["localisation"]
            self.assertTrue(0.0 < loc["reference_median_pr"] <= 1.0)
            self.assertTrue(loc["transmitted_band_hz"] > 0.0)
        for png in ("ridges.png", "dos_power.png", "localisation.png"):
            self.assertTrue(os.path.getsize(os.path.join(figures, png)) > 0, png)

    def test_refuses_a_run_of_another_packing(self):
        result = compare("eigen_regular.h5", "run_poly.h5", "--lattice", "lattice.h5")
        self.assertEqual(result.returncode, 2)
        self.assertIn("is not a run of the packing of eigen_regular.h5", result.stderr)

    def test_refuses_a_file_that_is_not_a_run(self):
        result = compare("eigen_regular.h5", "pk_regular.h5", "--lattice", "lattice.h5")
        self.assertEqual(result.returncode, 2)
        self.assertIn("is not a run file", result.stderr)
        result = compare("run_regular.h5", "run_regular.h5", "--lattice", "lattice.h5")
        self.assertEqual(result.returncode, 2)
        self.assertIn("is not an eigen file", result.stderr)
        result = compare("eigen_regular.h5", "missing.h5", "--lattice", "lattice.h5")
        self.assertEqual(result.returncode, 2)
        self.assertIn("missing.h5: no such file", result.stderr)


if __name__ == "__main__":
    unittest.main()
