"""The project's one error hierarchy.

Two kinds of failure, handled in two places:

``InputError``
    Bad input: a malformed config or parameter file, a published row naming no key, a
    truncated MCAP log, an unknown result. :func:`replicate.cli.main` prints its message as
    one line and exits 2; nothing is computed and nothing already written is touched.
``ComputeError``
    A computation that ran on valid input and failed: a solver status, a Riccati equation
    without a stabilizing solution, an unstable closed loop, a design that violates its
    constraint. ``cli compute`` writes a summary with ``status: failed`` and the message; the
    result's check and the report show it.

Neither derives from :class:`ValueError`. A ``ValueError`` is a programming error (a
function called with arguments of the wrong shape) and keeps its traceback; code that
expects a computation to fail catches ``ComputeError`` (or one of its subclasses), so it can
never swallow bad input by accident.

Every module defines its own subclass where a caller needs to tell it apart
(``ParameterError``, ``PublishedError``, ``LogError``, ...; ``UnstableError``,
``RiccatiError``, ``DesignError``, ...) and imports the base from here.
"""
from __future__ import annotations

__all__ = ["ReplicateError", "InputError", "ComputeError", "DesignError"]


class ReplicateError(Exception):
    """Base of every error the project raises on purpose."""


class InputError(ReplicateError):
    """Bad input (exit 2, one line naming the file, the key and the problem)."""


class ComputeError(ReplicateError):
    """A computation that failed (solver status, non-convergence, unstable loop).

    ``cli compute`` turns it into a summary with ``status: failed`` and its message.
    """


class DesignError(ComputeError):
    """A controller design that failed: no stabilizing solution, a violated constraint,
    a solver that stopped without a feasible point."""
