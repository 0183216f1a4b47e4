"""A PEP 517 build backend for the kpmp package, standard library only.

The package is pure Python (ctypes over libkpmp), so a wheel is the kpmp/ folder
plus the dist-info files that the wheel format asks for (PEP 427 and 376)."""
import base64
import hashlib
import os
import pathlib
import subprocess
import tomllib
import zipfile

HERE = pathlib.Path(__file__).resolve().parent.parent


def _project():
    with open(HERE / "pyproject.toml", "rb") as f:
        return tomllib.load(f)["project"]


def _metadata(project):
    lines = ["Metadata-Version: 2.1", f"Name: {project['name']}", f"Version: {project['version']}",
             f"Summary: {project['description']}", f"Requires-Python: {project['requires-python']}",
             "Provides-Extra: numpy", "Requires-Dist: numpy; extra == \"numpy\""]
    readme = HERE / project.get("readme", "README.md")
    body = readme.read_text() if readme.exists() else ""
    return "\n".join(lines) + "\nDescription-Content-Type: text/markdown\n\n" + body


def _record_line(name, data):
    digest = base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=").decode()
    return f"{name},sha256={digest},{len(data)}"


def _pkg_config_libdir():
    """The libdir of kpmp.pc as pkg-config finds it (PKG_CONFIG_PATH, then its default search), or None."""
    try:
        out = subprocess.run(["pkg-config", "--variable=libdir", "kpmp"], capture_output=True, text=True, timeout=10)
    except (OSError, subprocess.SubprocessError):
        return None
    return out.stdout.strip() if out.returncode == 0 and out.stdout.strip() else None


def _cmake_prefix_libraries():
    """libkpmp in each prefix of CMAKE_PREFIX_PATH, where find_package(kpmp) would find its config
    (<prefix>/lib*/cmake/kpmp or <prefix>/lib/<arch>/cmake/kpmp; the library lies in that lib folder)."""
    found = []
    for prefix in filter(None, os.environ.get("CMAKE_PREFIX_PATH", "").split(os.pathsep)):
        root = pathlib.Path(prefix)
        for config in sorted(list(root.glob("lib*/cmake/kpmp/kpmpConfig.cmake")) +
                             list(root.glob("lib/*/cmake/kpmp/kpmpConfig.cmake"))):
            library = config.parents[2] / "libkpmp.so"
            if library.exists():
                found.append(str(library.resolve()))
    return found


def _library_at_install():
    """libkpmp as CMake installed it, named the standard way when the package is installed: the
    prefix pkg-config finds kpmp.pc in (PKG_CONFIG_PATH), else the first prefix of CMAKE_PREFIX_PATH
    that holds kpmp's CMake config. (library path, what named it), or (None, None)."""
    libdir = _pkg_config_libdir()
    if libdir and (pathlib.Path(libdir) / "libkpmp.so").exists():
        named = "PKG_CONFIG_PATH" if os.environ.get("PKG_CONFIG_PATH") else "pkg-config's default search path"
        return str((pathlib.Path(libdir) / "libkpmp.so").resolve()), named
    libraries = _cmake_prefix_libraries()
    if libraries:
        return libraries[0], "CMAKE_PREFIX_PATH"
    return None, None


def get_requires_for_build_wheel(config_settings=None):
    return []


def build_wheel(wheel_directory, config_settings=None, metadata_directory=None):
    project = _project()
    name, version = project["name"], project["version"]
    dist_info = f"{name}-{version}.dist-info"
    wheel_name = f"{name}-{version}-py3-none-any.whl"
    files = {}
    for path in sorted((HERE / "kpmp").glob("*.py")):
        files[f"kpmp/{path.name}"] = path.read_bytes()
    library, named_by = _library_at_install()
    files["kpmp/_install.py"] = ('"""Written when the package was built: libkpmp as CMake installed it, and what named it."""\n'
                                 f"LIBRARY = {library!r}\nNAMED_BY = {named_by!r}\n").encode()
    files[f"{dist_info}/METADATA"] = _metadata(project).encode()
    files[f"{dist_info}/WHEEL"] = b"Wheel-Version: 1.0\nGenerator: kpmp_wheel\nRoot-Is-Purelib: true\nTag: py3-none-any\n"
    record = [_record_line(n, d) for n, d in files.items()] + [f"{dist_info}/RECORD,,"]
    files[f"{dist_info}/RECORD"] = ("\n".join(record) + "\n").encode()
    with zipfile.ZipFile(pathlib.Path(wheel_directory) / wheel_name, "w", zipfile.ZIP_DEFLATED) as whl:
        for n, d in files.items():
            whl.writestr(n, d)
    return wheel_name
