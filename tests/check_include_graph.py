"""The folders of src/ form layers: the #include "folder/..." lines between
them must not make a cycle. Prints the layer order, or the cycle and exits 1."""
import pathlib
import re
import sys

src = pathlib.Path(sys.argv[1])
folders = sorted(p.name for p in src.iterdir() if p.is_dir())
edges = {f: set() for f in folders}
include = re.compile(r'^\s*#\s*include\s+"([a-z_]+)/')
for folder in folders:
    for path in (src / folder).iterdir():
        for line in path.read_text(errors="replace").splitlines():
            m = include.match(line)
            if m and m.group(1) in edges and m.group(1) != folder:
                edges[folder].add(m.group(1))

order, state = [], {}


def visit(node, stack):
    if state.get(node) == "done":
        return
    if state.get(node) == "open":
        cycle = stack[stack.index(node):] + [node]
        print("include cycle between src/ folders: " + " -> ".join(cycle))
        sys.exit(1)
    state[node] = "open"
    for dep in sorted(edges[node]):
        visit(dep, stack + [node])
    state[node] = "done"
    order.append(node)


for f in folders:
    visit(f, [])
print("src/ layers, lowest first: " + " < ".join(order))
