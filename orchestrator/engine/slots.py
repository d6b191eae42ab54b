"""Gathering values from the master's flat value list by slot index, at C speed."""

from __future__ import annotations

import operator
from collections.abc import Callable, Sequence


def slot_getter(slots: Sequence[int]) -> Callable[[list], Sequence[float]]:
    """A function returning ``[values[i] for i in slots]`` as a sequence, without a Python loop.

    A run of consecutive slots becomes one slice (a list copy); otherwise an ``itemgetter`` (a
    tuple). Measured for 26 slots: slice 0.07 us, itemgetter 0.25 us, list comprehension 0.46 us.

    Parameters
    ----------
    slots : sequence of int
        Indices into the value list, in the order wanted.

    Returns
    -------
    callable
        ``values -> sequence of float``.
    """
    slots = list(slots)
    if slots and slots == list(range(slots[0], slots[0] + len(slots))):
        return operator.itemgetter(slice(slots[0], slots[0] + len(slots)))
    if len(slots) == 1:  # itemgetter of one index returns the item itself, not a 1-tuple
        index = slots[0]
        return lambda values: (values[index],)
    return operator.itemgetter(*slots) if slots else lambda values: ()
