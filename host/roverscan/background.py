"""A loop run in its own daemon thread until asked to stop: the device readers and emulators.

Each reader owns one ``BackgroundLoop``; its body polls ``stopping`` (``while not
loop.stopping.is_set()`` or ``loop.stopping.wait(period)``) and returns when it is set.
"""

from __future__ import annotations

import threading
from collections.abc import Callable


class BackgroundLoop:
    """Runs ``body`` in a daemon thread; can be started again once stopped."""

    def __init__(self, body: Callable[[], None], join_timeout_s: float = 2.0) -> None:
        self.body = body
        self.join_timeout_s = join_timeout_s
        self.stopping = threading.Event()
        self._thread: threading.Thread | None = None

    @property
    def started(self) -> bool:
        """Whether ``start`` was called since the last ``stop``."""
        return self._thread is not None

    def start(self, name: str) -> None:
        """Starts the thread, named ``name`` (as thread listings and tracebacks show it)."""
        if self._thread is not None:
            raise RuntimeError(f"{name} is already running")
        self.stopping.clear()
        self._thread = threading.Thread(target=self.body, name=name, daemon=True)
        self._thread.start()

    def stop(self) -> None:
        """Asks the body to return and waits for it up to ``join_timeout_s``."""
        self.stopping.set()
        if self._thread is not None:
            if self._thread is not threading.current_thread():
                self._thread.join(timeout=self.join_timeout_s)
            self._thread = None
