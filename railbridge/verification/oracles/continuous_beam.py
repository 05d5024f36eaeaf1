"""A beam continuous over two spans: Clapeyron's three-moment equation, and the root of a
clamped-pinned span's first mode."""

from __future__ import annotations

__all__ = ["CLAMPED_PINNED_ROOT", "three_moment_reactions"]

CLAMPED_PINNED_ROOT = 3.926602312
"""lambda L of the first mode of a clamped-pinned Euler-Bernoulli beam (Blevins, Formulas for
Natural Frequency and Mode Shape, 1979, table 8-1)."""


def three_moment_reactions(
    force: float, position: float, first: float, second: float
) -> tuple[float, float, float]:
    """The reactions of a beam continuous over two spans under one downward force.

    Parameters
    ----------
    force : float
        P, downward [N].
    position : float
        a, from the start of the first span, within it [m].
    first, second : float
        The spans' lengths L1, L2 [m].

    Returns
    -------
    (float, float, float)
        The reactions at the start, the pier and the end, upward [N].

    Notes
    -----
    Clapeyron's three-moment equation gives the pier moment
    M_B = -P a (L1^2 - a^2) / (2 L1 (L1 + L2)) (Timoshenko and Young, Theory of Structures,
    1965, 10.3); each span's statics the reactions.
    """
    moment = -force * position * (first**2 - position**2) / (2 * first * (first + second))
    start = force * (first - position) / first + moment / first
    end = moment / second
    return start, force - start - end, end
