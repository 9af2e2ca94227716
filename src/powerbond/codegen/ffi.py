"""The cffi interface of a generated library's C signatures (codegen/cdef.py), parsed once per cache.

Parsing the signatures (``cffi.FFI().cdef``) imports pycparser and takes about 40 ms in every
process that loads a library. cffi's out-of-line ABI mode writes the parsed types as a small Python
module instead: :func:`interface` emits it once into the cache directory, as
``_powerbond_ffi_<digest>.py`` (the digest of the signatures and of the ``_cffi_backend`` version),
and each later process imports only that module and ``_cffi_backend`` (cffi's compiled core). The
module is cffi's output, written to a temporary file and moved into place like every cache entry
(codegen/compile.py). One that cannot be read back (damaged, or a directory powerbond may not write
to) is parsed in line, as before, and replaced where it can be.
"""

from __future__ import annotations

import hashlib
import importlib.util
import os
from pathlib import Path

from powerbond.codegen.cdef import CDEF


def module_name() -> str:
    """The out-of-line module's name: ``_powerbond_ffi_`` and 16 hex digits of the signatures' and
    the cffi backend's digest."""
    import _cffi_backend

    digest = hashlib.sha256(f"{_cffi_backend.__version__}\n{CDEF}".encode()).hexdigest()[:16]
    return f"_powerbond_ffi_{digest}"


def interface(directory: Path):
    """The FFI of :data:`~powerbond.codegen.cdef.CDEF`: from the out-of-line module in ``directory``,
    written there first if it is not (or not readable); parsed in line where it cannot be written."""
    name = module_name()
    path = Path(directory) / f"{name}.py"
    if path.is_file():
        ffi = _imported(name, path)
        if ffi is not None:
            return ffi
    try:
        _emit(name, path)
    except OSError:
        return parsed()
    return _imported(name, path) or parsed()


def parsed():
    """The FFI parsed in line (imports cffi and pycparser)."""
    import cffi

    ffi = cffi.FFI()
    ffi.cdef(CDEF)
    return ffi


def _emit(name: str, path: Path) -> None:
    import cffi

    builder = cffi.FFI()
    builder.cdef(CDEF)
    builder.set_source(name, None, compiler_verbose=0)   # no "generating …" on stdout
    temporary = path.with_name(f"{path.name}.{os.getpid()}.tmp")
    try:
        builder.emit_python_code(str(temporary))
        os.replace(temporary, path)
    finally:
        temporary.unlink(missing_ok=True)


def _imported(name: str, path: Path):
    """The module's ``ffi``, or None when it does not import or holds no cffi interface."""
    import _cffi_backend

    try:
        spec = importlib.util.spec_from_file_location(name, path)
        module = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(module)
    except Exception:   # a damaged file: the caller writes it anew
        return None
    ffi = getattr(module, "ffi", None)
    return ffi if isinstance(ffi, _cffi_backend.FFI) else None
