"""Maps a cycle with knots correctly, but narrates nonsense: narration is
advisory, so its trace must still replay."""

import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "..", "clients", "python"))
from clew_robot import Robot  # noqa: E402

r = Robot()
r.tie()
r.knot(0)
r.loop(7, 7, 9, 9)          # no edge under exploration: set aside
r.non_loop(99)
r.note("a note: with spaces, 100% \"quotes\", ünïcode and a\nnewline")
doors = []
while True:
    r.explore(0, 1)          # explored again and again: set aside after the first
    r.go(1, "explore")
    if r.knots:
        break
    r.knot(0)
    doors.append(r.degree)
n = len(doors) + 1
# A cycle of n vertices, each door 0 back the way the robot came.
vertices = [[((v - 1) % n, 1), ((v + 1) % n, 0)] for v in range(n)]
r.done(vertices)
