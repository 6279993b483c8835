"""Progress reporting for long steps: rich bars on a terminal, silence when asked."""

from __future__ import annotations

from collections.abc import Callable, Iterator
from contextlib import ExitStack, contextmanager

from rich.console import Console
from rich.progress import BarColumn, Progress, TaskID, TextColumn, TimeElapsedColumn, TimeRemainingColumn

# A step reports its progress as (what it is doing, fraction done in [0, 1]).
ProgressCallback = Callable[[str, float], None]


def silent(_label: str, _fraction: float) -> None:
    """A progress callback that reports nothing."""


@contextmanager
def progress_bars(enabled: bool = True, console: Console | None = None) -> Iterator[ProgressCallback]:
    """Yield a callback that draws one bar per label; each bar completes when its fraction hits 1."""
    if not enabled:
        yield silent
        return
    columns = (
        TextColumn("{task.description:<28}"),
        BarColumn(),
        TextColumn("{task.percentage:>5.1f}%"),
        TimeElapsedColumn(),
        TimeRemainingColumn(),
    )
    # The bars start with the first report: a step that fails before it (bad input) leaves its
    # one-line error alone on the terminal, with no empty bar display before it.
    with ExitStack() as stack:
        tasks: dict[str, TaskID] = {}
        bars: Progress | None = None

        def report(label: str, fraction: float) -> None:
            nonlocal bars
            if bars is None:
                display = Progress(*columns, console=console or Console(stderr=True), transient=False)
                bars = stack.enter_context(display)
            if label not in tasks:
                tasks[label] = bars.add_task(label, total=1.0)
            bars.update(tasks[label], completed=min(max(fraction, 0.0), 1.0))

        yield report
