"""``ExpressionError``: bad expression text, or an expression that cannot be evaluated.

Parse errors carry the expression ``text`` and the 1-based ``column`` of the culprit; evaluation
errors carry the expression's canonical text and ``column = None``. The message is one line::

    unexpected ')' at column 7 in "a*(b))"
"""

from __future__ import annotations


class ExpressionError(ValueError):
    """A bad expression: ``message`` (the bare reason), ``text`` and ``column`` (1-based, or None)."""

    def __init__(self, message: str, text: str | None = None, column: int | None = None):
        self.message = message
        self.text = text
        self.column = column
        full = message
        if column is not None:
            full += f" at column {column}"
        if text is not None:
            shown = " ".join(str(text).splitlines()) if text else ""
            full += f' in "{shown}"'
        super().__init__(full)

    def __reduce__(self):
        return (type(self), (self.message, self.text, self.column))
