"""pip install . (Debian: pip install --no-build-isolation .): the Python module rollkin, built by
setuptools from python/src/module.cpp with Eigen and pybind11 from the system (pybind11-dev,
libeigen3-dev); no network, no scikit-build. CMake builds the same module (python/CMakeLists.txt)."""
import os
import re
import subprocess

from setuptools import Extension, setup

HERE = os.path.dirname(os.path.abspath(__file__))


def version():
    with open(os.path.join(HERE, "include", "rollkin", "version.hpp")) as f:
        return re.search(r'#define ROLLKIN_VERSION_STRING "([^"]+)"', f.read()).group(1)


def eigen_include():
    try:
        flags = subprocess.check_output(["pkg-config", "--cflags-only-I", "eigen3"], text=True).split()
        dirs = [f[2:] for f in flags if f.startswith("-I")]
        if dirs:
            return dirs[0]
    except (OSError, subprocess.CalledProcessError):
        pass
    return "/usr/include/eigen3"


setup(
    name="rollkin",
    version=version(),
    description="Objective contact kinematics for DEM: deformation, rolling and twist (Kuhn & Bagi)",
    license="see LICENSE",
    packages=["rollkin"],
    package_dir={"": "python"},
    ext_modules=[Extension(
        "rollkin._rollkin", ["python/src/module.cpp"],
        include_dirs=[os.path.join(HERE, "include"), os.path.join(HERE, "examples", "dem"), eigen_include()],
        extra_compile_args=["-std=c++17", "-O2", "-fvisibility=hidden", "-fno-math-errno"],
        language="c++")],
    python_requires=">=3.8",
    install_requires=["numpy"],
)
