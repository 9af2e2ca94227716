"""Immutable expression trees (the AST of the expression language) and their canonical text.

Nodes (all frozen dataclasses, subclasses of :class:`Expr`)::

    Number(value)                 a float literal (may be negative: ``-2`` parses as Number(-2.0))
    Name(id)                      a variable, possibly dotted: "front.spring.q" is one Name
    Unary(op, operand)            op in '-', '+'
    Binary(op, left, right)       op in '+', '-', '*', '/', '%', '**'
    Compare(first, ops, rest)     chained: a < b <= c  ->  Compare(a, ('<', '<='), (b, c))
    BoolOp(op, values)            op in 'and', 'or'; two or more values (flattened by the parser)
    Not(operand)
    IfElse(body, test, orelse)    Python's ``body if test else orelse``
    Call(func, args)              func is a (possibly dotted) function name

``str(e)`` is canonical, deterministic text with the fewest parentheses that keep the tree, so
``parse(str(e)) == e``. Precedence, lowest first (as in Python)::

    x if c else y  <  or  <  and  <  not  <  comparisons  <  + -  <  * / %  <  unary + -  <  **  <  atoms

``**`` is right-associative and its right operand may be unary (``2**-1``); ``-x**2`` is
``-(x**2)``. The name ``pi`` is the constant π: it stays a Name node but is not in ``names()``.

A chain of binary operators nests on the left (``1 + 1 + … + 1`` with 20000 terms is 20000
Binary nodes deep): ``str``, ``==``, ``hash`` and ``repr`` of a :class:`Binary`, and every walk
in this package (:func:`left_spine`), follow such a chain in a loop, never by recursion; only the
other children (at most :data:`MAX_DEPTH` levels from the parser) are visited recursively.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from typing import Callable, Iterator, Mapping

from .errors import ExpressionError

#: The reserved constant; ``names()`` leaves it out.
PI = "pi"
#: The deepest nesting the parser accepts (parentheses, calls, unary operators, ``**``, ``if``).
MAX_DEPTH = 50

UNARY_OPS = ("-", "+")
BINARY_OPS = ("+", "-", "*", "/", "%", "**")
COMPARE_OPS = ("<", "<=", ">", ">=", "==", "!=")
BOOL_OPS = ("and", "or")

#: Words of the language and Python keywords that may never be (part of) a name.
KEYWORDS = frozenset({"and", "or", "not", "if", "else"})
FORBIDDEN_WORDS = frozenset({
    "lambda", "import", "from", "def", "class", "for", "while", "in", "is", "return", "yield",
    "with", "as", "del", "global", "nonlocal", "pass", "raise", "try", "except", "finally",
    "assert", "async", "await", "break", "continue", "elif", "match", "case", "print", "exec", "eval",
})

_IDENT = re.compile(r"[A-Za-z_][A-Za-z0-9_]*\Z")

# Precedence levels (higher binds tighter).
_IFELSE, _OR, _AND, _NOT, _CMP, _ADD, _MUL, _UNARY, _POW, _ATOM = range(10)
_BINARY_PREC = {"+": _ADD, "-": _ADD, "*": _MUL, "/": _MUL, "%": _MUL, "**": _POW}


def name_problem(name: str) -> str | None:
    """Why ``name`` is not a valid (dotted) name, or None when it is."""
    if not isinstance(name, str) or not name:
        return "empty name"
    for part in name.split("."):
        if not part.isascii() or not _IDENT.match(part):
            return f"invalid name {name!r}"
        if part.startswith("__"):
            return f"dunder names are not allowed: {part!r}"
        if part in KEYWORDS or part in FORBIDDEN_WORDS:
            return f"{part!r} is not allowed in a name"
    return None


def _check_name(name: str) -> None:
    problem = name_problem(name)
    if problem:
        raise ExpressionError(problem)


def _wrap(child: "Expr", minimum: int) -> str:
    text = str(child)
    return f"({text})" if child._prec() < minimum else text


def _format_number(value: float) -> str:
    magnitude = abs(value)
    if math.isinf(magnitude):
        text = "1e999"
    elif magnitude.is_integer() and magnitude < 1e16:
        text = str(int(magnitude))
    else:
        text = repr(magnitude)
    return ("-" + text) if math.copysign(1.0, value) < 0 and value != 0 else text


class Expr:
    """Base class of expression nodes: ``names()``, ``calls()``, ``walk()`` and canonical ``str``."""

    __slots__ = ()

    def children(self) -> tuple["Expr", ...]:
        return ()

    def map_children(self, fn: Callable[["Expr"], "Expr"]) -> "Expr":
        """A copy of this node with ``fn`` applied to each direct child."""
        return self

    def walk(self) -> Iterator["Expr"]:
        """This node and every node below it, depth first, parents before children."""
        stack = [self]
        while stack:
            node = stack.pop()
            yield node
            stack.extend(reversed(node.children()))

    def names(self) -> frozenset[str]:
        """Every variable name used (not function names, not the constant ``pi``); found once per node
        (the nodes are immutable), then kept on it."""
        found = getattr(self, "_names", None)
        if found is None:
            found = frozenset(n.id for n in self.walk() if isinstance(n, Name) and n.id != PI)
            object.__setattr__(self, "_names", found)
        return found

    def calls(self) -> frozenset[str]:
        """Every function name called."""
        return frozenset(n.func for n in self.walk() if isinstance(n, Call))

    def _prec(self) -> int:
        return _ATOM


@dataclass(frozen=True)
class Number(Expr):
    value: float

    def __post_init__(self):
        if isinstance(self.value, bool) or not isinstance(self.value, (int, float)):
            raise TypeError(f"a number must be an int or float, not {type(self.value).__name__}")
        value = float(self.value)
        if math.isnan(value):
            raise ExpressionError("a number may not be NaN")
        object.__setattr__(self, "value", value)

    def _prec(self) -> int:
        return _UNARY if self.value < 0 else _ATOM

    def __str__(self) -> str:
        return _format_number(self.value)


@dataclass(frozen=True)
class Name(Expr):
    id: str

    def __post_init__(self):
        _check_name(self.id)

    def __str__(self) -> str:
        return self.id


@dataclass(frozen=True)
class Unary(Expr):
    op: str
    operand: Expr

    def __post_init__(self):
        if self.op not in UNARY_OPS:
            raise ExpressionError(f"unknown unary operator {self.op!r}")

    def children(self):
        return (self.operand,)

    def map_children(self, fn):
        return Unary(self.op, fn(self.operand))

    def _prec(self) -> int:
        return _UNARY

    def __str__(self) -> str:
        if isinstance(self.operand, Number):  # keep '-(2)' apart from the literal '-2'
            return f"{self.op}({self.operand})"
        text = _wrap(self.operand, _UNARY)
        return f"{self.op} {text}" if text[0] in "+-" else f"{self.op}{text}"


@dataclass(frozen=True, eq=False, repr=False)
class Binary(Expr):
    op: str
    left: Expr
    right: Expr

    def __post_init__(self):
        if self.op not in BINARY_OPS:
            raise ExpressionError(f"unknown binary operator {self.op!r}")

    def children(self):
        return (self.left, self.right)

    def map_children(self, fn):
        return Binary(self.op, fn(self.left), fn(self.right))

    def _prec(self) -> int:
        return _BINARY_PREC[self.op]

    # the dataclass versions recurse down ``left``: these loop along the chain instead
    def __eq__(self, other):
        if other.__class__ is not Binary:
            return NotImplemented
        a, b = self, other
        while a.__class__ is Binary and b.__class__ is Binary:
            if a is b:
                return True
            if a.op != b.op or a.right != b.right:
                return False
            a, b = a.left, b.left
        return a == b

    def __hash__(self) -> int:
        spine = left_spine(self)
        value = hash(spine[-1].left)
        for node in reversed(spine):
            value = hash((node.op, value, node.right))
        return value

    def __repr__(self) -> str:
        spine = left_spine(self)
        parts = [f"Binary(op={node.op!r}, left=" for node in spine] + [repr(spine[-1].left)]
        parts += [f", right={node.right!r})" for node in reversed(spine)]
        return "".join(parts)

    def __str__(self) -> str:
        spine = left_spine(self)
        bottom = spine[-1].left
        parts, opened, prec = [str(bottom)], 0, bottom._prec()
        for node in reversed(spine):
            minimum = _ATOM if node.op == "**" else _BINARY_PREC[node.op]
            if prec < minimum:  # the text so far is the left operand: wrap all of it
                opened += 1
                parts.append(")")
            if node.op == "**":
                parts.append(f"**{_wrap(node.right, _UNARY)}")
            else:
                parts.append(f" {node.op} {_wrap(node.right, minimum + 1)}")
            prec = node._prec()
        return "(" * opened + "".join(parts)


def left_spine(node: Binary) -> list[Binary]:
    """``node``, its left operand, that one's left operand, … while they are :class:`Binary`: the
    chain ``a + b + c`` as ``[(a + b) + c, a + b]`` (its bottom operand is ``spine[-1].left``)."""
    spine = [node]
    while spine[-1].left.__class__ is Binary:
        spine.append(spine[-1].left)
    return spine


@dataclass(frozen=True)
class Compare(Expr):
    first: Expr
    ops: tuple[str, ...]
    rest: tuple[Expr, ...]

    def __post_init__(self):
        object.__setattr__(self, "ops", tuple(self.ops))
        object.__setattr__(self, "rest", tuple(self.rest))
        if not self.ops or len(self.ops) != len(self.rest):
            raise ExpressionError("a comparison needs as many operators as right-hand operands (at least one)")
        for op in self.ops:
            if op not in COMPARE_OPS:
                raise ExpressionError(f"unknown comparison operator {op!r}")

    def children(self):
        return (self.first, *self.rest)

    def map_children(self, fn):
        return Compare(fn(self.first), self.ops, tuple(fn(r) for r in self.rest))

    def _prec(self) -> int:
        return _CMP

    def __str__(self) -> str:
        parts = [_wrap(self.first, _ADD)]
        for op, operand in zip(self.ops, self.rest):
            parts += [op, _wrap(operand, _ADD)]
        return " ".join(parts)


@dataclass(frozen=True)
class BoolOp(Expr):
    op: str
    values: tuple[Expr, ...]

    def __post_init__(self):
        object.__setattr__(self, "values", tuple(self.values))
        if self.op not in BOOL_OPS:
            raise ExpressionError(f"unknown boolean operator {self.op!r}")
        if len(self.values) < 2:
            raise ExpressionError(f"'{self.op}' needs at least two operands")

    def children(self):
        return self.values

    def map_children(self, fn):
        return BoolOp(self.op, tuple(fn(v) for v in self.values))

    def _prec(self) -> int:
        return _OR if self.op == "or" else _AND

    def __str__(self) -> str:
        minimum = _AND if self.op == "or" else _NOT
        return f" {self.op} ".join(_wrap(v, minimum) for v in self.values)


@dataclass(frozen=True)
class Not(Expr):
    operand: Expr

    def children(self):
        return (self.operand,)

    def map_children(self, fn):
        return Not(fn(self.operand))

    def _prec(self) -> int:
        return _NOT

    def __str__(self) -> str:
        return f"not {_wrap(self.operand, _NOT)}"


@dataclass(frozen=True)
class IfElse(Expr):
    body: Expr
    test: Expr
    orelse: Expr

    def children(self):
        return (self.body, self.test, self.orelse)

    def map_children(self, fn):
        return IfElse(fn(self.body), fn(self.test), fn(self.orelse))

    def _prec(self) -> int:
        return _IFELSE

    def __str__(self) -> str:
        return f"{_wrap(self.body, _OR)} if {_wrap(self.test, _OR)} else {_wrap(self.orelse, _IFELSE)}"


@dataclass(frozen=True)
class Call(Expr):
    func: str
    args: tuple[Expr, ...]

    def __post_init__(self):
        object.__setattr__(self, "args", tuple(self.args))
        _check_name(self.func)

    def children(self):
        return self.args

    def map_children(self, fn):
        return Call(self.func, tuple(fn(a) for a in self.args))

    def __str__(self) -> str:
        return f"{self.func}({', '.join(str(a) for a in self.args)})"


def substitute_names(expr: Expr, mapping: Mapping[str, Expr | str],
                     *, calls: Mapping[str, str] | None = None) -> Expr:
    """``expr`` with each Name in ``mapping`` replaced (a str value means that Name).

    ``calls`` optionally renames functions. The constant ``pi`` is never replaced.
    """
    replacements = {key: Name(value) if isinstance(value, str) else value for key, value in mapping.items()}
    for key, value in replacements.items():
        if not isinstance(value, Expr):
            raise TypeError(f"replacement for {key!r} must be an Expr or a name, not {type(value).__name__}")
    renames = dict(calls or {})

    def visit(node: Expr) -> Expr:
        if isinstance(node, Name):
            return node if node.id == PI else replacements.get(node.id, node)
        if isinstance(node, Call):
            return Call(renames.get(node.func, node.func), tuple(visit(a) for a in node.args))
        if isinstance(node, Binary):  # along the chain in a loop
            spine = left_spine(node)
            result = visit(spine[-1].left)
            for link in reversed(spine):
                result = Binary(link.op, result, visit(link.right))
            return result
        return node.map_children(visit)

    return visit(expr)
