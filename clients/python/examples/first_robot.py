import sys
sys.path.insert(0, "clients/python")          # where clew_robot.py lives
from clew_robot import Robot

r = Robot()                                   # reads clew's greeting
r.tie()                                       # tie the string at the start
r.knot(0 if r.degree else None)               # knot 0 lies next to door 0 of vertex 0
doors = [[None] * r.degree]                   # my map: doors[v][i] = (w, j)
at, ref, stack = 0, 0, [0]                    # where I am; which map door is my door 0


def cross(door, intent):                      # cross map door `door` of vertex `at`
    r.go((door - ref) % len(doors[at]), intent)


while any(None in v for v in doors):
    x = stack[-1]                             # I stand at x, the top of the stack
    if None not in doors[x]:                  # x is done: back to its parent by door 0
        cross(0, "travel")
        at, ref = doors[x][0]
        stack.pop()
        continue
    a = doors[x].index(None)                  # the lowest unexplored door
    cross(a, "explore")
    if not r.knots:                           # no knot: nobody was here, a new vertex
        v = len(doors)
        r.knot(0)                             # its knot, next to the door I came in by
        doors.append([None] * r.degree)
        doors[x][a], doors[v][0] = (v, 0), (x, a)
        at, ref = v, 0
        stack.append(v)
    else:                                     # knot y, next to y's door 0, k doors on
        y, k = r.knots[0]                     # clockwise from the door I came in by,
        j = (len(doors[y]) - k) % len(doors[y])   # which is door j of y
        doors[x][a], doors[y][j] = (y, j), (x, a)
        at, ref = y, j
        if any(None in v for v in doors):
            cross(j, "travel")                # back the way I came
            at, ref = x, a
r.done(doors)
