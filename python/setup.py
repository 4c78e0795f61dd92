"""Build hook of the evd Python package: bundles the evd shared library into the package.

Everything else is in pyproject.toml. At build time (``pip install ./python``) the shared
library is looked up, first match wins:

1. ``EVD_LIBRARY`` (path to the file; it must exist),
2. ``$CARGO_TARGET_DIR/release/<lib>``,
3. ``../target/release/<lib>`` next to this directory (the repository's default build).

``<lib>`` is ``libevd.so`` (``libevd.dylib`` on macOS, ``evd.dll`` on Windows). The file found
is copied into the package as ``evd/<lib>`` and the wheel is tagged for this platform. If none
is found the package is installed without a library, with a warning; it then needs
``EVD_LIBRARY`` at run time. Build the library first: ``cargo build --release --lib -p evd``.
"""

import os
import shutil
import sys
import warnings
from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py
from setuptools.dist import Distribution

HERE = Path(__file__).resolve().parent


def library_name():
    if sys.platform == "darwin":
        return "libevd.dylib"
    if sys.platform == "win32":
        return "evd.dll"
    return "libevd.so"


def find_library():
    env = os.environ.get("EVD_LIBRARY")
    if env:
        path = Path(env)
        if not path.is_file():
            raise FileNotFoundError(f"EVD_LIBRARY={env!r} is not a file")
        return path
    candidates = []
    target = os.environ.get("CARGO_TARGET_DIR")
    if target:
        candidates.append(Path(target) / "release" / library_name())
    candidates.append(HERE.parent / "target" / "release" / library_name())
    for path in candidates:
        if path.is_file():
            return path
    return None


LIBRARY = find_library()


class BuildPyWithLibrary(build_py):
    """build_py that also copies the shared library into the built package."""

    def run(self):
        super().run()
        dest = Path(self.build_lib) / "evd" / library_name()
        if LIBRARY is None:
            if dest.exists():
                dest.unlink()  # no stale copy from an earlier build
            warnings.warn(
                "evd: no shared library found (EVD_LIBRARY, $CARGO_TARGET_DIR/release, "
                "../target/release); installing without one: set EVD_LIBRARY at run time"
            )
            return
        dest.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(LIBRARY, dest)
        print(f"evd: bundled {LIBRARY} as {dest}")


class PlatformDistribution(Distribution):
    """A wheel with a native library inside is not pure: tag it for this platform."""

    def has_ext_modules(self):
        return LIBRARY is not None


setup(cmdclass={"build_py": BuildPyWithLibrary}, distclass=PlatformDistribution)
