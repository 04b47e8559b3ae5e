"""granwave-plot on every kind: figures written (exit 0), or a message and exit 2; never
a traceback. Most cases call granwave.plot.main in this process (an exception fails the
test); the script itself (build/bin/granwave-plot, finding the package) runs twice."""
import contextlib
import glob
import io
import os
import subprocess
import sys
import unittest

import h5py

import granwave.plot
from support import FileTest, path

PLOT = os.environ.get("GRANWAVE_PLOT") or os.path.join(
    os.path.dirname(__file__), "..", "..", "drivers", "granwave-plot")


class Script(FileTest):
    def test_figures_and_refusal(self):
        out = os.path.join(self.tmp, "figures")
        result = subprocess.run([sys.executable, PLOT, path("lattice.h5"), "--out", out],
                                capture_output=True, text=True)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("wrote", result.stdout)
        self.assertTrue(os.path.exists(os.path.join(out, "lattice_branches.png")))
        other = os.path.join(self.tmp, "other.h5")
        with h5py.File(other, "w") as f:
            f["x"] = [1.0]
        result = subprocess.run([sys.executable, PLOT, other, "--out", out], capture_output=True, text=True)
        self.assertEqual(result.returncode, 2)
        self.assertIn("not a granwave file", result.stderr)
        self.assertNotIn("Traceback", result.stderr)


class PlotEveryKind(FileTest):
    def plot(self, *args):
        out = os.path.join(self.tmp, "figures")
        stderr = io.StringIO()
        with contextlib.redirect_stderr(stderr), contextlib.redirect_stdout(io.StringIO()):
            status = granwave.plot.main([*args, "--out", out])
        return subprocess.CompletedProcess(args, status, "", stderr.getvalue()), out

    def expect(self, name, figures, *extra):
        result, out = self.plot(path(name), *extra)
        self.assertEqual(result.returncode, 0, result.stderr)
        written = sorted(os.path.basename(p) for p in glob.glob(os.path.join(out, "*.png")))
        for figure in figures:
            self.assertIn(figure, written)
        return result

    def test_run_without_analysis(self):
        result = self.expect("run.h5", ["signals_v_z.png", "spacetime_v_z.png", "energy.png"])
        self.assertIn("granwave analyze", result.stderr)

    def test_run_with_its_analysis_file(self):
        # analysed.h5 was analysed: its products are in analysed.analysis.h5 beside it.
        self.expect("analysed.h5", ["srt_v_z.png", "dispersion_v_z.png", "frequency_space_v_z.png",
                                    "speed_distance_v_z.png"])

    def test_run_with_analysis_option(self):
        self.expect("run.h5", ["srt_v_z.png"], "--analysis", path("analysed.analysis.h5"))

    def test_other_kinds(self):
        self.expect("ensemble.h5", ["ensemble_signals_v_z.png", "ensemble_dispersion_v_z.png"])
        self.expect("ensemble.h5.parts/realization_00001.h5", ["ensemble_signals_v_z.png"])
        self.expect("modes.h5", ["modes_set_00_v_z.png", "modes_set_01_v_z.png"])
        self.expect("lattice.h5", ["lattice_branches.png"])
        self.expect("packing.h5", ["packing.png"])
        self.expect("eigen.h5", ["dos.png"])
        self.expect("master_equation.h5", ["master_equation.png"])

    def test_refusals(self):
        other = os.path.join(self.tmp, "other.h5")
        with h5py.File(other, "w") as f:
            f["x"] = [1.0]
        for args, message in (([other], "not a granwave file"),
                              ([os.path.join(self.tmp, "none.h5")], "no such file"),
                              ([path("run.h5"), "--field", "nonsense"], "no per-layer field"),
                              ([path("run.h5"), "--analysis", path("run.h5")], "no analysis products"),
                              ([path("run.h5"), "--damping-study"], "has no analysis")):
            result, _ = self.plot(*args)
            self.assertEqual(result.returncode, 2, (args, result.stderr))
            self.assertIn(message, result.stderr)


if __name__ == "__main__":
    unittest.main()
