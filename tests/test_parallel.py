"""beamgen.parallel: a function over a list in forked processes, the state inherited."""

from __future__ import annotations

import os

import pytest

from beamgen.parallel import can_fork, forked_map

pytestmark = pytest.mark.skipif(not can_fork(), reason="this platform does not fork")


class Unpicklable:
    """State that pickling would refuse: it can reach a worker only by the fork."""

    def __init__(self, offset: int) -> None:
        self.offset = offset

    def __reduce__(self):
        raise TypeError("not to be pickled")


def shifted(state: Unpicklable, item: int) -> tuple[int, int]:
    return item + state.offset, os.getpid()


def test_forked_workers_inherit_the_state_and_keep_the_order():
    results = forked_map(shifted, Unpicklable(100), list(range(12)), 2)
    assert [value for value, _ in results] == [100 + i for i in range(12)]
    assert os.getpid() not in {pid for _, pid in results}
