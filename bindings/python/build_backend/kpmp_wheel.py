"""A PEP 517 build backend for the kpmp package, standard library only.

The package is pure Python (ctypes over libkpmp), so a wheel is the kpmp/ folder
plus the dist-info files that the wheel format asks for (PEP 427 and 376)."""
import base64
import hashlib
import pathlib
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


def _installed_libraries():
    """libkpmp as CMake installs of this checkout placed it (each build directory's install_manifest.txt,
    the newest install first), so that the package finds a non-system prefix with no variable set."""
    manifests = sorted(HERE.parents[1].glob("*/install_manifest.txt"), key=lambda p: p.stat().st_mtime, reverse=True)
    found = []
    for manifest in manifests:
        for line in manifest.read_text().splitlines():
            path = pathlib.Path(line.strip())
            if path.name == "libkpmp.so" and path.exists() and str(path) not in found:
                found.append(str(path))
    return found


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
    files["kpmp/_install.py"] = ('"""Written when the package was built: libkpmp as CMake installed it."""\n'
                                 f"LIBRARIES = {_installed_libraries()!r}\n").encode()
    files[f"{dist_info}/METADATA"] = _metadata(project).encode()
    files[f"{dist_info}/WHEEL"] = b"Wheel-Version: 1.0\nGenerator: kpmp_wheel\nRoot-Is-Purelib: true\nTag: py3-none-any\n"
    record = [_record_line(n, d) for n, d in files.items()] + [f"{dist_info}/RECORD,,"]
    files[f"{dist_info}/RECORD"] = ("\n".join(record) + "\n").encode()
    with zipfile.ZipFile(pathlib.Path(wheel_directory) / wheel_name, "w", zipfile.ZIP_DEFLATED) as whl:
        for n, d in files.items():
            whl.writestr(n, d)
    return wheel_name
