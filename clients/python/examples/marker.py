"""A robot with one movable marker (a pebble), after Dudek et al.: run it with

    clew run scenarios/office.ron --robot "python3 clients/python/examples/marker.py" --oracle marker

The marker marks a room, not a door, so each new edge takes two checks:
where does it lead (put the marker down at the far end, go back and look for
it among the known rooms), and, when it leads to a known room y with several
unexplored doors, by which of them (put the marker at the near end and try
y's unexplored doors one by one). Where two of y's doors lead to the same
room the marker cannot tell them apart: this robot then gives up rather
than guess (the built-in `marker` defers such an edge instead).
"""

import os
import sys
from collections import deque

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from clew_robot import Robot  # noqa: E402

OPEN, TAKEN = None, "taken"


class Marker:
    def __init__(self):
        self.r = Robot()
        self.doors = [[OPEN] * self.r.degree]   # doors[v][i]: OPEN, TAKEN or (w, j)
        self.at, self.ref = 0, 0

    # Moving within the map.

    def cross(self, door, intent):
        """Cross explored map door `door` of the current vertex."""
        to = self.doors[self.at][door]
        self.r.go((door - self.ref) % len(self.doors[self.at]), intent)
        self.at, self.ref = to

    def bfs(self):
        """Distances and BFS parents from here over explored doors, doors in order."""
        parent = {self.at: None}
        dist = {self.at: 0}
        queue = deque([self.at])
        while queue:
            v = queue.popleft()
            for i, d in enumerate(self.doors[v]):
                if isinstance(d, tuple) and d[0] not in parent:
                    parent[d[0]] = (v, i)
                    dist[d[0]] = dist[v] + 1
                    queue.append(d[0])
        return dist, parent

    def path(self, target):
        """Map doors of a shortest path from here to `target`."""
        _, parent = self.bfs()
        steps = []
        v = target
        while parent[v] is not None:
            v, i = parent[v]
            steps.append(i)
        return steps[::-1]

    def closest(self, vertices):
        """The nearest of `vertices` from here (ties to the lowest)."""
        dist, _ = self.bfs()
        return min(vertices, key=lambda v: (dist[v], v))

    def go_to(self, target, intent, look=False):
        """Walk to `target`; with `look`, stop early at the marker. Returns
        the vertex where the marker was seen, or None."""
        for door in self.path(target):
            self.cross(door, intent)
            if look and self.r.marker:
                return self.at
        return self.at if look and self.r.marker else None

    def open_doors(self, v):
        return [i for i, d in enumerate(self.doors[v]) if d is OPEN]

    def closest_open(self):
        with_open = [v for v in range(len(self.doors)) if OPEN in self.doors[v]]
        if not with_open:
            return None
        v = self.closest(with_open)
        return v, self.open_doors(v)[0]

    # The algorithm.

    def run(self):
        r = self.r
        while True:
            e = self.closest_open()
            if e is None:
                break
            x, a = e
            self.go_to(x, "travel")
            self.doors[x][a] = TAKEN
            r.explore(x, a)
            r.go((a - self.ref) % len(self.doors[x]), "explore")
            degree = r.degree
            candidates = [v for v in range(len(self.doors)) if self.open_doors(v)]
            y = self.find(x, a, candidates) if candidates else None
            if y is None:
                v = len(self.doors)
                r.non_loop(degree)
                self.doors.append([OPEN] * degree)
                self.doors[v][0] = (x, a)
                self.doors[x][a] = (v, 0)
                self.at, self.ref = v, 0
                continue
            c = self.entry_door(x, a, y)
            if c is None:
                r.give_up("two unexplored doors of room %d lead to room %d: "
                          "a marker cannot tell them apart" % (y, x))
                return
            r.loop(x, a, y, c)
            self.doors[x][a] = (y, c)
            self.doors[y][c] = (x, a)
        r.done(self.doors)

    def find(self, x, a, candidates):
        """The robot stands at v_u, just in by e = (x, a). Returns the known
        vertex v_u is, or None if new (the robot is then back at v_u)."""
        r = self.r
        r.place_marker()
        r.go(0, "validate")                      # back across e, to x
        self.at, self.ref = x, a
        found = x if r.marker else None
        left = set(candidates) - {x}
        while found is None and left:
            nxt = self.closest(left)
            r.visit(nxt)
            seen = self.go_to(nxt, "validate", look=True)
            if seen is not None:
                found = seen
                break
            left.discard(nxt)
        if found is not None:
            r.take_marker()
            return found
        self.go_to(x, "retrace")
        r.go((a - self.ref) % len(self.doors[x]), "retrace")
        r.take_marker()
        return None

    def entry_door(self, x, a, y):
        """e = (x, a) leads to known y (the robot is at y): which of y's
        unexplored doors is its far end? None if the marker cannot tell."""
        r = self.r
        doors = self.open_doors(y)
        if len(doors) == 1:
            return doors[0]
        self.go_to(x, "validate")
        r.place_marker()
        self.go_to(y, "validate")
        hits = []
        for c in doors:
            r.go((c - self.ref) % len(self.doors[y]), "validate")
            if r.marker:
                hits.append(c)
            r.go(0, "validate")                  # back through c
            self.ref = c
        self.go_to(x, "validate")
        r.take_marker()
        return hits[0] if len(hits) == 1 else None


if __name__ == "__main__":
    Marker().run()
