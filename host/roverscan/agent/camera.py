"""The webcam through OpenCV: frames grabbed at the configured size and rate, JPEG-compressed.

The device is anything ``cv2.VideoCapture`` opens: ``/dev/video0`` on the Pi, or the simulator's
virtual camera (an MJPEG stream over HTTP). Frames are taken at the configured rate (the grab
loop discards the ones in between), stamped when read, and a lost device is reopened.

Webcams deliver MJPEG: the capture is opened undecoded (``CAP_PROP_FORMAT = -1`` for FFmpeg
streams, ``CAP_PROP_CONVERT_RGB = 0`` with the MJPG fourcc for V4L2), and a JPEG that already has
the configured size is published as the camera made it (its own quality), with no decode and no
re-encode. Only a frame of another size, or a device that gives decoded pixels, is resized and
compressed at ``jpeg_quality`` (counted in ``reencoded``).
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from roverscan.background import BackgroundLoop
from roverscan.config.rover import CameraConfig
from roverscan.session.records import CameraInfo, CompressedImage

FrameHandler = Callable[[CompressedImage], None]
EventHandler = Callable[[int, str], None]


@dataclass
class CameraCounters:
    """The camera's state."""

    state: str = "connecting"
    frames: int = 0
    failed_reads: int = 0
    connects: int = 0
    encode_failures: int = 0
    passed_through: int = 0  # camera JPEGs published unchanged
    reencoded: int = 0  # frames decoded, resized and compressed here


# JPEG start-of-frame markers (baseline, extended, progressive, lossless…); C4, C8 and CC are not frames.
_SOF_MARKERS = frozenset(range(0xC0, 0xD0)) - {0xC4, 0xC8, 0xCC}


def jpeg_size(data: bytes) -> tuple[int, int] | None:
    """(width, height) of a JPEG from its start-of-frame segment; None if ``data`` is not a JPEG."""
    if data[:2] != b"\xff\xd8":
        return None
    i = 2
    while i + 9 <= len(data):
        if data[i] != 0xFF:
            return None
        marker = data[i + 1]
        if marker == 0xFF:  # fill byte
            i += 1
            continue
        if marker in _SOF_MARKERS:
            height = int.from_bytes(data[i + 5 : i + 7], "big")
            width = int.from_bytes(data[i + 7 : i + 9], "big")
            return width, height
        if marker == 0xD8 or 0xD0 <= marker <= 0xD7:  # markers without a length
            i += 2
            continue
        i += 2 + int.from_bytes(data[i + 2 : i + 4], "big")
    return None


def camera_info(camera: CameraConfig, stamp: float) -> CameraInfo:
    """``sensor_msgs/CameraInfo`` of the configured intrinsics."""
    k = (camera.fx_px, 0.0, camera.cx_px, 0.0, camera.fy_px, camera.cy_px, 0.0, 0.0, 1.0)
    return CameraInfo(
        stamp=stamp, width=camera.width_px, height=camera.height_px, k=k, d=tuple(camera.distortion)
    )


class CameraReader:
    """Grabs, resizes and compresses frames in its own thread."""

    def __init__(
        self, device: str, camera: CameraConfig, on_frame: FrameHandler, on_event: EventHandler
    ) -> None:
        self.device = device
        self.camera = camera
        self.on_frame = on_frame
        self.on_event = on_event
        self.counters = CameraCounters()
        self._loop = BackgroundLoop(self._run, join_timeout_s=3)

    def start(self) -> CameraReader:
        """Starts the grab thread."""
        self._loop.start("camera")
        return self

    def stop(self) -> None:
        """Ends the grab thread."""
        self._loop.stop()
        self.counters.state = "stopped"

    def _open(self) -> object | None:
        import cv2

        source: int | str = int(self.device) if self.device.isdigit() else self.device
        capture = cv2.VideoCapture(source)
        if not capture.isOpened():
            return None
        if capture.getBackendName() == "V4L2":
            capture.set(cv2.CAP_PROP_FOURCC, cv2.VideoWriter.fourcc(*"MJPG"))
        capture.set(cv2.CAP_PROP_FRAME_WIDTH, self.camera.width_px)
        capture.set(cv2.CAP_PROP_FRAME_HEIGHT, self.camera.height_px)
        capture.set(cv2.CAP_PROP_FPS, self.camera.fps)
        capture.set(cv2.CAP_PROP_BUFFERSIZE, 1)
        if capture.getBackendName() == "V4L2":
            capture.set(cv2.CAP_PROP_CONVERT_RGB, 0)  # MJPG buffers as they come from the camera
        else:
            capture.set(cv2.CAP_PROP_FORMAT, -1)  # FFmpeg: the undecoded packets
        return capture

    def compress(self, frame: np.ndarray) -> bytes | None:
        """The JPEG to publish for a captured frame: the camera's own when it has the configured
        size, else the frame decoded if need be, resized and compressed; None if that fails."""
        import cv2

        size = (self.camera.width_px, self.camera.height_px)
        if frame.dtype == np.uint8 and (frame.ndim == 1 or frame.shape[0] == 1):
            data = frame.tobytes()
            if jpeg_size(data) == size:
                self.counters.passed_through += 1
                return data
            decoded = cv2.imdecode(frame.reshape(-1), cv2.IMREAD_COLOR)
            if decoded is None:
                return None
            frame = decoded
        if (frame.shape[1], frame.shape[0]) != size:
            frame = cv2.resize(frame, size, interpolation=cv2.INTER_AREA)
        ok, encoded = cv2.imencode(".jpg", frame, [int(cv2.IMWRITE_JPEG_QUALITY), self.camera.jpeg_quality])
        if not ok:
            return None
        self.counters.reencoded += 1
        return bytes(encoded.tobytes())

    def _run(self) -> None:
        period = 1.0 / self.camera.fps
        while not self._loop.stopping.is_set():
            capture = self._open()
            if capture is None:
                self.counters.state = "absent"
                self._loop.stopping.wait(1.0)
                continue
            self.counters.connects += 1
            self.counters.state = "streaming"
            next_frame = time.monotonic()
            while not self._loop.stopping.is_set():
                ok, frame = capture.read()  # type: ignore[attr-defined]
                if not ok:
                    self.counters.failed_reads += 1
                    self.on_event(30, "camera: read failed; reopening")
                    break
                now = time.monotonic()
                if now < next_frame:
                    continue
                next_frame = max(next_frame + period, now - period)
                stamp = time.time()
                data = self.compress(frame)
                if data is None:
                    self.counters.encode_failures += 1
                    continue
                self.counters.frames += 1
                self.on_frame(CompressedImage(stamp=stamp, data=data))
            capture.release()  # type: ignore[attr-defined]
            self.counters.state = "lost"
            self._loop.stopping.wait(0.5)
