"""Which library modules a workflow script depends on (for Snakemake inputs).

A rule's results depend on the code of the modules its script imports, directly or through
the library's own imports. Declaring exactly those files as the rule's inputs makes
Snakemake rerun the rules that use a module when it is edited, and no others.

Not followed: package ``__init__`` re-exports (importing ``stochgram.x`` runs
``stochgram/__init__.py``, which imports the core modules for convenience only) and
:mod:`stochgram.pipeline.logs` (logging does not change results).

A rule's inputs are not the module files themselves but their *code stamps*
(:func:`code_stamp`): small files holding a hash of the module's normalised syntax tree
(:func:`code_fingerprint`: comments, docstrings and formatting removed). A stamp is
rewritten only when that hash changes, so a comment or docstring edit reruns nothing, and
any change of code reruns exactly the rules that use the module.

What parsing gives (a module's imported names and its fingerprint) can be kept between
processes in a JSON file (:func:`use_disk_cache`), keyed by the hash of each file's bytes: a
Snakemake start otherwise parses the whole library again (about 1.5 s of a 4 s dry run).
"""

from __future__ import annotations

import ast
import atexit
import functools
import hashlib
import json
import os
from pathlib import Path

__all__ = ["code_fingerprint", "code_stamp", "library_modules", "use_disk_cache"]

IGNORED = {"pipeline.logs"}
_FORMAT = 1  # of the disk cache's file
_disk: dict = {"path": None, "entries": {}, "dirty": False}


def use_disk_cache(path: str | Path) -> None:
    """Keep the imported names and fingerprints of parsed modules in the JSON file ``path``
    between processes; it is read now and written when the process exits, if anything was
    added.

    An entry is keyed by the hash of a file's bytes (and, for its imports, by where it sits
    in the package), so an edited module is parsed again. Imported names are kept before
    the check that they are library modules, which is made at every lookup, so a module
    file added later is found. A file that cannot be read or has another format is
    ignored (and replaced on exit).
    """
    path = Path(path).resolve()  # the working directory may change before the exit
    try:
        data = json.loads(path.read_text())
        entries = data["entries"] if data.get("format") == _FORMAT else {}
    except (OSError, ValueError, KeyError, TypeError, AttributeError):
        entries = {}
    if _disk["path"] is None:
        atexit.register(_save_disk_cache)
    _disk.update(path=path, entries=dict(entries), dirty=False)


def _save_disk_cache() -> None:
    path = _disk["path"]
    if path is None or not _disk["dirty"]:
        return
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    tmp.write_text(json.dumps({"format": _FORMAT, "entries": _disk["entries"]}))
    os.replace(tmp, path)  # atomic: a concurrent reader sees the old or the new file
    _disk["dirty"] = False


def _cached(key: str, compute):
    """The disk cache's value of ``key``, or ``compute()`` remembered under it."""
    entries = _disk["entries"]
    if key not in entries:
        entries[key] = compute()
        _disk["dirty"] = _disk["path"] is not None
    return entries[key]


def _file(root: Path, name: str) -> Path | None:
    """File of the library module ``name`` (dotted, without the package), if it exists."""
    if not name:
        return None
    rel = Path(*name.split("."))
    for cand in (root / rel.with_suffix(".py"), root / rel / "__init__.py"):
        if cand.is_file():
            return cand
    return None


def _version(path: Path) -> tuple[Path, str]:
    """A file's identity for the caches: its resolved path and a hash of its bytes (reading
    and hashing cost little next to parsing; a modification time can repeat)."""
    path = path.resolve()
    return path, hashlib.blake2b(path.read_bytes(), digest_size=16).hexdigest()


@functools.lru_cache(maxsize=4096)
def _tree(path: Path, _digest: str) -> ast.Module:
    """The file's syntax tree without docstrings, parsed once per file version (the
    workflow asks about the same modules for each of its rules). Docstrings hold no imports,
    so the import scan reads the same tree as the fingerprint."""
    return _strip_docstrings(ast.parse(path.read_text(), filename=str(path)))


def _imported(path: Path, root: Path, package: str) -> frozenset[str]:
    """Library modules (dotted, without the package) imported anywhere in ``path``."""
    return _imported_cached(*_version(path), root.resolve(), package)


@functools.lru_cache(maxsize=4096)
def _imported_cached(path: Path, digest: str, root: Path, package: str):
    key = f"imports {digest} {path} {root} {package}"
    names = set()
    for full in _cached(key, lambda: _import_names(path, digest, root, package)):
        name = full[len(package) + 1 :]
        if _file(root, name) is not None:
            names.add(name)
    return frozenset(names)


def _import_names(path: Path, digest: str, root: Path, package: str) -> list[str]:
    """Every dotted name under ``package`` that ``path`` imports, or imports from (whether
    or not it is a module: :func:`_imported_cached` checks that)."""
    try:
        parts = list(path.relative_to(root).with_suffix("").parts)
        current = [package, *parts[:-1]]  # the package that contains ``path``
    except ValueError:  # a script outside the library
        current = []
    names = set()
    for node in ast.walk(_tree(path, digest)):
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
        names.update(full for full in mods + subs if full.startswith(package + "."))
    return sorted(names)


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


def _strip_docstrings(tree: ast.AST) -> ast.AST:
    """Remove the docstring of the module and of every class and function in ``tree``."""
    for node in ast.walk(tree):
        if isinstance(node, (ast.Module, ast.ClassDef, ast.FunctionDef, ast.AsyncFunctionDef)):
            body = node.body
            if (
                body
                and isinstance(body[0], ast.Expr)
                and isinstance(body[0].value, ast.Constant)
                and isinstance(body[0].value.value, str)
            ):
                node.body = body[1:]
    return tree


def code_fingerprint(path: str | Path) -> str:
    """SHA-256 of the module's code: its syntax tree without docstrings or positions.

    Comments, docstrings, blank lines, line breaks and quoting style do not change it; any
    change of what the module executes does (a name, a number, an operator, an import).
    """
    return _fingerprint(*_version(Path(path)))


@functools.lru_cache(maxsize=4096)
def _fingerprint(path: Path, digest: str) -> str:
    def compute():
        dump = ast.dump(_tree(path, digest), include_attributes=False)
        return hashlib.sha256(dump.encode()).hexdigest()

    return _cached(f"fingerprint {digest}", compute)


def code_stamp(module: str | Path, root: str | Path, folder: str | Path) -> Path:
    """The stamp file of ``module`` under ``folder``, rewritten only if its code changed.

    Parameters
    ----------
    module : path
        A library module (a file under ``root``).
    root : path
        The directory that holds the library package (e.g. ``workflow``); the stamp's path
        under ``folder`` is the module's path under ``root`` plus ``.sha256``.
    folder : path
        Where the stamps live (the workflow's ``results/code``).

    Returns
    -------
    Path
        The stamp: one line, the fingerprint and the module's path. Its modification time
        moves only when the fingerprint changes, which is what Snakemake compares with
        the outputs' times. The write is atomic (a temporary file renamed), so concurrent
        parsers of the workflow (e.g. cluster jobs) never see a partial stamp.
    """
    rel = Path(module).resolve().relative_to(Path(root).resolve())
    stamp = Path(folder) / f"{rel}.sha256"
    text = f"{code_fingerprint(module)}  {rel}\n"
    if stamp.is_file() and stamp.read_text() == text:
        return stamp
    stamp.parent.mkdir(parents=True, exist_ok=True)
    tmp = stamp.with_name(f".{stamp.name}.{os.getpid()}.tmp")
    tmp.write_text(text)
    os.replace(tmp, stamp)
    return stamp
