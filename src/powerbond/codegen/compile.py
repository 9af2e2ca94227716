"""Compiling a Program to a shared library (or, failing that, to Python) with an on-disk cache.

Cache layout in the cache directory (env ``POWERBOND_CACHE_DIR``, else ``$XDG_CACHE_HOME/powerbond``,
else ``~/.cache/powerbond``)::

    <key>.c.json                    metadata of the C build (points to the library)
    <key>-<source hash>.so          the library; its name changes whenever the source does
    <key>.python.json / <key>-<hash>.py   the same for the Python fallback

Everything is written to a temporary file first and moved into place with ``os.replace``, so a
concurrent process sees either the old or the new complete file. ``load_cached`` reads only JSON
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

from powerbond.codegen.compiled import FORMAT_VERSION, CompiledSystem, load_system

CFLAGS = ("-O2", "-fPIC", "-shared", "-std=c99")
LIBS = ("-lm",)
BACKENDS = ("auto", "c", "python")


class CompilationError(RuntimeError):
    """The C backend was requested explicitly and could not be built."""


def cache_directory(cache_dir: str | os.PathLike | None = None) -> Path:
    """The cache directory: the argument, env ``POWERBOND_CACHE_DIR``, ``$XDG_CACHE_HOME/powerbond``, ``~/.cache/powerbond``."""
    if cache_dir is not None:
        return Path(cache_dir)
    if os.environ.get("POWERBOND_CACHE_DIR"):
        return Path(os.environ["POWERBOND_CACHE_DIR"])
    if os.environ.get("XDG_CACHE_HOME"):
        return Path(os.environ["XDG_CACHE_HOME"]) / "powerbond"
    return Path.home() / ".cache" / "powerbond"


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
        words = shlex.split(cc)
        return words if words and shutil.which(words[0]) else None
    for name in ("cc", "gcc"):
        if shutil.which(name):
            return [name]
    return None


def _meta_path(directory: Path, key: str, backend: str) -> Path:
    return directory / f"{safe_key(key)}.{backend}.json"


def _write_atomic(path: Path, data: bytes) -> None:
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(data)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def _metadata(program, layout, *, backend: str, artifact: str, source_hash: str, exact: bool) -> dict:
    def names(given, n, prefix):
        given = tuple(given)
        return list(given) if len(given) == n else [f"{prefix}{i}" for i in range(n)]

    return {
        "format": FORMAT_VERSION,
        "backend": backend,
        "artifact": artifact,
        "source_hash": source_hash,
        "n_states": len(program.states),
        "n_quadratures": program.n_quadratures,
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
    }


def load_cached(key: str, *, cache_dir: str | os.PathLike | None = None) -> CompiledSystem | None:
    """The cached system for ``key`` (C preferred over Python), or ``None``. Does not import sympy."""
    directory = cache_directory(cache_dir)
    for backend in ("c", "python"):
        system = _load_entry(_meta_path(directory, key, backend))
        if system is not None:
            return system
    return None


def _load_entry(meta_path: Path, source_hash: str | None = None) -> CompiledSystem | None:
    try:
        meta = json.loads(meta_path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    if meta.get("format") != FORMAT_VERSION or (source_hash is not None and meta.get("source_hash") != source_hash):
        return None
    artifact = meta_path.parent / meta["artifact"]
    if not artifact.is_file():
        return None
    try:
        return load_system(meta, artifact)
    except OSError:
        return None


def compile_program(program, *, key: str, cache_dir: str | os.PathLike | None = None, backend: str = "auto") -> CompiledSystem:
    """Compile ``program`` (cached under ``key`` + a hash of the generated source and flags).

    ``backend``: ``"c"`` (raise :class:`CompilationError` if it cannot be built), ``"python"``, or
    ``"auto"`` (C, else the Python backend with a warning that says why).
    """
    if backend not in BACKENDS:
        raise ValueError(f"unknown backend {backend!r}; choose one of {', '.join(BACKENDS)}")
    from powerbond.codegen.c_source import CSourceWriter

    directory = cache_directory(cache_dir)
    directory.mkdir(parents=True, exist_ok=True)
    reason = ""
    if backend in ("auto", "c"):
        writer = CSourceWriter(program)
        source = writer.source()
        digest = hashlib.sha256("\n".join([source, *CFLAGS, *LIBS, str(FORMAT_VERSION)]).encode()).hexdigest()
        meta_path = _meta_path(directory, key, "c")
        cached = _load_entry(meta_path, digest)
        if cached is not None:
            return cached
        try:
            artifact = _build_library(source, directory, f"{safe_key(key)}-{digest[:16]}")
            meta = _metadata(program, writer.layout, backend="c", artifact=artifact.name, source_hash=digest,
                             exact=program.jacobian is not None)
            _write_atomic(meta_path, json.dumps(meta, indent=1).encode())
            return load_system(meta, artifact)
        except (CompilationError, OSError) as exc:
            if backend == "c":
                raise CompilationError(f"cannot build the C backend: {exc}") from exc
            reason = str(exc)
    return _python_system(program, key, directory, reason)


def _build_library(source: str, directory: Path, stem: str) -> Path:
    cc = find_compiler()
    if cc is None:
        raise CompilationError(
            f"no C compiler found (CC={os.environ.get('CC', '')!r}, and neither 'cc' nor 'gcc' on PATH); "
            "install gcc (e.g. 'apt-get install gcc') or set CC to a C99 compiler")
    target = directory / f"{stem}.so"
    with tempfile.TemporaryDirectory(dir=directory, prefix=".build-") as tmp:
        c_file = Path(tmp) / f"{stem}.c"
        c_file.write_text(source, encoding="utf-8")
        out = Path(tmp) / f"{stem}.so"
        cmd = [*cc, *CFLAGS, "-o", str(out), str(c_file), *LIBS]
        try:
            proc = subprocess.run(cmd, capture_output=True, text=True, timeout=1800)
        except (OSError, subprocess.TimeoutExpired) as exc:
            raise CompilationError(f"running {' '.join(cc)} failed: {exc}; install gcc or set CC") from exc
        if proc.returncode != 0 or not out.is_file():
            tail = (proc.stderr or proc.stdout or "")[-2000:]
            raise CompilationError(f"{' '.join(cmd[:1])} exited with {proc.returncode}:\n{tail}")
        os.replace(out, target)
        os.replace(c_file, directory / f"{stem}.c")
    return target


def _python_system(program, key: str, directory: Path, reason: str) -> CompiledSystem:
    from powerbond.codegen.layout import build_layout
    from powerbond.codegen.python_backend import python_source

    source = python_source(program)
    digest = hashlib.sha256((source + str(FORMAT_VERSION)).encode()).hexdigest()
    if reason:
        warnings.warn(
            f"powerbond: falling back to the slow Python backend because the C backend could not be built: "
            f"{reason}. Install a C compiler (gcc) or set CC to one to get the fast compiled backend.",
            RuntimeWarning, stacklevel=3)
    meta_path = _meta_path(directory, key, "python")
    cached = _load_entry(meta_path, digest)
    if cached is not None:
        return cached
    artifact = directory / f"{safe_key(key)}-{digest[:16]}.py"
    _write_atomic(artifact, source.encode("utf-8"))
    meta = _metadata(program, build_layout(program), backend="python", artifact=artifact.name, source_hash=digest,
                     exact=program.jacobian is not None)
    _write_atomic(meta_path, json.dumps(meta, indent=1).encode())
    return load_system(meta, artifact)
