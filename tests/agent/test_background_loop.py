"""The background loop shared by the device readers: start, stop, restart, double start refused."""

from __future__ import annotations

import threading

import pytest

from roverscan.background import BackgroundLoop


def test_loop_runs_until_stopped_and_can_run_again() -> None:
    rounds: list[int] = []
    entered = threading.Event()

    def body() -> None:
        entered.set()
        while not loop.stopping.wait(0.01):
            rounds.append(1)

    loop = BackgroundLoop(body)
    loop.start("test loop")
    assert entered.wait(2)
    with pytest.raises(RuntimeError, match="test loop is already running"):
        loop.start("test loop")
    loop.stop()
    assert not loop.started and loop.stopping.is_set()
    done = len(rounds)
    entered.clear()
    loop.start("test loop")  # restarted: the stop request is cleared
    assert entered.wait(2)
    assert not loop.stopping.is_set()
    loop.stop()
    assert len(rounds) >= done


def test_stop_from_inside_the_body_does_not_wait_for_itself() -> None:
    finished = threading.Event()

    def body() -> None:
        loop.stop()
        finished.set()

    loop = BackgroundLoop(body, join_timeout_s=5)
    loop.start("self-stopping")
    assert finished.wait(2)
    assert loop.stopping.is_set()
