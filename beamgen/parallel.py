"""Independent tasks, each a callable of no arguments that pickles (a functools.partial of a
module-level function), run in parallel: on a Dask client, in a pool of processes, or here."""

from __future__ import annotations

import os
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor
from multiprocessing import get_context
from typing import Any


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


__all__ = ["call", "default_workers", "run_tasks"]
