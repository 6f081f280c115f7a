"""Which library modules a workflow script depends on (for Snakemake inputs).

A rule's results depend on the code of the modules its script imports, directly or through
the library's own imports. Declaring exactly those files as the rule's inputs makes
Snakemake rerun the rules that use a module when it is edited, and no others.

Not followed: package ``__init__`` re-exports (importing ``stochgram.x`` runs
``stochgram/__init__.py``, which imports the core modules for convenience only) and
:mod:`stochgram.pipeline.logs` (logging does not change results).
"""

from __future__ import annotations

import ast
from pathlib import Path

__all__ = ["library_modules"]

IGNORED = {"pipeline.logs"}


def _file(root: Path, name: str) -> Path | None:
    """File of the library module ``name`` (dotted, without the package), if it exists."""
    if not name:
        return None
    rel = Path(*name.split("."))
    for cand in (root / rel.with_suffix(".py"), root / rel / "__init__.py"):
        if cand.is_file():
            return cand
    return None


def _imported(path: Path, root: Path, package: str) -> set[str]:
    """Library modules (dotted, without the package) imported anywhere in ``path``."""
    try:
        parts = list(path.resolve().relative_to(root.resolve()).with_suffix("").parts)
        current = [package, *parts[:-1]]  # the package that contains ``path``
    except ValueError:  # a script outside the library
        current = []
    names = set()
    for node in ast.walk(ast.parse(path.read_text(), filename=str(path))):
        if isinstance(node, ast.Import):
            mods = [a.name for a in node.names]
            subs = []
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = current[: len(current) - node.level + 1]
                mod = ".".join(base + ([node.module] if node.module else []))
            else:
                mod = node.module or ""
            mods = [mod]
            subs = [f"{mod}.{a.name}" for a in node.names]  # "from pkg import module"
        else:
            continue
        for full in mods + subs:
            if full == package or full.startswith(package + "."):
                name = full[len(package) + 1 :]
                if _file(root, name) is not None:
                    names.add(name)
    return names


def library_modules(script: str | Path, root: str | Path, package: str = "stochgram"):
    """Sorted paths of the library modules ``script`` depends on, transitively.

    Parameters
    ----------
    script : path
        A workflow script (or any Python file).
    root : path
        The library package directory (e.g. ``workflow/stochgram``).
    package : str
        The package's import name.
    """
    root = Path(root)
    todo, seen = [Path(script)], set()
    while todo:
        for name in _imported(todo.pop(), root, package):
            if name in IGNORED:
                continue
            f = _file(root, name)
            if f in seen or f.name == "__init__.py":
                continue
            seen.add(f)
            todo.append(f)
    return sorted(str(p) for p in seen)
