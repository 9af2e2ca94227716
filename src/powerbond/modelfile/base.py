"""A model file that states only what differs from another: ``base: FILE`` (relative to this file, or
``lib:NAME``), merged before the sections are read (docs/model-files.md "Base files").

The base's sections are taken and this file's merged over them, key by key: a mapping section
(``parameters``, ``tables``, ``inputs``, ``signals``, ``discrete``, ``elements``, ``events``,
``ports``) entry by entry, an instance of ``submodels`` by its ``file``, ``parameters``, ``signals``
and ``tables`` (a new ``file`` keeps only those of the base's parameters and signals the new file
has: a body without pitch takes no wheelbase), the other sections whole; a key set to null is
removed. A base may have a base of its own. The base's relative file names are made absolute, so
the merged text loads from this file's folder.
"""

from __future__ import annotations

from pathlib import Path

from powerbond.errors import ModelError, Problem

from .expansion import MAX_NESTING
from .files import file_status, is_regular_file, name_problem, printable, resolved
from .yaml_files import read_tree as _read_checked

MERGED = ("parameters", "tables", "inputs", "signals", "discrete", "elements", "events", "ports")
INSTANCE_PARTS = ("parameters", "signals", "tables")


def read_tree(path: Path) -> dict:
    """The YAML mapping in ``path`` as plain data (modelfile/yaml_files.py: a regular UTF-8 file of at
    most 50 MB, no tags, no key given twice); a ModelError naming the file and line otherwise."""
    return _read_checked(path)


def resolve_file(file: str, folder: Path, *, where: str = "base") -> Path:
    """``lib:NAME`` in the part library, else ``file`` relative to ``folder``; a name that cannot be a
    file's (a NUL byte, too long) is a ModelError naming ``where``."""
    from .submodel_sections import library_path

    library = library_path(file)
    problem = name_problem(library or folder / file)
    if problem:
        raise ModelError(Problem(f"{printable(file)}: {problem}", where))
    return library or resolved(folder / file)


def with_base(tree: dict, path: Path, *, base_path: Path | None = None, chain: tuple[Path, ...] = ()) -> dict:
    """``tree`` (the YAML of the file at ``path``, with a ``base``) merged over its base's tree;
    ``base_path`` where the caller has resolved the base itself (a built-in vehicle's name)."""
    chain = chain or (resolved(path),)
    given = tree.get("base")
    if base_path is None:
        if not isinstance(given, str) or not given.strip():
            raise ModelError(Problem("base must name a model file (relative to this one, or lib:NAME)", "base"),
                             source=str(path))
        try:
            base_path = resolve_file(given.strip(), path.parent)
        except ModelError as error:
            raise ModelError(error.problems, source=str(path)) from None
    if len(chain) >= MAX_NESTING:
        raise ModelError(Problem(f"base files nest more than {MAX_NESTING} levels deep (the limit)", "base"),
                         source=str(path))
    status, problem = file_status(base_path)
    if status is None:
        raise ModelError(Problem(f"no base file {printable(base_path)} ({problem})", "base"), source=str(path))
    if resolved(base_path) in chain:
        shown = " -> ".join(str(p) for p in (*chain, resolved(base_path)))
        raise ModelError(Problem(f"model files name each other as base in a cycle: {shown}", "base"), source=str(path))
    base = read_tree(base_path)
    if "base" in base:
        base = with_base(base, base_path, chain=(*chain, resolved(base_path)))
    _absolute_files(base, base_path.parent)
    merged = dict(base)
    for key, value in tree.items():
        if key == "base":
            continue
        if value is None:
            merged.pop(key, None)
        elif key in MERGED and isinstance(value, dict) and isinstance(base.get(key), dict):
            merged[key] = _merge(base[key], value)
        elif key == "submodels" and isinstance(value, dict) and isinstance(base.get(key), dict):
            merged[key] = _merge_instances(base[key], value, path.parent)
        else:
            merged[key] = value
    return merged


def swapped_instance(instance: dict, path: Path) -> dict:
    """``instance`` with the file at ``path``: the parameter values and signal connections kept where
    the new file has that parameter or signal input, the others dropped."""
    declared = read_tree(path) if is_regular_file(path) else {}
    if isinstance(declared, dict) and "base" in declared:  # what the new file has includes its base's
        declared = with_base(declared, path)
    swapped = {**instance, "file": str(path)}
    for section in ("parameters", "signals"):
        if isinstance(instance.get(section), dict):
            known = declared.get(section)
            known = known if isinstance(known, dict) else {}
            swapped[section] = {name: value for name, value in instance[section].items() if name in known}
    return swapped


def _merge(base: dict, given: dict) -> dict:
    merged = dict(base)
    for key, value in given.items():
        if value is None:
            merged.pop(key, None)
        else:
            merged[key] = value
    return merged


def _merge_instances(base: dict, given: dict, folder: Path) -> dict:
    merged = dict(base)
    for name, instance in given.items():
        old = base.get(name)
        if instance is None:
            merged.pop(name, None)
            continue
        if not isinstance(instance, dict) or not isinstance(old, dict):
            merged[name] = instance
            continue
        new = dict(old)
        if "file" in instance and instance["file"] != old.get("file"):
            new = swapped_instance(old, resolve_file(str(instance["file"]), folder, where=f"submodel '{name}'"))
        for key, value in instance.items():
            if key in INSTANCE_PARTS and isinstance(value, dict):
                new[key] = _merge(new.get(key) or {}, value)
            elif key != "file":
                new[key] = value
        merged[name] = new
    return merged


def _absolute_files(tree: dict, folder: Path) -> None:
    for section in ("submodels", "tables", "inputs"):
        entries = tree.get(section)
        for entry in entries.values() if isinstance(entries, dict) else ():
            if isinstance(entry, dict) and isinstance(entry.get("file"), str) and not entry["file"].startswith("lib:"):
                entry["file"] = str(resolved(folder / entry["file"]))
