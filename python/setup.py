"""Builds the _flowcert extension with the project's CMake (the same build as the CLI's).

FLOWCERT_BUILD_DIR=<dir>: reuse that (configured) build directory; otherwise one is configured
in python/build/cmake with the tests and benchmarks off. JOBS=<n> sets the parallel jobs (default 2).
"""

import os
import shutil
import subprocess
import sys
import sysconfig
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

HERE = Path(__file__).resolve().parent
SOURCE = HERE.parent  # the repository root: CMakeLists.txt with the flowcert_python target


class CMakeExtension(Extension):
    def __init__(self, name):
        super().__init__(name, sources=[])


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        if not (SOURCE / "CMakeLists.txt").exists():
            sys.exit(f"flowcert: no CMakeLists.txt in {SOURCE}; install from the FlowCert source tree")
        build_dir = Path(os.environ.get("FLOWCERT_BUILD_DIR") or HERE / "build" / "cmake").resolve()
        if not (build_dir / "CMakeCache.txt").exists():
            subprocess.run(["cmake", "-S", str(SOURCE), "-B", str(build_dir), "-DCMAKE_BUILD_TYPE=Release",
                            "-DFLOWCERT_PYTHON=ON", "-DFLOWCERT_BUILD_TESTS=OFF", "-DFLOWCERT_BUILD_BENCH=OFF",
                            f"-DPython3_EXECUTABLE={sys.executable}"], check=True)
        jobs = os.environ.get("JOBS", "2")
        subprocess.run(["cmake", "--build", str(build_dir), "--target", "flowcert_python", "-j", jobs], check=True)
        # the module built for this interpreter (the build's Python3_EXECUTABLE must match it)
        built = build_dir / "python" / "flowcert" / ("_flowcert" + sysconfig.get_config_var("EXT_SUFFIX"))
        if not built.exists():
            sys.exit(f"flowcert: no {built.name} in {build_dir}/python/flowcert (FLOWCERT_PYTHON=OFF there, "
                     f"or built for another Python than {sys.executable})")
        target = Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built, target)


setup(ext_modules=[CMakeExtension("flowcert._flowcert")], cmdclass={"build_ext": CMakeBuild})
