"""The lidar detector finds the other rover's cross-section and refuses look-alikes."""

from __future__ import annotations

import math

import pytest
from team_scans import cast_scan

from roverscan.config.rover import BodyConfig, Mount
from roverscan.team.scan_rover import ScanRoverDetector, fit_circle_centre

PEER_RADIUS = BodyConfig().scan_cross_section_diameter_m / 2.0
LIDAR = Mount(x_m=0.02, z_m=0.245)


def test_peer_centre_in_base_link() -> None:
    scan = cast_scan([(1.5, 0.3, PEER_RADIUS)], noise_m=0.002)
    (s,) = ScanRoverDetector().detect([scan], LIDAR)
    x, y = s.xy
    # The lidar sits 2 cm ahead of base_link: the peer is seen from base_link 2 cm further.
    assert x == pytest.approx(1.52, abs=0.015)
    assert y == pytest.approx(0.3, abs=0.015)
    assert s.source == "lidar"


def test_pillar_and_wall_are_not_rovers() -> None:
    # A free-standing 40 cm column and the room's walls only.
    scan = cast_scan([(2.0, -1.0, 0.2)])
    assert ScanRoverDetector().candidates(scan) == []


def test_object_touching_a_wall_is_not_free_standing() -> None:
    scan = cast_scan([(5.97, 0.0, PEER_RADIUS)])
    assert ScanRoverDetector().candidates(scan) == []


def test_uwb_range_picks_the_peer_among_look_alikes() -> None:
    peer, pole = (1.2, -0.4, PEER_RADIUS), (2.8, 0.9, PEER_RADIUS)
    scan = cast_scan([peer, pole])
    detector = ScanRoverDetector()
    assert len(detector.candidates(scan)) == 2
    # Without a range from UWB the peer cannot be told from the pole: the scan is skipped.
    assert detector.detect([scan], LIDAR) == []
    uwb_says = math.hypot(1.22, -0.4) + 0.2  # UWB reads long
    (s,) = detector.detect([scan], LIDAR, lambda _t: uwb_says)
    assert s.range_m == pytest.approx(math.hypot(1.22, -0.4), abs=0.02)
    # A UWB range far from every candidate rejects them all.
    assert detector.detect([scan], LIDAR, lambda _t: 6.0) == []


def test_far_peer_with_too_few_returns_is_not_reported() -> None:
    scan = cast_scan([(5.0, 0.0, PEER_RADIUS)], room=(-3.0, 9.0, -2.0, 2.0))
    assert ScanRoverDetector().candidates(scan) == []


def test_circle_fit_puts_the_centre_behind_the_surface() -> None:
    angles = [math.radians(a) for a in (-2.0, -1.0, 0.0, 1.0, 2.0)]
    centre = (1.0, 0.0)
    import numpy as np

    pts = []
    for a in angles:
        b = math.cos(a) * centre[0]
        r = b - math.sqrt(b * b - (centre[0] ** 2 - PEER_RADIUS**2))
        pts.append((r * math.cos(a), r * math.sin(a)))
    cx, cy = fit_circle_centre(np.array(pts), PEER_RADIUS)
    assert cx == pytest.approx(1.0, abs=0.003)
    assert cy == pytest.approx(0.0, abs=0.003)
