"""roverscan: survey buildings with a team of low-cost rovers carrying two orthogonal 2D lidars."""

import os

# numpy's OpenBLAS runs its products on every core by default. Ours are tall and thin (clouds of
# points times a 3 × 3 rotation), and when another process holds a core the threads wait on each
# other: on the 2-core development machine with one core busy, 10⁶ points × 3 × 3 took 312 ms on
# two threads and 11 ms on one, and simulating the corridor 37.0 s instead of 10.9 s. One thread,
# unless the environment says otherwise; it takes effect where roverscan is imported before numpy
# (the roverscan command, the tests).
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

__version__ = "0.1.0"
