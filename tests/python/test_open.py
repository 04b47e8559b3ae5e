"""granwave.open on every kind of file: named dims, coordinates with units, the values."""
import os
import unittest

import h5py
import numpy as np

import granwave
from support import FileTest, path


class RunFile(FileTest):
    def test_dims_coords_and_values(self):
        ds = granwave.open(path("run.h5"))
        self.assertEqual(ds.attrs["kind"], "granwave_run")
        self.assertEqual(ds["v_z"].dims, ("time", "layer"))
        self.assertEqual(ds["global_ekin"].dims, ("time",))
        self.assertEqual(ds.sizes["layer"], 40)
        self.assertIn("layer_z", ds.coords)
        self.assertEqual(ds["layer_z"].attrs["units"], "m")
        self.assertEqual(ds["time"].attrs["units"], "s")
        self.assertEqual(ds["v_z"].attrs["units"], "m/s")
        self.assertEqual(ds["sigma_zz"].attrs["units"], "Pa")
        with h5py.File(path("run.h5"), "r") as f:
            np.testing.assert_array_equal(ds["v_z"].values, f["signals/v_z"][:])
            np.testing.assert_array_equal(ds["layer_z"].values, f["signals/layer_z"][:])
            np.testing.assert_array_equal(ds["global_epot"].values, f["signals/global/epot"][:])
        np.testing.assert_array_equal(ds["layer"].values, np.arange(40))
        # Select by layer index and by time in seconds.
        v = ds["v_z"].sel(layer=10).sel(time=1e-4, method="nearest")
        self.assertEqual(v.shape, ())
        self.assertEqual(ds.attrs["packing_layer_spacing_units"], "m")
        self.assertEqual(ds.attrs["perf_wall_seconds_units"], "s")

    def test_scalar_units_written(self):
        with h5py.File(path("run.h5"), "r") as f:
            for name in ("layer_spacing", "box_lo", "box_hi"):
                self.assertEqual(f["packing"].attrs[name + "_units"], "m")
            self.assertEqual(f["perf"].attrs["wall_seconds_units"], "s")

    def test_file_of_an_older_build(self):
        """Without `kind` (older builds) the layout names it."""
        ds = granwave.open(self.strip_kind("run.h5"))
        self.assertEqual(ds.attrs["kind"], "granwave_run")

    def test_truncated_series_are_cut_to_the_shortest(self):
        target = self.copy("run.h5")
        with h5py.File(target, "a") as f:
            f["signals/v_z"].resize(5, axis=0)
        ds = granwave.open(target)
        self.assertEqual(ds.sizes["time"], 5)


class AnalysisProducts(FileTest):
    def test_in_file_analysis(self):
        a = granwave.open_analysis(path("analysed.h5"))
        self.assertIsNotNone(a)
        self.assertEqual(a.attrs["field"], "v_z")
        self.assertEqual(a["srt_re_k"].attrs["units"], "rad/m")
        self.assertEqual(a["angular_wavenumber"].attrs["units"], "rad/m")
        self.assertEqual(a["dispersion_amplitude"].dims, ("dispersion_frequency", "angular_wavenumber"))
        self.assertGreater(a.attrs["tof_speed_peak"], 0)

    def test_no_analysis(self):
        self.assertIsNone(granwave.open_analysis(path("run.h5")))

    def test_analysis_file_layout(self):
        """/analysis/<field>/<tag> with a `latest` link (kinds.md), found by open_analysis
        as the run's default sibling file and opened by granwave.open."""
        run = self.copy("run.h5")
        sibling = granwave.default_analysis_path(run)
        self.assertTrue(sibling.endswith("run.analysis.h5"))
        source = granwave.open_analysis(path("analysed.h5"))
        # analyze writes its products beside the run (analysed.analysis.h5); runs analysed
        # by older builds hold them in the run file.
        products = granwave.default_analysis_path(path("analysed.h5"))
        if not os.path.exists(products):
            products = path("analysed.h5")
        with h5py.File(products, "r") as src, h5py.File(sibling, "w") as f:
            f.attrs["kind"] = "granwave_analysis"
            group = f.require_group("analysis/v_z")
            old = src[granwave._common.find_analysis_group(src, "v_z").name]
            src.copy(old, group, name="0123abcd")
            group["latest"] = h5py.SoftLink(group.name + "/0123abcd")
        a = granwave.open_analysis(run)
        self.assertEqual(a.attrs["source_file"], sibling)
        np.testing.assert_array_equal(a["tof_peak_time"].values, source["tof_peak_time"].values)
        b = granwave.open(sibling, field="v_z")
        self.assertEqual(b.attrs["kind"], "granwave_analysis")
        with self.assertRaises(ValueError):
            granwave.open(sibling, field="v_x")


class OtherKinds(FileTest):
    def test_ensemble(self):
        ds = granwave.open(path("ensemble.h5"))
        self.assertEqual(ds.attrs["kind"], "granwave_ensemble")
        self.assertEqual(ds["signal_mean"].dims, ("time", "layer"))
        self.assertEqual(ds["dispersion_mean"].dims, ("frequency", "wavenumber"))
        self.assertEqual(ds["frequency"].attrs["units"], "Hz")
        self.assertEqual(ds["wavenumber"].attrs["units"], "rad/m")
        self.assertEqual(ds.sizes["realization"], 2)
        with h5py.File(path("ensemble.h5"), "r") as f:
            np.testing.assert_array_equal(ds["spectrum_mean"].values, f["ensemble/spectrum_mean"][:])

    def test_realization_axes_match_the_ensemble(self):
        ens = granwave.open(path("ensemble.h5"))
        one = granwave.open(path("ensemble.h5.parts/realization_00000.h5"))
        self.assertEqual(one.attrs["kind"], "granwave_realization")
        np.testing.assert_allclose(one["frequency"].values, ens["frequency"].values, rtol=1e-12)
        np.testing.assert_allclose(one["wavenumber"].values, ens["wavenumber"].values, rtol=1e-12)

    def test_modes(self):
        ds = granwave.open(path("modes.h5"))
        self.assertEqual(ds.attrs["kind"], "granwave_modes")
        self.assertEqual(ds["v_z_amplitude_mean"].dims, ("set", "time", "band"))
        self.assertEqual(list(ds["set_label"].values), ["2", "3+4"])
        with h5py.File(path("modes.h5"), "r") as f:
            np.testing.assert_array_equal(ds["v_z_image_mean"].values[1], f["modes/set_01/v_z/image_mean"][:])
            np.testing.assert_array_equal(ds["band"].values, f["modes/mode_number"][:])
        one = granwave.open(path("modes.h5.parts/realization_00000.h5"))
        self.assertEqual(one["v_z_amplitude"].dims, ("set", "time", "band"))

    def test_lattice_old_and_new_kind(self):
        ds = granwave.open(path("lattice.h5"))
        self.assertEqual(ds.attrs["kind"], "granwave_lattice")
        self.assertEqual(ds["frequency"].dims, ("k", "branch"))
        self.assertEqual(ds["k"].attrs["units"], "rad/m")
        self.assertEqual(ds.sizes["k"], 21)
        self.assertEqual(len(ds["label"]), 6)
        target = self.copy("lattice.h5")
        with h5py.File(target, "a") as f:
            f.attrs["kind"] = "lattice"  # the spelling of earlier builds
        self.assertEqual(granwave.open(target).attrs["kind"], "granwave_lattice")

    def test_eigen(self):
        ds = granwave.open(self.strip_kind("eigen.h5"))
        self.assertEqual(ds.attrs["kind"], "granwave_eigen")
        self.assertEqual(ds["frequency"].attrs["units"], "Hz")
        self.assertEqual(ds["dos_counts"].dims, ("dos_bin",))
        self.assertEqual(ds.sizes["dos_edge"], ds.sizes["dos_bin"] + 1)
        self.assertEqual(ds.sizes["mode"], ds.attrs["n_modes"])
        with h5py.File(path("eigen.h5"), "r") as f:
            estimator = f["eigen/dos"].attrs["estimator"]
        if estimator == "modes":  # a histogram of the computed modes
            self.assertEqual(float(ds["dos_counts"].sum()), ds.attrs["n_modes"])

    def test_packing(self):
        ds = granwave.open(path("packing.h5"))
        self.assertEqual(ds.attrs["kind"], "granwave_packing")
        self.assertEqual(ds["position"].dims, ("particle", "xyz"))
        self.assertEqual(ds["radius"].attrs["units"], "m")
        self.assertEqual(ds.sizes["layer"], 10)
        self.assertEqual(int(ds["particle_layer"].max()), 9)

    def test_master_equation(self):
        ds = granwave.open(path("master_equation.h5"))
        self.assertEqual(ds["q"].dims, ("time", "band"))
        np.testing.assert_allclose(ds["q"].sum("band").values, 1.0, atol=1e-12)
        self.assertEqual(int(ds["band"][0]), 1)


class NotGranwave(FileTest):
    def test_other_hdf5_file(self):
        other = os.path.join(self.tmp, "other.h5")
        with h5py.File(other, "w") as f:
            f["x"] = [1, 2, 3]
        with self.assertRaisesRegex(ValueError, "not a granwave file"):
            granwave.open(other)

    def test_not_hdf5(self):
        text = os.path.join(self.tmp, "text.h5")
        with open(text, "w") as f:
            f.write("hello\n")
        with self.assertRaisesRegex(ValueError, "not an HDF5 file"):
            granwave.open(text)


if __name__ == "__main__":
    unittest.main()
