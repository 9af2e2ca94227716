"""Naming and memory layout shared by the C and Python code generators.

Every symbol of a :class:`~powerbond.equations.program.Program` gets a target-language name:
time → ``t``, state i → ``x[i]``, parameter i → ``p[i]``, the k-th step target (assignment
targets, block unknowns, block inner targets, jacobian-step targets, in program order) → ``v<k>``.
Implicit block b owns ``work[offset_b : offset_b + n_b]`` (its warm start, the last solution); a
linear block (``ImplicitBlock.is_linear``) also owns ``lu_cache_size(n_b, len(keys_b))`` doubles from
``work[cache_b]``, after every warm start: the last Jacobian it factored, its LU and, where the
Jacobian reads parameters alone, the values of those parameters (``keys_b``) it was made with
(``pb_newton_linear``).
Inside a block's residual function the unknowns are ``u[j]`` and the earlier targets the block
reads are captured by value as ``c[j]``.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import sympy

from powerbond.codegen.printing import as_sympy
from powerbond.equations.program import Assign, ImplicitBlock, JacobianStep, Program


@dataclass(frozen=True)
class BlockLayout:
    """Where block ``index`` keeps its warm start (and, linear, its LU: ``cache``, else None), which
    earlier targets it reads and, where its Jacobian reads parameters alone, their indices (``keys``)."""

    index: int
    block: ImplicitBlock
    offset: int
    captured: tuple[sympy.Symbol, ...]
    cache: int | None = None
    keys: tuple[int, ...] | None = None

    @property
    def size(self) -> int:
        return len(self.block.unknowns)

    def local_names(self, names: dict[sympy.Symbol, str]) -> dict[sympy.Symbol, str]:
        """Names inside the block's residual function: unknowns ``u[j]``, captured ``c[j]``."""
        local = dict(names)
        local.update({u: f"u[{j}]" for j, u in enumerate(self.block.unknowns)})
        local.update({s: f"c[{j}]" for j, s in enumerate(self.captured)})
        return local


@dataclass(frozen=True)
class Layout:
    names: dict[sympy.Symbol, str]
    blocks: tuple[BlockLayout, ...]
    n_work: int
    block_max: int
    jacobian_entries: tuple[tuple[int, int, sympy.Expr], ...] | None


def _free(exprs) -> set[sympy.Symbol]:
    out: set[sympy.Symbol] = set()
    for e in exprs:
        out |= as_sympy(e).free_symbols
    return out


def build_layout(program: Program) -> Layout:
    """Name every symbol of ``program``; raise ``ValueError`` for a malformed program."""
    n = len(program.states)
    if len(program.derivatives) != n:
        raise ValueError(f"program has {n} states but {len(program.derivatives)} derivatives")
    names: dict[sympy.Symbol, str] = {program.time: "t"}
    for i, s in enumerate(program.states):
        _define(names, s, f"x[{i}]")
    for i, s in enumerate(program.parameters):
        _define(names, s, f"p[{i}]")
    order: dict[sympy.Symbol, int] = {}

    def target(sym):
        order[sym] = len(order)
        _define(names, sym, f"v{order[sym]}")

    blocks: list[BlockLayout] = []
    offset = 0
    for step in program.steps:
        if isinstance(step, Assign):
            target(step.target)
        elif isinstance(step, ImplicitBlock):
            m = len(step.unknowns)
            if m == 0 or len(step.residuals) != m or len(step.jacobian) != m or any(len(r) != m for r in step.jacobian):
                raise ValueError(f"implicit block {step.label!r}: needs as many residuals as unknowns and an m x m jacobian")
            before = set(order)
            for u in step.unknowns:
                target(u)
            for a in step.inner:
                target(a.target)
            exprs = [a.expr for a in step.inner] + list(step.residuals) + [e for row in step.jacobian for e in row]
            captured = sorted((s for s in _free(exprs) if s in before), key=order.__getitem__)
            blocks.append(BlockLayout(len(blocks), step, offset, tuple(captured)))
            offset += m
        else:
            raise TypeError(f"unknown program step {step!r}")
    for step in program.jacobian_steps:
        for symbol in jacobian_targets(step):
            target(symbol)
    entries = None
    if program.jacobian is not None:
        entries = tuple((int(i), int(j), e) for i, j, e in program.jacobian)
        for i, j, _ in entries:
            if not (0 <= i < n and 0 <= j < n):
                raise ValueError(f"jacobian entry ({i}, {j}) outside the {n} x {n} matrix")
    block_max = max((b.size for b in blocks), default=1)
    index = {symbol: i for i, symbol in enumerate(program.parameters)}
    for k, b in enumerate(blocks):
        if b.block.is_linear():
            read = _free(e for row in b.block.jacobian for e in row)
            keys = tuple(sorted(index[s] for s in read)) if all(s in index for s in read) else None
            blocks[k] = replace(b, cache=offset, keys=keys)
            offset += lu_cache_size(b.size, len(keys or ()))
    return Layout(names, tuple(blocks), offset, block_max, entries)


def lu_cache_size(m: int, n_keys: int) -> int:
    """Doubles of a linear block's LU cache: a flag, the Jacobian factored, its LU, pivots and keys."""
    return 1 + 2 * m * m + m + n_keys


def jacobian_targets(step: JacobianStep) -> tuple[sympy.Symbol, ...]:
    """The symbols a Jacobian step defines: an assignment's target, a block sensitivity's slopes."""
    if isinstance(step, Assign):
        return (step.target,)
    return tuple(symbol for column in step.targets for symbol in column)


def _define(names: dict, sym, name: str) -> None:
    if not isinstance(sym, sympy.Symbol):
        raise ValueError(f"{sym!r} is not a symbol")
    if sym in names:
        raise ValueError(f"symbol {sym.name!r} is defined twice (as {names[sym]} and {name})")
    names[sym] = name


def block_by_step(layout: Layout) -> dict[int, BlockLayout]:
    """``id(step) → BlockLayout`` to find a block's layout while walking ``program.steps``."""
    return {id(b.block): b for b in layout.blocks}


def dimensions(program: Program, layout: Layout) -> tuple[int, ...]:
    """The counts ``compiled.DIMENSIONS`` names, which a generated artefact reports about itself."""
    return (len(program.states), program.n_quadratures, len(program.outputs), len(program.parameters),
            layout.n_work, len(program.breakpoints), len(program.events))
