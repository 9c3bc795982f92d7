"""Builds the dustagg Python package with its bindings: the pure-Python modules as they are, and
dustagg/_core (pybind11) by the project's own CMake build (python/CMakeLists.txt), so the
extension is compiled with the same flags, and gives the same bits, as the build/ tree's.

The CMake build goes in ../build-pip (kept between installs, so a second `pip install` only
relinks; under ccache a first one mostly hits the cache of build/). Environment:
  DUSTAGG_CMAKE_BUILD_DIR  another build directory for it
  DUSTAGG_PREBUILT_CORE    an already built _core*.so to package instead (the install test uses
                           the one of build/, so that it checks the packaging without recompiling)
  CMAKE_BUILD_PARALLEL_LEVEL  compile jobs (default: the number of cores)
"""
import os
import re
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)


def project_version():
    # One version, the CMake project's (it is also the one every output records).
    with open(os.path.join(ROOT, "CMakeLists.txt")) as f:
        m = re.search(r"project\(dustagg VERSION ([0-9.]+)", f.read())
    if not m:
        raise RuntimeError(f"no 'project(dustagg VERSION ...)' in {ROOT}/CMakeLists.txt")
    return m.group(1)


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        target = self.get_ext_fullpath(ext.name)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        built = os.environ.get("DUSTAGG_PREBUILT_CORE") or self._cmake_build()
        shutil.copyfile(built, target)

    def _cmake_build(self):
        build_dir = os.environ.get("DUSTAGG_CMAKE_BUILD_DIR") or os.path.join(ROOT, "build-pip")
        if not os.path.exists(os.path.join(build_dir, "CMakeCache.txt")):
            # Only what the bindings need: no tests, benchmarks or CUDA backend (the bindings run on the CPU).
            subprocess.check_call(["cmake", "-S", ROOT, "-B", build_dir, "-DCMAKE_BUILD_TYPE=Release",
                                   "-DDUSTAGG_BUILD_TESTS=OFF", "-DDUSTAGG_BUILD_BENCH=OFF", "-DDUSTAGG_CUDA=OFF",
                                   f"-DPython_EXECUTABLE={sys.executable}"])
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL") or str(os.cpu_count() or 1)
        subprocess.check_call(["cmake", "--build", build_dir, "--target", "dustagg_python_core", "-j", jobs])
        out = os.path.join(build_dir, "python", "dustagg")
        libs = [f for f in os.listdir(out) if f.startswith("_core") and f.endswith(".so")]
        if len(libs) != 1:
            raise RuntimeError(f"{out}: expected one _core*.so after the build, found {libs}")
        return os.path.join(out, libs[0])


setup(
    version=project_version(),
    packages=["dustagg", "dustagg.report"],
    py_modules=["dustagg_io"],
    # The 3-D view's script, built by `make deps` (npm in web/).
    package_data={"dustagg.report": ["web/dist/*.js"]},
    ext_modules=[Extension("dustagg._core", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    zip_safe=False,
)
