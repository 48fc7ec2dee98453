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


def run_tasks(tasks: Sequence[Callable[[], Any]], client=None, workers: int | None = None) -> list:
    """Each task's result, in order: on the Dask ``client`` where there is one, else in a pool of
    ``workers`` processes (default: the cores; spawned, so that no thread state is forked), else
    here (one task or one worker)."""
    if client is not None:
        return client.gather(client.map(call, list(tasks), pure=False))
    count = min(workers or os.cpu_count() or 1, len(tasks))
    if count > 1:
        with ProcessPoolExecutor(max_workers=count, mp_context=get_context("spawn")) as pool:
            return list(pool.map(call, tasks))
    return [task() for task in tasks]


__all__ = ["call", "run_tasks"]
