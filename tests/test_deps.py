"""Code stamps: what counts as a change of a module's code, and when a stamp is rewritten."""

import json
import os
import textwrap
from pathlib import Path

import pytest

from stochgram.pipeline import deps
from stochgram.pipeline.deps import code_fingerprint, code_stamp

SOURCE = textwrap.dedent(
    '''
    """Module docstring."""
    import math


    def area(r):
        """Area of a disc."""
        return math.pi * r**2  # a comment


    class Disc:
        """A disc."""

        radius = 1.0
    '''
)


@pytest.fixture
def module(tmp_path):
    path = tmp_path / "pkg" / "mod.py"
    path.parent.mkdir()
    path.write_text(SOURCE)
    return path


@pytest.mark.parametrize(
    "edit",
    [
        lambda s: s.replace("# a comment", "# another comment"),
        lambda s: s.replace('"""Area of a disc."""', '"""The area of a disc, in m^2."""'),
        lambda s: s.replace('"""Module docstring."""', ""),
        lambda s: s.replace('    """A disc."""\n\n', ""),
        lambda s: s.replace("math.pi * r**2", "(math.pi\n            * r ** 2)"),
        lambda s: s + "\n\n# trailing\n",
        lambda s: s.replace('"""Module docstring."""', "'''Module docstring.'''"),
    ],
)
def test_comments_docstrings_and_formatting_keep_the_fingerprint(module, edit):
    before = code_fingerprint(module)
    module.write_text(edit(SOURCE))
    assert code_fingerprint(module) == before


@pytest.mark.parametrize(
    "edit",
    [
        lambda s: s.replace("r**2", "r**3"),
        lambda s: s.replace("radius = 1.0", "radius = 2.0"),
        lambda s: s.replace("import math", "import cmath as math"),
        lambda s: s.replace("def area(r)", "def area(r, s=0)"),
        lambda s: s + "\nX = 1\n",
        lambda s: s.replace('"""A disc."""', '"""A disc."""\n    label = "a string"'),
    ],
)
def test_a_change_of_code_changes_the_fingerprint(module, edit):
    before = code_fingerprint(module)
    module.write_text(edit(SOURCE))
    assert code_fingerprint(module) != before


def test_a_stamp_is_rewritten_only_when_the_code_changes(module, tmp_path):
    folder = tmp_path / "stamps"
    stamp = code_stamp(module, tmp_path, folder)
    assert stamp == folder / "pkg" / "mod.py.sha256"
    assert stamp.read_text() == f"{code_fingerprint(module)}  pkg/mod.py\n"
    os.utime(stamp, ns=(1, 1))  # an old stamp
    module.write_text(SOURCE.replace("# a comment", "# edited"))
    assert code_stamp(module, tmp_path, folder).stat().st_mtime_ns == 1
    module.write_text(SOURCE.replace("r**2", "r**3"))
    assert code_stamp(module, tmp_path, folder).stat().st_mtime_ns > 1
    assert not list(folder.rglob("*.tmp"))


@pytest.fixture
def disk_cache(tmp_path):
    """A fresh disk cache in tmp_path (the in-process caches cleared), restored after."""
    saved = dict(deps._disk)
    for f in (deps._tree, deps._imported_cached, deps._fingerprint):
        f.cache_clear()
    deps.use_disk_cache(tmp_path / "parsed.json")
    yield tmp_path / "parsed.json"
    deps._disk.clear()
    deps._disk.update(saved)
    for f in (deps._tree, deps._imported_cached, deps._fingerprint):
        f.cache_clear()


def library(root):
    """A tiny library: pkg/a imports pkg.b and, from pkg, c (not a module yet)."""
    (root / "pkg").mkdir()
    (root / "pkg" / "__init__.py").write_text("")
    (root / "pkg" / "a.py").write_text("from pkg import b, c\n")
    (root / "pkg" / "b.py").write_text("import math\n")
    (root / "script.py").write_text("import pkg.a\n")
    return root / "script.py", root / "pkg"


def restart(path):
    """What a new process sees: empty in-process caches, the disk cache read again."""
    for f in (deps._tree, deps._imported_cached, deps._fingerprint):
        f.cache_clear()
    deps.use_disk_cache(path)


def test_a_new_process_reads_what_the_last_one_parsed(disk_cache, tmp_path, monkeypatch):
    """The second start gets the same modules and fingerprints without parsing a file."""
    script, root = library(tmp_path)
    first = deps.library_modules(script, root, "pkg")
    prints = [deps.code_fingerprint(f) for f in first]
    deps._save_disk_cache()
    restart(disk_cache)
    monkeypatch.setattr(deps.ast, "parse", None)  # any parse would fail
    assert deps.library_modules(script, root, "pkg") == first
    assert [deps.code_fingerprint(f) for f in first] == prints
    assert [Path(f).name for f in first] == ["a.py", "b.py"]


def test_an_edited_or_a_new_module_is_found_through_the_disk_cache(disk_cache, tmp_path):
    """An edited module is parsed again, and a name that becomes a module is found."""
    script, root = library(tmp_path)
    deps.library_modules(script, root, "pkg")
    deps._save_disk_cache()
    (root / "c.py").write_text("import pkg.d\n")  # c is a module now, and imports d
    (root / "d.py").write_text("x = 1\n")
    (root / "b.py").write_text("from pkg import e\n")  # b is edited
    (root / "e.py").write_text("y = 2\n")
    restart(disk_cache)
    found = [Path(f).name for f in deps.library_modules(script, root, "pkg")]
    assert found == ["a.py", "b.py", "c.py", "d.py", "e.py"]


def test_an_unreadable_disk_cache_is_ignored_and_replaced(disk_cache, tmp_path):
    script, root = library(tmp_path)
    disk_cache.write_text("{not json")
    restart(disk_cache)
    assert [Path(f).name for f in deps.library_modules(script, root, "pkg")] == ["a.py", "b.py"]
    deps._save_disk_cache()
    assert json.loads(disk_cache.read_text())["format"] == deps._FORMAT
    assert not list(tmp_path.glob(".*.tmp"))
