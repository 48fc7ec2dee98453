"""Independent tasks run in parallel: each a callable of no arguments that pickles (a
functools.partial of a module-level function), on a Dask client, in a pool of spawned
processes, or here; or one function over a list, in processes forked from this one, so that
what this process has built (an operator and its caches) is inherited, not rebuilt."""

from __future__ import annotations

import os
import sys
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor
from multiprocessing import get_all_start_methods, get_context
from typing import Any, TypeVar

State = TypeVar("State")
Item = TypeVar("Item")

_INHERITED: list = []  # in a forked worker, the state its parent handed it (forked_map)


def call(task: Callable[[], Any]) -> Any:
    return task()


def default_workers() -> int:
    """The command line's processes: the cores."""
    return os.cpu_count() or 1


def run_tasks(tasks: Sequence[Callable[[], Any]], client=None, workers: int | None = None) -> list:
    """Each task's result, in order: on the Dask ``client`` where there is one, else in a pool of
    ``workers`` processes (spawned, so that no thread state is forked), else here (one task, or
    ``workers`` 1 or None). Spawned processes import the caller's main module again: a script
    that asks for workers needs an ``if __name__ == "__main__":`` guard, which the command line
    has (hence default_workers)."""
    if client is not None:
        return client.gather(client.map(call, list(tasks), pure=False))
    count = min(workers or 1, len(tasks))
    if count > 1:
        with ProcessPoolExecutor(max_workers=count, mp_context=get_context("spawn")) as pool:
            return list(pool.map(call, tasks))
    return [task() for task in tasks]


def can_fork() -> bool:
    """Whether processes may be forked here: on Linux. macOS offers fork but its system libraries
    do not survive it (Python spawns there by default since 3.8); Windows has none."""
    return sys.platform.startswith("linux") and "fork" in get_all_start_methods()


def _inherit(state: Any) -> None:
    _INHERITED[:] = [state]


def _apply(function: Callable[[Any, Any], Any], item: Any) -> Any:
    return function(_INHERITED[0], item)


def forked_map(function: Callable[[State, Item], Any], state: State, items: Sequence[Item], workers: int) -> list:
    """function(state, item) for each item, in order, in ``workers`` processes forked from this
    one (can_fork must hold): ``state`` reaches them by the fork, not pickled, with the caches it
    holds; ``function`` (module-level) and the items and results are pickled."""
    with ProcessPoolExecutor(max_workers=workers, mp_context=get_context("fork"), initializer=_inherit,
                             initargs=(state,)) as pool:
        return list(pool.map(_apply, [function] * len(items), items))


__all__ = ["call", "can_fork", "default_workers", "forked_map", "run_tasks"]
