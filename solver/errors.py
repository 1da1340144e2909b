"""Error classes shared by every FlumeSPH program.

``InputError`` is bad input (exit code 2): it names the file, the line when known, what is
wrong and what would be valid.  ``RunFailure`` is a failure during a run (exit code 1).
"""

from __future__ import annotations

import difflib


class InputError(Exception):
    """Bad input given by the user: a file, an option or a value (exit code 2)."""

    def __init__(self, what: str, file: str | None = None, line: int | None = None,
                 valid: str | None = None, column: int | None = None):
        self.what = what
        self.file = file
        self.line = line
        self.column = column
        self.valid = valid
        super().__init__(self.message())

    def message(self) -> str:
        where = ""
        if self.file:
            where = f"{self.file}:{self.line}: " if self.line else f"{self.file}: "
            if self.line and self.column:
                where = f"{self.file}:{self.line}:{self.column}: "
        text = f"{where}{self.what}"
        if self.valid:
            text += f"; {self.valid}"
        return text


class RunFailure(Exception):
    """A failure during a run, after the input was accepted (exit code 1)."""


def closest_name(name: str, known) -> str:
    """A hint naming the known name closest to ``name`` (for typos), or listing them."""
    known = sorted(known)
    close = difflib.get_close_matches(name, known, n=1, cutoff=0.6)
    if close:
        return f"did you mean '{close[0]}'?"
    if len(known) <= 12:
        return "valid: " + ", ".join(known)
    return f"valid names are listed by --help ({len(known)} known)"
