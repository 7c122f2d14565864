"""The layering and determinism rules of docs/architecture.md, checked on the source."""

import ast
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
LAYERS = {"hw": {"numpy", "numba"}, "gfx": {"numpy", "numba", "hw"}}
# Optional extras a module may import inside the one function that needs them, never at
# import time (gfx.mesh.load reads model files with trimesh: pip install phosphor[mesh]).
LAZY_EXTRAS = {("gfx/mesh.py", "trimesh")}
FORBIDDEN_CLOCKS = {("time", "time"), ("time", "perf_counter"), ("time", "monotonic"),
                    ("time", "time_ns"), ("time", "process_time"), ("datetime", "now"),
                    ("datetime", "today"), ("datetime", "utcnow")}


def _modules(package):
    return sorted((ROOT / package).rglob("*.py"))


def _imports(path):
    tree = ast.parse(path.read_text())
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                yield alias.name.split(".")[0], node.lineno
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            yield node.module.split(".")[0], node.lineno


@pytest.mark.parametrize("package", sorted(LAYERS))
def test_lower_layers_import_only_what_the_architecture_allows(package):
    import sys
    stdlib = set(sys.stdlib_module_names)
    bad = []
    for path in _modules(package):
        top_level = {n.lineno for n in ast.parse(path.read_text()).body if isinstance(n, (ast.Import, ast.ImportFrom))}
        for name, line in _imports(path):
            if (str(path.relative_to(ROOT)), name) in LAZY_EXTRAS and line not in top_level:
                continue
            if name not in stdlib and name not in LAYERS[package] and name != package:
                bad.append(f"{path.relative_to(ROOT)}:{line} imports {name}")
    assert not bad, "\n".join(bad)


@pytest.mark.parametrize("package", ["hw", "gfx"])
def test_no_wall_clock_or_unseeded_randomness_inside_hw_or_gfx(package):
    bad = []
    for path in _modules(package):
        tree = ast.parse(path.read_text())
        for node in ast.walk(tree):
            if isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name):
                if (node.value.id, node.attr) in FORBIDDEN_CLOCKS:
                    bad.append(f"{path.relative_to(ROOT)}:{node.lineno} uses {node.value.id}.{node.attr}")
            if isinstance(node, ast.Import) and any(a.name == "random" for a in node.names):
                bad.append(f"{path.relative_to(ROOT)}:{node.lineno} imports random")
    assert not bad, "\n".join(bad)


def test_importing_the_packages_loads_no_compiler():
    import subprocess
    import sys
    code = "import hw, gfx, sys; print('numba' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, check=True)
    assert out.stdout.split() == ["False"]  # numba comes in with the first drawing call, not with import


CYCLE_PACKAGES = ("hw", "gfx", "display", "demos")


def _module_name(path):
    parts = path.relative_to(ROOT).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _module_level(tree):
    """The statements that run when a module is imported (not those inside functions)."""
    stack = list(tree.body)
    while stack:
        node = stack.pop()
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda)):
            continue
        yield node
        stack.extend(ast.iter_child_nodes(node))


def _import_graph(level="module"):
    """module -> the project modules it imports: at import time (``level="module"``, the
    graph a cycle breaks), or anywhere in its source (``"any"``, lazy imports too)."""
    modules = {_module_name(p): p for package in CYCLE_PACKAGES for p in _modules(package)}
    graph = {}
    for name, path in modules.items():
        package = name if path.name == "__init__.py" else name.rpartition(".")[0]
        targets = set()
        tree = ast.parse(path.read_text())
        for node in (ast.walk(tree) if level == "any" else _module_level(tree)):
            if isinstance(node, ast.Import):
                targets |= {alias.name for alias in node.names}
            elif isinstance(node, ast.ImportFrom):
                base = node.module or ""
                if node.level:
                    anchor = package.split(".")[:len(package.split(".")) - node.level + 1]
                    base = ".".join(anchor + ([base] if base else []))
                for alias in node.names:
                    sub = f"{base}.{alias.name}" if base else alias.name
                    targets.add(sub if sub in modules else base)
        graph[name] = sorted(t for t in targets if t in modules and t != name)
    return graph


def _cycles(graph):
    """Every elementary cycle's smallest member first, found by depth-first search."""
    found, state = set(), {}

    def visit(node, stack):
        state[node] = "open"
        stack.append(node)
        for nxt in graph.get(node, ()):
            if state.get(nxt) == "open":
                cycle = stack[stack.index(nxt):]
                k = cycle.index(min(cycle))
                found.add(tuple(cycle[k:] + cycle[:k]))
            elif nxt not in state:
                visit(nxt, stack)
        stack.pop()
        state[node] = "done"

    for node in sorted(graph):
        if node not in state:
            visit(node, [])
    return sorted(found)


def test_the_cycle_finder_finds_a_cycle_and_only_a_cycle():
    assert _cycles({"a": ["b"], "b": ["c"], "c": ["a"], "d": ["a"]}) == [("a", "b", "c")]
    assert _cycles({"a": ["b"], "b": [], "c": ["a", "b"]}) == []


def test_no_import_cycles_anywhere_in_hw_gfx_display_demos():
    graph = _import_graph()
    assert "hw.vector_crt_kernel" in graph["hw.vector_crt"] and "hw" in graph["display.scene"]
    cycles = _cycles(graph)
    assert not cycles, "import cycles:\n" + "\n".join(" -> ".join(c + (c[0],)) for c in cycles)


def test_kernels_import_no_device_module_back():
    graph = _import_graph("any")         # not even lazily, inside a function
    for kernel, device in (("hw.display_processor_kernel", "hw.display_processor"),
                           ("hw.vector_crt_kernel", "hw.vector_crt")):
        assert kernel in graph[device] and device not in graph[kernel]


# Issue 9: no source file over ~600 lines, no function over ~80 (docstrings included).
# None is left over; a file or function that must be longer is listed here at its length,
# with the reason, so it may shrink but not grow.
MAX_FILE_LINES, MAX_FUNCTION_LINES = 600, 80
LONG_FILES: dict[str, int] = {}
LONG_FUNCTIONS: dict[tuple[str, str], int] = {}


def _source_files():
    for package in ("hw", "gfx", "display", "demos"):
        yield from sorted((ROOT / package).rglob("*.py"))


def test_no_source_file_or_function_grows_past_the_size_a_reader_can_hold():
    too_long = []
    for path in _source_files():
        name = path.relative_to(ROOT).as_posix()
        text = path.read_text()
        lines = text.count("\n")
        if lines > LONG_FILES.get(name, MAX_FILE_LINES):
            too_long.append(f"{name}: {lines} lines")
        for node in ast.walk(ast.parse(text)):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                length = node.end_lineno - node.lineno + 1
                if length > LONG_FUNCTIONS.get((name, node.name), MAX_FUNCTION_LINES):
                    too_long.append(f"{name}:{node.lineno} {node.name}(): {length} lines")
    assert not too_long, "split these (or, for a listed one, keep it at its length): " + "; ".join(too_long)
