"""Code generation: a :class:`~powerbond.equations.program.Program` → a fast :class:`CompiledSystem`.

``compile_program(program, *, key, cache_dir=None, backend="auto")`` builds (or reuses from the disk
cache) a C shared library, falling back to generated Python; ``load_cached(key, *, cache_dir=None)``
reloads a cached build without importing sympy. This package imports sympy only when generating.
"""

from powerbond.codegen.compile import CompilationError, cache_directory, compile_program, load_cached
from powerbond.codegen.compiled import CompiledSystem, FixedStepRun

__all__ = ["CompilationError", "CompiledSystem", "FixedStepRun", "cache_directory", "compile_program", "load_cached"]
