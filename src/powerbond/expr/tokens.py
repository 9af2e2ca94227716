"""Tokenizer of the expression language: text -> list of :class:`Token` (ending with an END token).

Tokens::

    NUMBER   digits [. digits] [e|E [+|-] digits]   or   . digits [exponent]     (1, 2.5, 1e-3, .5, 1.)
    NAME     ident (. ident)*     ident = [A-Za-z_][A-Za-z0-9_]*, no '__' prefix, not a keyword
    KEYWORD  and or not if else
    OP       ** * / % + - < <= > >= == != ( ) ,

Spaces, tabs and newlines separate tokens. Everything else (quotes, brackets, '=', ';', ':', '@',
'&', '|', '^', '~', '<<', '>>', '//', '\\', non-ASCII, Python keywords like ``lambda``/``import``)
is an :class:`ExpressionError` with the 1-based column of the offending character.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from .errors import ExpressionError
from .nodes import FORBIDDEN_WORDS, KEYWORDS

_NUMBER = re.compile(r"(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][+-]?[0-9]+)?")
_IDENT = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")
_OPERATORS = ("**", "<=", ">=", "==", "!=", "*", "/", "%", "+", "-", "<", ">", "(", ")", ",")
_REJECTED = {
    "//": "floor division '//' is not supported",
    "<<": "bit operator '<<' is not supported",
    ">>": "bit operator '>>' is not supported",
    "&": "bit operator '&' is not supported (use 'and')",
    "|": "bit operator '|' is not supported (use 'or')",
    "^": "operator '^' is not supported (use '**' for powers)",
    "~": "bit operator '~' is not supported",
    "=": "assignment '=' is not allowed (use '==' to compare)",
    "!": "unexpected '!' (use 'not')",
}
_WHITESPACE = " \t\r\n"
_DIGITS = "0123456789"


@dataclass(frozen=True)
class Token:
    kind: str  # "NUMBER", "NAME", "KEYWORD", "OP", "END"
    text: str
    column: int  # 1-based

    def describe(self) -> str:
        return "end of expression" if self.kind == "END" else repr(self.text)


def tokenize(text: str) -> list[Token]:
    """The tokens of ``text``; the last one is END (at column len(text) + 1)."""
    if not isinstance(text, str):
        raise ExpressionError(f"an expression must be text, not {type(text).__name__}")
    tokens: list[Token] = []
    i, n = 0, len(text)
    while i < n:
        char = text[i]
        if char in _WHITESPACE:
            i += 1
            continue
        column = i + 1
        if char in _DIGITS or (char == "." and i + 1 < n and text[i + 1] in _DIGITS):
            match = _NUMBER.match(text, i)
            end = match.end()
            if end < n and (text[end].isalnum() or text[end] in "_."):  # 2x, 1e, 0x10, 1.2.3
                raise ExpressionError(f"invalid number {text[i:end + 1]!r}", text, column)
            tokens.append(Token("NUMBER", match.group(), column))
            i = end
            continue
        if char.isascii() and (char.isalpha() or char == "_"):
            i = _name(text, i, tokens)
            continue
        for op in _REJECTED:
            if text.startswith(op, i) and not (op in ("=", "!") and text.startswith(op + "=", i)):
                raise ExpressionError(_REJECTED[op], text, column)
        for op in _OPERATORS:
            if text.startswith(op, i):
                tokens.append(Token("OP", op, column))
                i += len(op)
                break
        else:
            raise ExpressionError(_bad_character(char), text, column)
    tokens.append(Token("END", "", n + 1))
    return tokens


def _name(text: str, i: int, tokens: list[Token]) -> int:
    """Read a (dotted) name or keyword starting at ``i``; append its token; return the end."""
    start = i
    while True:
        match = _IDENT.match(text, i)
        part = match.group()
        if part.startswith("__"):
            raise ExpressionError(f"dunder names are not allowed: {part!r}", text, i + 1)
        if part in FORBIDDEN_WORDS:
            raise ExpressionError(f"{part!r} is not allowed", text, i + 1)
        if part in KEYWORDS and i != start:
            raise ExpressionError(f"{part!r} is not allowed in a name", text, i + 1)
        i = match.end()
        if i < len(text) and not text[i].isascii() and text[i].isalnum():
            raise ExpressionError(f"unexpected character {text[i]!r}", text, i + 1)
        if part in KEYWORDS:
            tokens.append(Token("KEYWORD", part, start + 1))
            return i
        if i + 1 < len(text) and text[i] == "." and text[i + 1].isascii() and (text[i + 1].isalpha() or text[i + 1] == "_"):
            i += 1
            continue
        tokens.append(Token("NAME", text[start:i], start + 1))
        return i


def _bad_character(char: str) -> str:
    if char in "'\"":
        return "strings are not allowed"
    if char in "[]{}":
        return f"unexpected {char!r} (brackets are not allowed)"
    if char == ".":
        return "unexpected '.' (attributes are allowed only in names like body.p)"
    if char == "\\":
        return "unexpected backslash"
    return f"unexpected character {char!r}"
