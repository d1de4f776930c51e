"""The import graph of `thorax_ocp`, read from the source (every import, including those inside
functions), and the Architecture page's pipeline figure drawn from it.

    python docs/import_graph.py        # writes docs/figures/architecture.svg

The mkdocs hook (docs/hooks.py) runs the same before every build; tests/test_architecture.py checks
that the graph has no circles.
"""
from __future__ import annotations

import ast
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SOURCE = ROOT / "src" / "thorax_ocp"
FIGURE = ROOT / "docs" / "figures" / "architecture.svg"
#: the figure's column width and row height (inches of the drawing's data units)
COLUMN, ROW = 1.55, 1.25


def module_name(path: Path, source: Path = SOURCE) -> str:
    parts = path.relative_to(source.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def module_imports(source: Path = SOURCE) -> dict[str, set[str]]:
    """Module -> the thorax_ocp modules it imports anywhere in its body (submodules of a package
    imported by `from package import name` count where `name` is a module)."""
    modules = {module_name(p, source): p for p in sorted(source.rglob("*.py"))}
    graph = {}
    for name, path in modules.items():
        package = name if path.name == "__init__.py" else name.rpartition(".")[0]
        targets = set()
        for node in ast.walk(ast.parse(path.read_text(), str(path))):
            if isinstance(node, ast.Import):
                targets |= {alias.name for alias in node.names}
            elif isinstance(node, ast.ImportFrom):
                base = node.module or ""
                if node.level:
                    base = ".".join(package.split(".")[:len(package.split(".")) - node.level + 1] + ([base] if base else []))
                targets.add(base)
                targets |= {f"{base}.{alias.name}" for alias in node.names if f"{base}.{alias.name}" in modules}
        graph[name] = {t for t in targets if t in modules and t != name and t != "thorax_ocp"}
    return graph


def package_of(module: str) -> str:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else parts[0]


def package_graph(graph: dict[str, set[str]] | None = None) -> dict[str, set[str]]:
    """Package (or top-level module) -> the packages it imports."""
    graph = module_imports() if graph is None else graph
    packages: dict[str, set[str]] = {}
    for module, targets in graph.items():
        if module == "thorax_ocp":
            continue
        packages.setdefault(package_of(module), set()).update(package_of(t) for t in targets)
    return {p: targets - {p} for p, targets in packages.items()}


def cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components with more than one node (Tarjan): every import circle."""
    index, low, stack, on_stack, found = {}, {}, [], set(), []

    def visit(node):
        index[node] = low[node] = len(index)
        stack.append(node)
        on_stack.add(node)
        for target in sorted(graph.get(node, ())):
            if target not in index:
                visit(target)
                low[node] = min(low[node], low[target])
            elif target in on_stack:
                low[node] = min(low[node], index[target])
        if low[node] == index[node]:
            component = []
            while True:
                member = stack.pop()
                on_stack.discard(member)
                component.append(member)
                if member == node:
                    break
            if len(component) > 1:
                found.append(sorted(component))

    sys.setrecursionlimit(max(sys.getrecursionlimit(), 10 * len(graph) + 100))
    for node in sorted(graph):
        if node not in index:
            visit(node)
    return found


def layers(graph: dict[str, set[str]]) -> dict[str, int]:
    """Column of each node: the length of its longest chain of imports (a node that imports nothing
    is in column 0), so that every arrow points to the right."""
    depth: dict[str, int] = {}

    def longest(node):
        if node not in depth:
            depth[node] = 1 + max((longest(t) for t in graph.get(node, ())), default=-1)
        return depth[node]

    for node in graph:
        longest(node)
    return depth


def reduction(graph: dict[str, set[str]]) -> dict[str, set[str]]:
    """The transitive reduction of an acyclic graph: the edges no longer chain of edges implies."""
    def reach(node, seen):
        for target in graph.get(node, ()):
            if target not in seen:
                seen.add(target)
                reach(target, seen)
        return seen

    return {node: {t for t in targets if not any(t in reach(o, set()) for o in targets - {t})}
            for node, targets in graph.items()}


def draw(path: Path = FIGURE) -> Path:
    """The pipeline figure: one box a package (or top-level module) with its module count, in columns
    by the longest chain of imports below it, an arrow from each package to the packages that import
    it (the data flows left to right; an import another chain of imports implies is not drawn)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    modules = module_imports()
    packages = package_graph(modules)
    counts: dict[str, int] = {}
    for module in modules:
        if module != "thorax_ocp":
            counts[package_of(module)] = counts.get(package_of(module), 0) + 1
    depth = layers(packages)
    columns: dict[int, list[str]] = {}
    for node in sorted(packages):
        columns.setdefault(depth[node], []).append(node)
    position = {node: (column * COLUMN, -(row - (len(members) - 1) / 2) * ROW)
                for column, members in columns.items() for row, node in enumerate(members)}
    fig, ax = plt.subplots(figsize=(1.45 * len(columns) + 0.6, 3.8))
    for source, targets in sorted(reduction(packages).items()):
        for target in sorted(targets):
            (x0, y0), (x1, y1) = position[target], position[source]
            ax.annotate("", (x1 - 0.5, y1), (x0 + 0.5, y0), zorder=1,
                        arrowprops={"arrowstyle": "-|>", "color": "0.6", "lw": 0.7, "shrinkA": 1, "shrinkB": 1,
                                    "connectionstyle": "arc3,rad=0.15"})
    for node, (x, y) in position.items():
        package = (SOURCE / node).is_dir()
        label = f"{node}/\n{counts[node]} modules" if package else f"{node}.py"
        ax.text(x, y, label, ha="center", va="center", fontsize=8.5, zorder=2,
                bbox={"boxstyle": "round,pad=0.4", "fc": "#e8f0fb" if package else "#fdf1e0",
                      "ec": "#3a6fb0" if package else "#b07a3a", "lw": 1.0})
    ax.set_xlim(-0.75, (len(columns) - 1) * COLUMN + 0.75)
    rows = max(len(m) for m in columns.values())
    ax.set_ylim(-(rows / 2) * ROW - 0.2, (rows / 2) * ROW + 0.2)
    ax.axis("off")
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    matplotlib.rcParams["svg.hashsalt"] = "thorax_ocp"
    fig.savefig(path, format="svg", metadata={"Date": None})
    plt.close(fig)
    return path


if __name__ == "__main__":
    print(f"wrote {draw()}")
