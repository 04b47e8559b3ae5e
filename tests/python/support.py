"""Where the fixture's files are (tests/python/make_files.sh) and small helpers."""
import os
import shutil
import tempfile
import unittest

import h5py

FILES = os.environ.get("GRANWAVE_TEST_FILES", "")


def path(name):
    return os.path.join(FILES, name)


class FileTest(unittest.TestCase):
    """Skips nothing: without the fixture's files the tests fail, naming the variable."""

    def setUp(self):
        if not FILES or not os.path.isdir(FILES):
            self.fail("GRANWAVE_TEST_FILES must name the directory of make_files.sh's files")
        self.tmp = tempfile.mkdtemp(prefix="granwave_py_")

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def copy(self, name):
        target = os.path.join(self.tmp, os.path.basename(name))
        shutil.copy(path(name), target)
        return target

    def strip_kind(self, name):
        """A copy of the file without its root `kind` (as written by older builds)."""
        target = self.copy(name)
        with h5py.File(target, "a") as f:
            if "kind" in f.attrs:
                del f.attrs["kind"]
        return target
