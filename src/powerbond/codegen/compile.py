"""Compiling a Program to a shared library (or, failing that, to Python) with an on-disk cache.

Cache layout in the cache directory (env ``POWERBOND_CACHE_DIR``, else ``$XDG_CACHE_HOME/powerbond``,
else ``~/.cache/powerbond``)::

    <key>.c.json                    metadata of the C build (points to the library)
    <key>-<source hash>.so          the library; its name changes whenever the source does (a
                                    rebuild over an existing file gets a fresh ``-<random>`` suffix,
                                    so a process never reopens a replaced library by its old name)
    <key>.python.json / <key>-<hash>.py   the same for the Python fallback
    _powerbond_ffi_<digest>.py      the libraries' C signatures, parsed once by cffi (codegen/ffi.py)

Each artefact carries the digest of its metadata (``pb_description()`` appended to the C source,
``DESCRIPTION`` to the Python module), checked on loading along with its dimensions.

Everything is written to a temporary file first and moved into place with ``os.replace``, so a
concurrent process sees either the old or the new complete file, and the metadata is written last.
Nothing is loaded before it is verified (``cache.py``): the metadata's shape and checksum, its key,
its agreement with the model being compiled, and the artefact's sha256. A damaged entry is rebuilt
with a :class:`~powerbond.errors.PowerbondWarning` that names it. ``load_cached`` reads only JSON
and the library (or the generated Python file): it never imports sympy.
"""

from __future__ import annotations

import hashlib
import json
import os
import re
import shlex
import shutil
import subprocess
import tempfile
import warnings
from pathlib import Path

from powerbond.codegen.cache import (DamagedEntry, description_digest, mismatch, read_metadata, seal, usable_directory,
                                     verified_artifact)
from powerbond.codegen.compiled import FORMAT_VERSION, CompiledSystem, load_system
from powerbond.errors import ModelError, PowerbondWarning, Problem

CFLAGS = ("-O2", "-fno-math-errno", "-fPIC", "-shared", "-std=c99")
LIBS = ("-lm",)
BACKENDS = ("auto", "c", "python")


class CompilationError(ModelError, RuntimeError):
    """The C backend was requested explicitly and could not be built (a problem of the environment:
    no compiler, a compiler that fails); the message says what to do. A :class:`ModelError`, so
    the command line exits with code 2."""

    def __init__(self, message: str):
        super().__init__(Problem(message, "C backend"))


def cache_directory(cache_dir: str | os.PathLike | None = None) -> Path:
    """The cache directory: the argument, env ``POWERBOND_CACHE_DIR``, ``$XDG_CACHE_HOME/powerbond``, ``~/.cache/powerbond``."""
    return _cache_location(cache_dir)[0]


def _cache_location(cache_dir) -> tuple[Path, str]:
    """The cache directory and where its path came from (for messages)."""
    if cache_dir is not None:
        return Path(cache_dir).expanduser(), "given as cache_dir"
    if os.environ.get("POWERBOND_CACHE_DIR"):
        return Path(os.environ["POWERBOND_CACHE_DIR"]).expanduser(), "from POWERBOND_CACHE_DIR"
    if os.environ.get("XDG_CACHE_HOME"):
        return Path(os.environ["XDG_CACHE_HOME"]).expanduser() / "powerbond", "from XDG_CACHE_HOME"
    return Path.home() / ".cache" / "powerbond", "the default"


def safe_key(key: str) -> str:
    """``key`` as a file-name stem: kept when it is ``[A-Za-z0-9_.-]{1,80}``, else sanitised plus a hash."""
    if re.fullmatch(r"[A-Za-z0-9_][A-Za-z0-9_.-]{0,79}", key):
        return key
    stem = re.sub(r"[^A-Za-z0-9_.-]", "_", key)[:40].lstrip(".")
    return f"{stem}-{hashlib.sha256(key.encode()).hexdigest()[:16]}"


def find_compiler() -> list[str] | None:
    """The C compiler command: env ``CC`` (split like a shell word list) if set, else ``cc``, else ``gcc``."""
    cc = os.environ.get("CC")
    if cc:
        try:
            words = shlex.split(cc)
        except ValueError:  # unbalanced quotes
            return None
        return words if words and shutil.which(words[0]) else None
    for name in ("cc", "gcc"):
        if shutil.which(name):
            return [name]
    return None


def _no_compiler_reason() -> str:
    cc = os.environ.get("CC")
    try:
        words = shlex.split(cc or "")
    except ValueError:
        return f"no C compiler found (CC={cc!r} has unbalanced quotes)"
    found = f"CC={cc!r}: {words[0]!r} is not a program on PATH" if words else "neither 'cc' nor 'gcc' is on PATH"
    return f"no C compiler found ({found})"


def _meta_path(directory: Path, key: str, backend: str) -> Path:
    return directory / f"{safe_key(key)}.{backend}.json"


def _write_atomic(path: Path, data: bytes) -> None:
    if path.is_dir() and not path.is_symlink():  # a directory where this entry's file belongs
        shutil.rmtree(path)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def _metadata(program, layout, *, key: str, backend: str, artifact: str, source_hash: str, exact: bool) -> dict:
    def names(given, n, prefix):
        given = tuple(given)
        return list(given) if len(given) == n else [f"{prefix}{i}" for i in range(n)]

    return {
        "format": FORMAT_VERSION,
        "backend": backend,
        "key": key,
        "artifact": artifact,
        "source_hash": source_hash,
        "n_states": len(program.states),
        "n_quadratures": program.n_quadratures,
        "stiff_states": list(program.stiff_states),
        "n_outputs": len(program.outputs),
        "n_parameters": len(program.parameters),
        "n_breakpoints": len(program.breakpoints),
        "n_work": layout.n_work,
        "state_names": names(program.state_names, len(program.states), "x"),
        "output_names": names(program.output_names, len(program.outputs), "y"),
        "parameter_names": names(program.parameter_names, len(program.parameters), "p"),
        "block_labels": [b.block.label or f"block {b.index}" for b in layout.blocks],
        "exact_jacobian": exact,
        "event_names": [e.name for e in program.events],
        "event_directions": [2 if e.initial else e.direction for e in program.events],
        "discrete_names": list(program.discrete_names),
        "law_checks": [list(check) for check in getattr(program, "law_checks", ())],
    }


def load_cached(key: str, *, cache_dir: str | os.PathLike | None = None) -> CompiledSystem | None:
    """The cached system for ``key`` (C preferred over Python), or ``None``. Does not import sympy.

    A damaged entry counts as absent here: :func:`compile_program` rebuilds it and warns.
    """
    directory = cache_directory(cache_dir)
    for backend in ("c", "python"):
        try:
            system = _load_entry(directory, key, backend)
        except DamagedEntry:
            system = None
        if system is not None:
            return system
    return None


def _load_entry(directory: Path, key: str, backend: str, *, source_hash: str | None = None,
                wanted: dict | None = None) -> CompiledSystem | None:
    """The verified entry, or None when there is none (or a stale one); :class:`DamagedEntry` when it
    is damaged or does not match ``wanted`` (the metadata the model being compiled would have)."""
    meta = read_metadata(_meta_path(directory, key, backend), key=key, backend=backend)
    if meta is None or (source_hash is not None and meta["source_hash"] != source_hash):
        return None
    problem = mismatch(meta, wanted) if wanted is not None else None
    if problem:
        raise DamagedEntry(problem, directory / meta["artifact"])
    artifact, data = verified_artifact(meta, directory)
    if backend == "python" and python_source_hash(data) != meta["source_hash"]:
        raise DamagedEntry(f"its module {artifact.name} is not the source it was generated as", artifact)
    try:
        source = data.decode("utf-8") if backend == "python" else None
        system = load_system(meta, artifact, source=source)
    except Exception as error:  # verified, so only a foreign or hand-made artefact gets here
        raise DamagedEntry(f"its artefact {artifact.name} cannot be loaded ({type(error).__name__}: {error})",
                           artifact) from None
    if system.description != description_digest(meta):
        raise DamagedEntry(f"its metadata does not describe its artefact {artifact.name} (changed and sealed again)",
                           artifact)
    return system


def _rebuilding(directory: Path, key: str, backend: str, damage: DamagedEntry) -> None:
    warnings.warn(f"the compile cache entry '{_meta_path(directory, key, backend)}' is damaged: {damage.reason}; "
                  "rebuilding it", PowerbondWarning, stacklevel=3)


def _cached_or_damage(directory: Path, key: str, backend: str, digest: str, wanted: dict):
    """``(system, None)`` from a good entry, ``(None, damaged artefact or None)`` otherwise (warned)."""
    try:
        return _load_entry(directory, key, backend, source_hash=digest, wanted=wanted), None
    except DamagedEntry as damage:
        _rebuilding(directory, key, backend, damage)
        return None, damage.artifact


def compile_program(program, *, key: str, cache_dir: str | os.PathLike | None = None, backend: str = "auto") -> CompiledSystem:
    """Compile ``program`` (cached under ``key`` + a hash of the generated source and flags).

    ``backend``: ``"c"`` (raise :class:`CompilationError` if it cannot be built), ``"python"``, or
    ``"auto"`` (C, else the Python backend with a warning that says why). A cache directory that
    cannot be used is a :class:`ModelError` saying what to do.
    """
    if backend not in BACKENDS:
        raise ValueError(f"unknown backend {backend!r}; choose one of {', '.join(BACKENDS)}")
    from powerbond.codegen.c_source import CSourceWriter

    directory = usable_directory(*_cache_location(cache_dir))
    reason = ""
    if backend in ("auto", "c"):
        writer = CSourceWriter(program)
        wanted = _metadata(program, writer.layout, key=key, backend="c", artifact="", source_hash="",
                           exact=program.jacobian is not None)
        source = _generated(writer.source) + (f'\nconst char *pb_description(void) {{ return '
                                              f'"{description_digest(wanted)}"; }}\n')
        digest = hashlib.sha256("\n".join([source, *CFLAGS, *LIBS, str(FORMAT_VERSION)]).encode()).hexdigest()
        wanted["source_hash"] = digest
        cached, damaged = _cached_or_damage(directory, key, "c", digest, wanted)
        if cached is not None:
            return cached
        try:
            artifact, data = _build_library(source, directory, f"{safe_key(key)}-{digest[:16]}")
            meta = seal(dict(wanted, artifact=artifact.name), data)
            _write_atomic(_meta_path(directory, key, "c"), json.dumps(meta, indent=1).encode())
            _discard(damaged, keep=artifact)
            return load_system(meta, artifact)
        except (CompilationError, OSError, ValueError) as exc:
            if backend == "c":
                if isinstance(exc, CompilationError):
                    raise
                raise CompilationError(f"the library could not be written or loaded ({exc}); use the Python "
                                       "backend (--backend python)") from exc
            reason = str(exc.problems[0].message if isinstance(exc, CompilationError) else exc)
    return _python_system(program, key, directory, reason)


def python_source_hash(source: bytes) -> str:
    """The ``source_hash`` of a generated Python module (its text and the format version)."""
    return hashlib.sha256(source + str(FORMAT_VERSION).encode()).hexdigest()


def _generated(write):
    """``write()`` (a code generator); a ModelError when the equations nest too deeply for it."""
    try:
        return write()
    except RecursionError:
        raise ModelError(Problem("the equations are nested too deeply to generate code (Python's recursion "
                                 "limit); split the most deeply nested law with signals or parameters",
                                 "code generation")) from None


def _discard(artifact: Path | None, *, keep: Path) -> None:
    """Remove a damaged entry's artefact once its replacement is in place (a process that has it
    open keeps its copy: unlinking never changes a mapped file)."""
    if artifact is None or artifact == keep:
        return
    for path in (artifact, artifact.with_suffix(".c")) if artifact.suffix == ".so" else (artifact,):
        try:
            path.unlink()
        except OSError:  # gone already, or not ours to remove
            pass


def _build_library(source: str, directory: Path, stem: str) -> tuple[Path, bytes]:
    """The library built from ``source`` as ``<stem>.so`` (compiled under a temporary name, then
    moved into place) and its bytes as built."""
    cc = find_compiler()
    if cc is None:
        raise CompilationError(
            f"{_no_compiler_reason()}; install gcc (e.g. 'apt-get install gcc'), set CC to a C99 compiler, "
            "or use the Python backend (--backend python)")
    target = directory / f"{stem}.so"
    if target.exists():  # never replace a library under a name this or another process may have loaded
        stem = f"{stem}-{os.urandom(4).hex()}"
        target = directory / f"{stem}.so"
    with tempfile.TemporaryDirectory(dir=directory, prefix=".build-") as tmp:
        c_file = Path(tmp) / f"{stem}.c"
        c_file.write_text(source, encoding="utf-8")
        out = Path(tmp) / f"{stem}.so"
        cmd = [*cc, *CFLAGS, "-o", str(out), str(c_file), *LIBS]
        try:
            proc = subprocess.run(cmd, capture_output=True, text=True, timeout=1800)
        except (OSError, subprocess.TimeoutExpired) as exc:
            raise CompilationError(f"running {' '.join(cc)} failed: {exc}; install gcc, set CC to a C99 compiler, "
                                   "or use the Python backend (--backend python)") from exc
        if proc.returncode != 0 or not out.is_file():
            tail = (proc.stderr or proc.stdout or "")[-2000:]
            raise CompilationError(f"{' '.join(cmd[:1])} exited with {proc.returncode}:\n{tail}")
        data = out.read_bytes()
        os.replace(out, target)
        os.replace(c_file, directory / f"{stem}.c")
    return target, data


def _python_system(program, key: str, directory: Path, reason: str) -> CompiledSystem:
    from powerbond.codegen.layout import build_layout
    from powerbond.codegen.python_backend import python_source

    wanted = _metadata(program, build_layout(program), key=key, backend="python", artifact="", source_hash="",
                       exact=program.jacobian is not None)
    source = _generated(lambda: python_source(program)) + f'DESCRIPTION = "{description_digest(wanted)}"\n'
    digest = python_source_hash(source.encode("utf-8"))
    if reason:
        warnings.warn(
            f"powerbond: falling back to the slow Python backend because the C backend could not be built: "
            f"{reason}. Install a C compiler (gcc) or set CC to one to get the fast compiled backend.",
            RuntimeWarning, stacklevel=3)
    artifact = directory / f"{safe_key(key)}-{digest[:16]}.py"
    wanted.update(artifact=artifact.name, source_hash=digest)
    cached, _ = _cached_or_damage(directory, key, "python", digest, wanted)
    if cached is not None:
        return cached
    data = source.encode("utf-8")
    meta = seal(wanted, data)
    try:
        _write_atomic(artifact, data)
        _write_atomic(_meta_path(directory, key, "python"), json.dumps(meta, indent=1).encode())
    except OSError as error:
        raise ModelError(Problem(f"cannot be written ({error.strerror or error}); free some space or set "
                                 "POWERBOND_CACHE_DIR to a writable directory",
                                 f"compile cache directory '{directory}'")) from None
    return load_system(meta, artifact, source=source)
