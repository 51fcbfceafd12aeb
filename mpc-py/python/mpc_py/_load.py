"""Loading the native module, with one clear ImportError when the libmujoco the loader
finds is not the release the package was built against."""

import ctypes
import glob
import os
import re
from typing import Optional

_HERE = os.path.dirname(os.path.abspath(__file__))


def _built_version() -> Optional[str]:
    """The release whose ``libmujoco.so.X.Y.Z`` the native module links, read from its file."""
    for path in glob.glob(os.path.join(_HERE, "_native*.so")):
        with open(path, "rb") as f:
            found = re.search(rb"libmujoco\.so\.(\d+\.\d+\.\d+)\x00", f.read())
        if found:
            return found.group(1).decode()
    return None


def _loaded_version(built: str) -> Optional[str]:
    """The release of the ``libmujoco.so.<built>`` the loader finds (LD_LIBRARY_PATH first, as for the module)."""
    name = "libmujoco.so." + built
    for candidate in (name, os.path.join(_HERE, "..", "mujoco", name)):
        try:
            lib = ctypes.CDLL(candidate)
        except OSError:
            continue
        lib.mj_versionString.restype = ctypes.c_char_p
        return lib.mj_versionString().decode()
    return None


def mismatch(error: ImportError) -> ImportError:
    """``error`` (the loader's), as one line that says which MuJoCo was expected and which was found."""
    built = _built_version()
    loaded = _loaded_version(built) if built else None
    if built and loaded and loaded != built:
        return ImportError(
            f"mpc_py: the MuJoCo library loaded at run time is {loaded}, but mpc_py was built against {built}: "
            f"rebuild it against {loaded}, or load {built} (check LD_LIBRARY_PATH)"
        )
    return error
