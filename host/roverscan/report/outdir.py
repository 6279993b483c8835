"""The output directory of a processing run: never overwrite what a user made."""

from __future__ import annotations

import json
import tempfile
from pathlib import Path

from roverscan.errors import RoverscanError

REPORT_NAME = "report.json"


def previous_products(out_dir: Path) -> tuple[str | None, list[str]]:
    """The session and product files named by a report already in ``out_dir``, if any."""
    report = out_dir / REPORT_NAME
    if not report.is_file():
        return None, []
    try:
        data = json.loads(report.read_text(encoding="utf-8"))
        return str(data["session"]["path"]), [str(p) for p in data.get("products", [])]
    except (OSError, ValueError, KeyError, TypeError):
        return None, []


def _check_writable(out_dir: Path) -> None:
    """Fail now, not after the processing, when files cannot be created in ``out_dir``."""
    try:
        with tempfile.TemporaryFile(dir=out_dir):
            pass
    except OSError as exc:
        raise RoverscanError(f"{out_dir}: cannot write into the output directory: {exc.strerror}") from None


def prepare_output_dir(out_dir: Path, session_dir: Path, *, force: bool) -> None:
    """Create ``out_dir``, or check it may be written.

    Allowed without ``force``: a missing or empty directory, or one holding only the products of an
    earlier run on the same session (and the session itself, when it lies inside ``out_dir``).
    Anything else would be overwritten or mixed with another survey, so it is refused.
    """
    if out_dir.exists() and not out_dir.is_dir():
        raise RoverscanError(f"{out_dir}: exists and is not a directory")
    if not out_dir.exists():
        try:
            out_dir.mkdir(parents=True)
        except OSError as exc:
            raise RoverscanError(f"{out_dir}: cannot create the output directory: {exc.strerror}") from None
        return
    _check_writable(out_dir)
    if force:
        return
    entries = {p.name for p in out_dir.iterdir()}
    if not entries:
        return
    previous_session, products = previous_products(out_dir)
    same_session = previous_session is not None and Path(previous_session).resolve() == session_dir.resolve()
    # A session kept inside the output directory (as the demo does) is the survey's own input.
    session, out = session_dir.resolve(), out_dir.resolve()
    own_input = (
        {session.relative_to(out).parts[0]} if session.is_relative_to(out) and session != out else set()
    )
    foreign = entries - set(products) - {REPORT_NAME} - own_input
    if not same_session:
        what = f"a survey of {previous_session}" if previous_session else "files roverscan did not write"
        raise RoverscanError(f"{out_dir}: already holds {what}; choose another --out or pass --force")
    if foreign:
        names = ", ".join(sorted(foreign)[:3])
        raise RoverscanError(f"{out_dir}: holds files roverscan did not write ({names}); pass --force")
