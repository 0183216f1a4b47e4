"""Every C entry point has its counterpart in each binding: the C++ header calls it, the Python package calls
it through its ctypes table, the Lua module through its FFI. Fails naming each one missing."""
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parents[1]
# The 0.1 entry point that kpmp.h's macro of the same name replaces with kpmp_planner_def_init in source code.
NOT_WRAPPED = {key: {"kpmp_planner_def_default"} for key in ("c++", "python", "lua")}


def calls(text, pattern):
    return set(re.findall(pattern, text))


exported = [line.strip() for line in (ROOT / "tests" / "exported-symbols.txt").read_text().splitlines()
            if line.startswith("kpmp_")]
# C++ calls a function or hands it to a smart pointer as its deleter.
cxx = calls((ROOT / "include" / "kpmp" / "kpmp.hpp").read_text(), r"\b(kpmp_\w+)\b")
python = calls("".join(p.read_text() for p in (ROOT / "bindings" / "python" / "kpmp").glob("*.py")),
               r"\blib\.(kpmp_\w+)\b")
lua_source = (ROOT / "bindings" / "lua" / "kpmp.lua").read_text()
lua = calls(lua_source.split("]]", 1)[1], r"\bC\.(kpmp_\w+)\b")  # after the cdef block

missing = []
for name in exported:
    for binding, used in (("C++ (kpmp.hpp)", cxx), ("python", python), ("lua", lua)):
        key = binding.split()[0].lower()
        if name not in used and name not in NOT_WRAPPED.get(key, set()):
            missing.append(f"{binding}: {name}")
if missing:
    sys.exit("entry points without a counterpart:\n  " + "\n  ".join(missing))
print(f"{len(exported)} entry points, each in C++, Python and Lua")
