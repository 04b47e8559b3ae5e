"""/signals of a fresh run file opens with xarray's h5netcdf engine (dimension scales),
and h5diff still compares its datasets."""
import shutil
import subprocess
import unittest

import h5py
import numpy as np
import xarray as xr

from support import FileTest, path


class SignalsAsNetcdf(FileTest):
    def test_signals_group(self):
        with xr.open_dataset(path("run.h5"), engine="h5netcdf", group="signals") as ds:
            self.assertEqual(ds["v_z"].dims, ("time", "layer"))
            self.assertEqual(ds["layer_z"].dims, ("layer",))
            for name in ("time", "layer", "layer_z"):
                self.assertIn(name, ds.coords)
            self.assertEqual(ds["time"].attrs["units"], "s")
            self.assertEqual(ds["layer_z"].attrs["units"], "m")
            with h5py.File(path("run.h5"), "r") as f:
                np.testing.assert_array_equal(ds["sigma_zz"].values, f["signals/sigma_zz"][:])
                np.testing.assert_array_equal(ds["layer"].values, np.arange(f["signals/layer_z"].shape[0]))
            # The usual xarray selections work on the named axes.
            self.assertEqual(ds["v_z"].isel(layer=3).dims, ("time",))
            self.assertEqual(ds["v_z"].swap_dims(layer="layer_z").dims, ("time", "layer_z"))

    def test_global_group_names_time(self):
        """The global series are attached to /signals/time: their axis is named `time`."""
        with xr.open_dataset(path("run.h5"), engine="h5netcdf", group="signals/global") as ds:
            self.assertEqual(ds["ekin"].dims, ("time",))

    def test_scales_are_attached(self):
        with h5py.File(path("run.h5"), "r") as f:
            s = f["signals"]
            self.assertEqual(s["time"].attrs["CLASS"], b"DIMENSION_SCALE")
            self.assertEqual(s["layer"].attrs["CLASS"], b"DIMENSION_SCALE")
            self.assertEqual(s["v_x"].dims[0][0].name, "/signals/time")
            self.assertEqual(s["v_x"].dims[1][0].name, "/signals/layer")
            self.assertEqual(s["global/clapping"].dims[0][0].name, "/signals/time")


@unittest.skipIf(shutil.which("h5diff") is None, "h5diff (hdf5-tools) not installed")
class H5diffStillCompares(FileTest):
    def h5diff(self, a, b):
        return subprocess.run(["h5diff", "-r", a, b, "/signals", "/signals"],
                              capture_output=True, text=True)

    def test_equal_and_changed(self):
        copy = self.copy("run.h5")
        same = self.h5diff(path("run.h5"), copy)
        self.assertEqual(same.returncode, 0, same.stdout + same.stderr)
        self.assertNotIn("Not comparable", same.stdout)
        with h5py.File(copy, "a") as f:
            f["signals/v_z"][3, 5] += 1.0
        changed = self.h5diff(path("run.h5"), copy)
        self.assertEqual(changed.returncode, 1, changed.stdout + changed.stderr)
        self.assertIn("v_z", changed.stdout)
        self.assertNotIn("Not comparable", changed.stdout)


if __name__ == "__main__":
    unittest.main()
