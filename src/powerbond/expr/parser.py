"""``parse(text) -> Expr``: a hand-written recursive-descent parser for a small Python subset.

Grammar (lowest precedence first; tokens as in :mod:`powerbond.expr.tokens`)::

    expression  := or_test [ "if" or_test "else" expression ]        (right-associative)
    or_test     := and_test ( "or" and_test )*
    and_test    := not_test ( "and" not_test )*
    not_test    := "not" not_test | comparison
    comparison  := arith ( ("<" | "<=" | ">" | ">=" | "==" | "!=") arith )*   (chained)
    arith       := term ( ("+" | "-") term )*
    term        := factor ( ("*" | "/" | "%") factor )*
    factor      := ("-" | "+") factor | power
    power       := primary [ "**" factor ]                            (right-associative)
    primary     := NUMBER | NAME | NAME "(" [ expression ( "," expression )* ] ")" | "(" expression ")"

``-NUMBER`` not followed by ``**`` becomes one negative :class:`Number` (``-2`` is Number(-2.0),
``-2**2`` is -(2**2)). The user's text is never given to eval/exec/compile or any other parser.
"""

from __future__ import annotations

from .errors import ExpressionError
from .nodes import COMPARE_OPS, BoolOp, Binary, Call, Compare, Expr, IfElse, Name, Not, Number, Unary
from .tokens import Token, tokenize


def parse(text: str) -> Expr:
    """The expression tree of ``text``; :class:`ExpressionError` (with a column) if it is not valid."""
    tokens = tokenize(text)
    if tokens[0].kind == "END":
        raise ExpressionError("empty expression", text, 1)
    parser = _Parser(text, tokens)
    try:
        expr = parser.expression()
    except RecursionError:
        raise ExpressionError("expression is nested too deeply", text, None) from None
    parser.expect_end()
    return expr


class _Parser:
    def __init__(self, text: str, tokens: list[Token]):
        self.text = text
        self.tokens = tokens
        self.pos = 0

    # -- token helpers -------------------------------------------------------------------------
    @property
    def token(self) -> Token:
        return self.tokens[self.pos]

    def peek(self, offset: int = 1) -> Token:
        return self.tokens[min(self.pos + offset, len(self.tokens) - 1)]

    def at(self, *texts: str) -> bool:
        return self.token.kind in ("OP", "KEYWORD") and self.token.text in texts

    def advance(self) -> Token:
        token = self.token
        self.pos += 1
        return token

    def error(self, message: str | None = None, token: Token | None = None) -> ExpressionError:
        token = token or self.token
        return ExpressionError(message or f"unexpected {token.describe()}", self.text, token.column)

    def expect(self, text: str) -> Token:
        if not self.at(text):
            if self.token.kind == "END":
                raise self.error(f"expected {text!r} but the expression ended")
            raise self.error(f"expected {text!r} but found {self.token.describe()}")
        return self.advance()

    def expect_end(self) -> None:
        if self.token.kind != "END":
            raise self.error()

    # -- grammar -------------------------------------------------------------------------------
    def expression(self) -> Expr:
        body = self.or_test()
        if not self.at("if"):
            return body
        self.advance()
        test = self.or_test()
        self.expect("else")
        return IfElse(body, test, self.expression())

    def or_test(self) -> Expr:
        values = [self.and_test()]
        while self.at("or"):
            self.advance()
            values.append(self.and_test())
        return values[0] if len(values) == 1 else BoolOp("or", tuple(values))

    def and_test(self) -> Expr:
        values = [self.not_test()]
        while self.at("and"):
            self.advance()
            values.append(self.not_test())
        return values[0] if len(values) == 1 else BoolOp("and", tuple(values))

    def not_test(self) -> Expr:
        if self.at("not"):
            self.advance()
            return Not(self.not_test())
        return self.comparison()

    def comparison(self) -> Expr:
        first = self.arith()
        ops, rest = [], []
        while self.at(*COMPARE_OPS):
            ops.append(self.advance().text)
            rest.append(self.arith())
        return Compare(first, tuple(ops), tuple(rest)) if ops else first

    def arith(self) -> Expr:
        left = self.term()
        while self.at("+", "-"):
            op = self.advance().text
            left = Binary(op, left, self.term())
        return left

    def term(self) -> Expr:
        left = self.factor()
        while self.at("*", "/", "%"):
            op = self.advance().text
            left = Binary(op, left, self.factor())
        return left

    def factor(self) -> Expr:
        if self.at("-", "+"):
            op = self.advance().text
            following = self.peek(1)
            if op == "-" and self.token.kind == "NUMBER" and not (following.kind == "OP" and following.text == "**"):
                return Number(-float(self.advance().text))
            return Unary(op, self.factor())
        return self.power()

    def power(self) -> Expr:
        base = self.primary()
        if self.at("**"):
            self.advance()
            return Binary("**", base, self.factor())
        return base

    def primary(self) -> Expr:
        token = self.token
        if token.kind == "NUMBER":
            self.advance()
            return Number(float(token.text))
        if token.kind == "NAME":
            self.advance()
            if self.at("("):
                return Call(token.text, self.arguments())
            return Name(token.text)
        if self.at("("):
            self.advance()
            if self.at(")"):
                raise self.error("empty parentheses")
            inner = self.expression()
            self.expect(")")
            return inner
        if token.kind == "END":
            raise self.error("unexpected end of expression")
        raise self.error()

    def arguments(self) -> tuple[Expr, ...]:
        self.expect("(")
        args: list[Expr] = []
        if self.at(")"):
            self.advance()
            return ()
        while True:
            args.append(self.expression())
            if self.at(")"):
                self.advance()
                return tuple(args)
            if not self.at(","):
                if self.token.kind == "END":
                    raise self.error("expected ')' but the expression ended")
                raise self.error(f"expected ',' or ')' but found {self.token.describe()}")
            self.advance()
