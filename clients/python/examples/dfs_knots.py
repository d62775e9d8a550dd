"""Depth-first search with a knotted string: clew's `knots-door`, as a robot
program. Run it with

    clew run scenarios/office.ron --robot "python3 clients/python/examples/dfs_knots.py" --oracle knots-door

It ties the string at the start, a knot next to the entry door of each new
vertex (the knot's id is the vertex's number), and explores the lowest open
door of the vertex on top of the stack. A knot seen on arrival names the
vertex and, by the door it lies next to, the door the robot came in by.
"""

import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from clew_robot import Robot  # noqa: E402

OPEN, TAKEN = None, "taken"


def main():
    r = Robot()
    r.tie()
    doors = [[OPEN] * r.degree]          # doors[v][i]: OPEN, TAKEN or (w, j)
    r.knot(0 if r.degree > 0 else None)  # v0's knot lies next to its door 0
    at, ref = 0, 0                       # map vertex, and its door that is relative door 0
    stack = [0]

    def relative(door):
        return (door - ref) % len(doors[at])

    def cross(door, intent):
        nonlocal at, ref
        to = doors[at][door]
        r.go(relative(door), intent)
        at, ref = to

    def u_empty():
        return all(d is not OPEN for vs in doors for d in vs)

    while not u_empty():
        x = stack[-1]
        open_doors = [i for i, d in enumerate(doors[x]) if d is OPEN]
        if not open_doors:
            stack.pop()
            cross(0, "travel")           # a stack vertex reaches its parent by door 0
            continue
        a = open_doors[0]
        doors[x][a] = TAKEN
        r.explore(x, a)
        r.go(relative(a), "explore")
        knots = r.knots
        if not knots:
            v = len(doors)
            r.knot(0)
            r.non_loop(r.degree)
            doors.append([OPEN] * r.degree)
            doors[v][0] = (x, a)
            doors[x][a] = (v, 0)
            at, ref = v, 0
            stack.append(v)
        else:
            y, knot_door = knots[0]
            d = len(doors[y])
            other = (d - knot_door) % d  # the entry door, in y's map doors
            r.recognise(y)
            r.loop(x, a, y, other)
            doors[x][a] = (y, other)
            doors[y][other] = (x, a)
            at, ref = y, other
            if not u_empty():
                cross(other, "travel")   # back the way it came
    r.done(doors)


if __name__ == "__main__":
    main()
