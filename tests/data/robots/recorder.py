"""Depth-first search with knots that also records every line clew sends it
to the file named by its first argument (for the perception tests)."""

import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "..", "clients", "python"))
import clew_robot  # noqa: E402

log = open(sys.argv[1], "w")


class Tee:
    def readline(self):
        line = sys.stdin.readline()
        log.write(line)
        log.flush()
        return line


sys.stdin_tee = Tee()
r = clew_robot.Robot(stdin=sys.stdin_tee)
oracle = r.oracle
if oracle["string"] in ("unbounded", "long", "edges") and not oracle["fixed"]:
    r.tie()
if oracle["knots"]:
    r.knot(0 if r.degree else None)
if oracle["marker"] == "movable":
    r.place_marker()
    r.take_marker()
# A fixed walk: door i mod degree at step i, 40 steps, walking till string.
for i in range(40):
    if r.degree == 0:
        break
    if not r.go(i % r.degree):
        break
    if oracle["knots"] and not r.knots:
        r.knot(0)
if r.degree:
    r.walk([0, 1, 0, 1], until=["string"])
r.give_up("recorded")
