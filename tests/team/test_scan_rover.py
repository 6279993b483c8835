"""The lidar detector finds the other rover's cross-section and refuses look-alikes."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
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

    pts = []
    for a in angles:
        b = math.cos(a) * centre[0]
        r = b - math.sqrt(b * b - (centre[0] ** 2 - PEER_RADIUS**2))
        pts.append((r * math.cos(a), r * math.sin(a)))
    cx, cy = fit_circle_centre(np.array(pts), PEER_RADIUS)
    assert cx == pytest.approx(1.0, abs=0.003)
    assert cy == pytest.approx(0.0, abs=0.003)


def test_scans_together_find_what_each_scan_finds_alone() -> None:
    # A peer, a look-alike, a pillar, a scan with nothing in it and one whose returns are out of
    # angle order: candidates_of cuts no cluster across two scans' returns laid end to end.
    peer, pole = (1.2, -0.4, PEER_RADIUS), (2.8, 0.9, PEER_RADIUS)
    scans = [
        cast_scan([peer, pole], stamp=100.0, noise_m=0.002, seed=1),
        cast_scan([], stamp=100.1),
        cast_scan([(2.0, -1.0, 0.2), (0.8, 0.3, PEER_RADIUS)], stamp=100.2, noise_m=0.002, seed=2),
        cast_scan([(-1.5, 0.2, PEER_RADIUS)], stamp=100.3, seed=3),
    ]
    shuffled = scans[3]
    order = np.random.default_rng(4).permutation(len(shuffled.angles))
    scans[3] = dataclasses.replace(
        shuffled,
        angles=shuffled.angles[order],
        ranges=shuffled.ranges[order],
        intensities=shuffled.intensities[order],
        time_offsets=shuffled.time_offsets[order],
    )
    detector = ScanRoverDetector()
    alone = [detector.candidates_of([scan])[0] for scan in scans]
    assert [len(found) for found in alone] == [2, 0, 1, 1]
    assert detector.candidates_of(scans) == alone
    assert detector.candidates_of(scans[1:3]) == alone[1:3]
