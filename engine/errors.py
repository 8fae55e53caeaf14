"""Errors and warnings of the public API."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any


@dataclass(frozen=True)
class Problem:
    """One thing wrong with an input: which field, what it held, what is allowed.

    It unpacks, indexes and measures as the ``(field, value, allowed)`` triple that API.md promises,
    so ``for field, value, allowed in err.problems`` works; ``str()`` gives ``"field = value: allowed"``.

    Parameters
    ----------
    field : str
        The input's name as the caller wrote it (``"froude"``, ``"hull.shape.L"``, ``"y/z"``).
    value : object
        What it held (or a short description of it, such as ``"non-finite"``).
    allowed : str
        What is allowed instead, in words with units.
    """

    field: str
    value: Any
    allowed: str

    def __str__(self) -> str:
        return f"{self.field} = {self.value!r}: {self.allowed}"

    def __iter__(self):
        """Unpacks as the (field, value, allowed) triple that API.md promises."""
        return iter((self.field, self.value, self.allowed))

    def __len__(self) -> int:
        return 3

    def __getitem__(self, i):
        return (self.field, self.value, self.allowed)[i]


class InputError(ValueError):
    """Invalid input: every problem found, not only the first.

    Validation collects all problems of a call before it raises, so one message names every field to
    fix. A subclass of ``ValueError``.

    Parameters
    ----------
    problems : iterable of Problem or (str, object, str)
        The problems; triples are converted to :class:`Problem`.

    Attributes
    ----------
    problems : list of Problem
        Each ``(field, value, allowed)``, in the order found.

    Examples
    --------
    >>> from seasheet import engine
    >>> try:
    ...     engine.Conditions(froude=-1)
    ... except engine.InputError as err:
    ...     [(field, allowed) for field, value, allowed in err.problems]
    [('froude', 'a Froude number in [0, 1]')]
    """

    def __init__(self, problems):
        probs = []
        for p in problems:
            probs.append(p if isinstance(p, Problem) else Problem(*p))
        self.problems = probs
        lines = "\n".join(f"  - {p}" for p in probs)
        super().__init__(f"{len(probs)} input problem(s):\n{lines}")

    @classmethod
    def single(cls, field, value, allowed):
        return cls([Problem(field, value, allowed)])


class Problems:
    """Collects problems while validating; ``raise_if_any()`` raises them together."""

    def __init__(self):
        self.items: list[Problem] = []

    def add(self, field, value, allowed):
        self.items.append(Problem(field, value, allowed))

    def __bool__(self):
        return bool(self.items)

    def raise_if_any(self):
        if self.items:
            raise InputError(self.items)


class RangeWarning(UserWarning):
    """An input lies outside the range a formula was fitted or validated on.

    The value is still computed (an extrapolation) and the same text is kept in the result's
    ``notes``, so a caller that silences the warning loses nothing.

    Notes
    -----
    Raised by seed 000's corrections (2.9), (2.10), (3.11), (4.12) outside 0.5 ≤ 2π/(KL), λ/L ≤ 1.5 and
    by the empirical added resistance outside its hull ranges (``engine.solve_formulas``).
    """


class Cancelled(Exception):
    """A long run was cancelled by its progress callback.

    Notes
    -----
    ``engine.solve_strip(..., progress=f)`` raises it when ``f(done, total, stage)`` returns ``False``;
    the run's generator is closed first, so nothing is left half-computed.
    """
