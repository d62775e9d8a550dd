#!/usr/bin/env python3
"""Independent reference implementation of the clew model (docs/MODEL.md).

Written from MODEL.md and the paper only, never from the Rust code, so that the
two implementations can be compared crossing for crossing.

    python3 clew_ref.py WORLD.json ALGO [--length L] [--trace] [--probe-return]
    python3 clew_ref.py --selftest [--count N]
    python3 clew_ref.py --expected        (rewrites worlds/ and expected.json)

Layers, top to bottom:
  * World   - ground truth (vertex ids, ports). Only the observer side touches it.
  * Robot   - the ONLY handle an algorithm gets. Its state lives in a closure made by
              make_robot(); the Robot object has no attribute that holds the world.
  * Map     - S and U in the robot's own numbering (MODEL.md section 4).
  * algorithms - functions of a Robot only, returning a Map.
  * run / iso / selftest / expected - observer side.
"""

import argparse
import json
import os
import random
import re
import sys
import time
from collections import deque

INTENTS = ("explore", "travel", "validate", "retrace", "rewind")
MAX_CROSSINGS = 5_000_000


class Halt(Exception):
    """An algorithm (or the robot) stops with a clear message."""


# ---------------------------------------------------------------- world (ground truth)


class World:
    def __init__(self, ports, start, start_port):
        self.ports = [list(map(tuple, ps)) for ps in ports]
        self.start = start
        self.start_port = start_port
        self.check()

    @property
    def n(self):
        return len(self.ports)

    @property
    def m(self):
        return sum(len(p) for p in self.ports) // 2

    def check(self):
        n = self.n
        if n == 0:
            raise ValueError("world has no vertices")
        for v, ps in enumerate(self.ports):
            for i, (w, j) in enumerate(ps):
                if not (0 <= w < n and 0 <= j < len(self.ports[w])):
                    raise ValueError(f"vertex {v} door {i}: bad end {(w, j)}")
                if self.ports[w][j] != (v, i):
                    raise ValueError(f"vertex {v} door {i}: other end does not point back")
                if (w, j) == (v, i):
                    raise ValueError(f"vertex {v} door {i}: an edge end paired with itself")
        if not 0 <= self.start < n:
            raise ValueError("bad start")
        d = len(self.ports[self.start])
        if not ((d == 0 and self.start_port == 0) or 0 <= self.start_port < d):
            raise ValueError("bad start_port")
        seen = {self.start}
        q = deque([self.start])
        while q:
            v = q.popleft()
            for w, _ in self.ports[v]:
                if w not in seen:
                    seen.add(w)
                    q.append(w)
        if len(seen) != n:
            raise ValueError("world is not connected")

    @staticmethod
    def from_exchange(obj):
        ports = []
        for v in obj["vertices"]:
            ports.append([(d["to"], d["door"]) for d in v["doors"]])
        return World(ports, obj["start"], obj["start_port"])

    def to_exchange(self):
        return {
            "start": self.start,
            "start_port": self.start_port,
            "vertices": [{"doors": [{"to": w, "door": j} for (w, j) in ps]} for ps in self.ports],
        }

    def relabelled(self, perm):
        """perm[old] = new vertex id."""
        ports = [None] * self.n
        for v, ps in enumerate(self.ports):
            ports[perm[v]] = [(perm[w], j) for (w, j) in ps]
        return World(ports, perm[self.start], self.start_port)

    def rotated(self, v, k):
        """Renumber v's ports: old port p becomes (p + k) mod d."""
        d = len(self.ports[v])
        if d == 0:
            return World(self.ports, self.start, self.start_port)
        new = lambda w, j: (w, (j + k) % d) if w == v else (w, j)
        ports = []
        for u, ps in enumerate(self.ports):
            ports.append([new(w, j) for (w, j) in ps])
        ports[v] = [None] * d
        for p, (w, j) in enumerate(self.ports[v]):
            ports[v][(p + k) % d] = new(w, j)
        sp = (self.start_port + k) % d if v == self.start else self.start_port
        return World(ports, self.start, sp)


# ---------------------------------------------------------------- robot (perception boundary)


class Robot:
    """Senses and actions in relative doors only. Built by make_robot()."""

    __slots__ = (
        "degree", "go", "rewind", "tie", "untie", "drop", "pick_up", "knot",
        "eps_here", "seg_doors", "tied_here", "free_end_here", "knots_here", "note",
    )

    def __init__(self, **fns):
        for k, f in fns.items():
            object.__setattr__(self, k, f)

    def __setattr__(self, k, v):
        raise AttributeError("Robot is read-only")


class Body:
    """Observer's read-only view of what happened (costs, trace)."""

    def __init__(self, costs, trace, string):
        self.costs = costs
        self.trace = trace
        self.string = string


def make_robot(world, kind, length=None, budget=MAX_CROSSINGS):
    """kind: 'epsilon' (short string) or 'long' (length edges; None = unbounded)."""
    ports = [list(ps) for ps in world.ports]
    st = {
        "pos": world.start, "ref": world.start_port,
        "eps": None,            # (vertex, port) of a tied epsilon string
        "tied": None,           # vertex of the long string's tied end
        "segs": [],             # (v, port, w, port) per laid segment, in laying order
        "holding": True,        # robot holds the free end
        "free_at": None,        # vertex of the dropped free end
        "knots": [],            # (id, vertex, port or None)
    }
    costs = {i: 0 for i in INTENTS}
    trace = []

    def deg():
        return len(ports[st["pos"]])

    def rel(port):
        return (port - st["ref"]) % deg()

    def count(intent):
        costs[intent] += 1
        if sum(costs.values()) > budget:
            raise Halt("crossing budget exhausted")

    def degree():
        return deg()

    def go(i, intent):
        if intent not in INTENTS:
            raise ValueError(intent)
        d = deg()
        if not (isinstance(i, int) and 0 <= i < d):
            raise Halt(f"go({i}) at a vertex of degree {d}")
        v = st["pos"]
        q = (st["ref"] + i) % d
        w, j = ports[v][q]
        lay = kind == "long" and st["tied"] is not None and st["holding"]
        if lay and length is not None and len(st["segs"]) >= length:
            trace.append(("refused", v, q, i))
            return False
        if lay:
            st["segs"].append((v, q, w, j))
        count(intent)
        trace.append(("go", intent, v, q, w, j, i))
        st["pos"], st["ref"] = w, j
        return True

    def rewind():
        if kind != "long" or not st["holding"] or not st["segs"]:
            raise Halt("rewind without a laid segment in hand")
        v, p, w, q = st["segs"][-1]
        assert w == st["pos"]
        st["segs"].pop()
        count("rewind")
        trace.append(("go", "rewind", w, q, v, p, "rewind"))
        st["pos"], st["ref"] = v, p

    def tie(door=None):
        if kind == "epsilon":
            if st["eps"] is not None:
                raise Halt("epsilon string already tied")
            st["eps"] = (st["pos"], (st["ref"] + door) % deg())
        else:
            if st["tied"] is not None or st["segs"] or not st["holding"]:
                raise Halt("string is not in hand")
            st["tied"] = st["pos"]
        trace.append(("tie", st["pos"]))

    def untie():
        if kind == "epsilon":
            if st["eps"] is None or st["eps"][0] != st["pos"]:
                raise Halt("no epsilon string tied here")
            st["eps"] = None
        else:
            if st["tied"] != st["pos"] or st["segs"] or not st["holding"]:
                raise Halt("cannot untie here")
            st["tied"] = None
        trace.append(("untie", st["pos"]))

    def drop():
        if kind != "long" or not st["holding"] or st["tied"] is None:
            raise Halt("nothing to drop")
        st["holding"] = False
        st["free_at"] = st["pos"]
        trace.append(("drop", st["pos"]))

    def pick_up():
        if kind != "long" or st["holding"] or st["free_at"] != st["pos"]:
            raise Halt("no free end here")
        st["holding"] = True
        st["free_at"] = None
        trace.append(("pickup", st["pos"]))

    def knot(door=None):
        if kind != "long" or length is not None or st["tied"] is None:
            raise Halt("knots need an unbounded tied string")
        kid = len(st["knots"])
        port = None if door is None else (st["ref"] + door) % deg()
        st["knots"].append((kid, st["pos"], port))
        trace.append(("knot", kid, st["pos"], port))
        return kid

    def eps_here():
        e = st["eps"]
        if e is None or e[0] != st["pos"]:
            return None
        return rel(e[1])

    def seg_doors():
        out = {}
        v = st["pos"]
        for a, p, b, q in st["segs"]:
            if a == v:
                out[rel(p)] = out.get(rel(p), 0) + 1
            if b == v:
                out[rel(q)] = out.get(rel(q), 0) + 1
        return out

    def tied_here():
        return kind == "long" and st["tied"] == st["pos"]

    def free_end_here():
        """None, or ('free', door its last segment came in by / None)."""
        if kind != "long" or st["tied"] is None:
            return None
        loc = st["pos"] if st["holding"] else st["free_at"]
        if loc != st["pos"]:
            return None
        return ("free", rel(st["segs"][-1][3]) if st["segs"] else None)

    def knots_here():
        return [(k, None if p is None else rel(p)) for (k, v, p) in st["knots"] if v == st["pos"]]

    def note(msg):
        trace.append(("note", msg))

    robot = Robot(
        degree=degree, go=go, rewind=rewind, tie=tie, untie=untie, drop=drop,
        pick_up=pick_up, knot=knot, eps_here=eps_here, seg_doors=seg_doors,
        tied_here=tied_here, free_end_here=free_end_here, knots_here=knots_here, note=note,
    )
    return robot, Body(costs, trace, st)


# ---------------------------------------------------------------- map S / U (robot side)


class Map:
    def __init__(self):
        self.deg = []
        self.doors = []      # doors[s][i] = (w, j) explored, or None
        self.taken = set()   # e while it is being explored: out of U, not yet in S

    def add(self, d):
        self.deg.append(d)
        self.doors.append([None] * d)
        return len(self.deg) - 1

    def link(self, s, i, w, j):
        assert self.doors[s][i] is None and self.doors[w][j] is None and (s, i) != (w, j)
        self.doors[s][i] = (w, j)
        self.doors[w][j] = (s, i)
        self.taken.discard((s, i))
        self.taken.discard((w, j))

    def is_open(self, s, i):
        return self.doors[s][i] is None and (s, i) not in self.taken

    def open_doors(self, s):
        return [i for i in range(self.deg[s]) if self.is_open(s, i)]

    def U(self):
        return [(s, i) for s in range(len(self.deg)) for i in self.open_doors(s)]

    def candidates(self):
        return [s for s in range(len(self.deg)) if self.open_doors(s)]

    def bfs(self, root):
        """Queue order, doors increasing; first discovery sets parent and parent door."""
        dist, parent, pdoor = {root: 0}, {}, {}
        q = deque([root])
        while q:
            u = q.popleft()
            for i in range(self.deg[u]):
                t = self.doors[u][i]
                if t is not None and t[0] not in dist:
                    dist[t[0]] = dist[u] + 1
                    parent[t[0]] = u
                    pdoor[t[0]] = i
                    q.append(t[0])
        return dist, parent, pdoor

    def path(self, frm, target):
        """Map doors to cross from frm to target, following parents of the tree rooted at target."""
        _, parent, pdoor = self.bfs(target)
        out, x = [], frm
        while x != target:
            p = parent[x]
            out.append(self.doors[p][pdoor[x]][1])
            x = p
        return out

    def closest_open(self, frm):
        dist = self.bfs(frm)[0]
        return min(((dist[s], s, i) for (s, i) in self.U()))[1:]

    def nearest(self, frm, verts):
        dist = self.bfs(frm)[0]
        return min(verts, key=lambda v: (dist[v], v))

    def exchange(self):
        return {
            "start": 0, "start_port": 0,
            "vertices": [{"doors": [None if t is None else {"to": t[0], "door": t[1]} for t in ds]}
                         for ds in self.doors],
        }


class Nav:
    """Where the robot is in its own map: vertex s and the map door that is relative door 0."""

    def __init__(self, robot, M, s=0, off=0):
        self.r, self.M, self.s, self.off = robot, M, s, off

    def rel(self, t):
        return (t - self.off) % self.M.deg[self.s]

    def cross(self, t, intent):
        ok = self.r.go(self.rel(t), intent)
        assert ok, "a move within S was refused"
        self.s, self.off = self.M.doors[self.s][t]

    def go_to(self, target, intent):
        for t in self.M.path(self.s, target):
            self.cross(t, intent)

    def at(self, s, off):
        self.s, self.off = s, off


def new_vertex(robot, M, nav, k, a):
    u = M.add(robot.degree())
    M.link(k, a, u, 0)
    nav.at(u, 0)
    robot.note(f"non-loop augmentation: new vertex {u} (degree {M.deg[u]})")
    return u


def start_map(robot):
    M = Map()
    M.add(robot.degree())
    return M, Nav(robot, M)


def take_closest(robot, M, nav):
    """Closest e = (v_k, a) from U; travel to v_k; explore a. Returns (k, a)."""
    k, a = M.closest_open(nav.s)
    M.taken.add((k, a))
    nav.go_to(k, "travel")
    robot.note(f"explore e = ({k}, {a})")
    ok = robot.go(nav.rel(a), "explore")
    assert ok
    return k, a


# ---------------------------------------------------------------- algorithms (robot side only)


def fixed_epsilon(robot):
    M, nav = start_map(robot)
    if M.U():  # a string cannot point at a door of a degree-0 v0
        robot.tie(0)
    while M.U():
        k, a = take_closest(robot, M, nav)
        du = robot.degree()
        hyps = M.U()
        confirmed = None
        off_u = 0  # the original entry door's index of the robot's current relative door 0 at v_u
        if hyps:
            dist, parent, pdoor = M.bfs(0)
            hyps.sort(key=lambda h: (dist[h[0]], h[0], h[1]))
        for (y, b) in hyps:
            steps, x = [], y          # (vertex, its door crossed, door of arrival at parent)
            while x != 0:
                p = parent[x]
                steps.append((x, M.doors[p][pdoor[x]][1], pdoor[x]))
                x = p
            rels = []
            for idx, (x, q, _) in enumerate(steps):
                came = b if idx == 0 else steps[idx - 1][2]
                rels.append((q - came) % M.deg[x])
            expected = steps[-1][2] if steps else b
            robot.note(f"hypothesis ({y}, {b}): path {rels} expect {expected}")
            taken, outcome = [], None
            if not steps:
                s = robot.eps_here()
                arrival = (-off_u) % du
                if s is not None and (arrival - s) % du == expected:
                    outcome = "confirm"
                else:
                    outcome = "case 2"
            elif robot.eps_here() is not None:
                outcome = "case 1"
            else:
                for idx, r in enumerate(rels):
                    d_here = robot.degree()
                    if r >= d_here:
                        outcome = "absent"
                        break
                    g = (r - off_u) % du if idx == 0 else r
                    robot.go(g, "validate")
                    taken.append((g, d_here))
                    s = robot.eps_here()
                    if idx < len(rels) - 1:
                        if s is not None:
                            outcome = "case 1"
                            break
                    elif s is not None and (-s) % robot.degree() == expected:
                        outcome = "confirm"
                    else:
                        outcome = "case 2"
            if outcome == "confirm":
                confirmed = (y, b)
                M.link(k, a, y, b)
                nav.at(0, expected if steps else (b + off_u) % M.deg[0])
                robot.note(f"confirm: loop augmentation ({k}, {a}) ~ ({y}, {b})")
                break
            robot.note(f"reject {outcome} after {len(taken)} steps")
            back = 0
            for (g, dd) in reversed(taken):
                robot.go(back, "retrace")
                back = (-g) % dd
            if taken:
                off_u = (off_u + taken[0][0]) % du
        if confirmed is None:
            new_vertex(robot, M, nav, k, a)
            nav.off = off_u
    return M


def movable_epsilon(robot):
    M, nav = start_map(robot)
    while M.U():
        k, a = take_closest(robot, M, nav)
        cands = M.candidates()
        if not cands:
            new_vertex(robot, M, nav, k, a)
            continue
        robot.tie(0)
        robot.go(0, "validate")  # back to v_k along e
        nav.at(k, a)
        found = None
        left = set(cands)

        def check():
            r = robot.eps_here()
            return None if r is None else (nav.s, (nav.off + r) % M.deg[nav.s])

        if k in left:
            left.discard(k)
            found = check()
        while found is None and left:
            y = M.nearest(nav.s, left)
            left.discard(y)
            nav.go_to(y, "validate")
            found = check()
        if found is not None:
            robot.untie()
            M.link(k, a, *found)
            robot.note(f"loop augmentation ({k}, {a}) ~ {found}")
        else:
            nav.go_to(k, "retrace")
            robot.go(nav.rel(a), "retrace")
            robot.untie()
            new_vertex(robot, M, nav, k, a)
    return M


def knots_vertex(robot, probe_return=False):
    M, nav = start_map(robot)
    robot.tie()
    ids = {robot.knot(): 0}
    while M.U():
        k, a = take_closest(robot, M, nav)
        here = robot.knots_here()
        if not here:
            u = new_vertex(robot, M, nav, k, a)
            ids[robot.knot()] = u
            continue
        y = ids[here[0][0]]
        d = M.deg[y]
        sd = robot.seg_doors()
        stringed = [i for i in range(1, d) if sd.get(i, 0) > 0]
        if not stringed:
            raise Halt(f"knots-vertex: vertex {y} shows no stringed door besides the entry door")
        i = stringed[0]
        robot.go(i, "validate")
        z = ids[robot.knots_here()[0][0]]

        def fits(r):
            t = (r + i) % d
            if M.doors[y][t] is not None:
                return M.doors[y][t][0] == z
            return k == y and t == a and z == y

        rs = [r for r in M.open_doors(y) if fits(r)]
        if len(rs) != 1:
            raise Halt(f"knots-vertex: {len(rs)} doors of vertex {y} fit the knot of vertex {z} "
                       f"beyond relative door {i}; the entry door cannot be inferred")
        r = rs[0]
        M.link(k, a, y, r)
        robot.note(f"loop augmentation ({k}, {a}) ~ ({y}, {r}) via probe door {i} to {z}")
        t = (r + i) % d
        nav.at(*M.doors[y][t])
        if probe_return:
            robot.go(0, "validate")
            nav.at(y, t)
    return M


def knots_door(robot):
    M, nav = start_map(robot)
    robot.tie()
    ids = {robot.knot(0 if robot.degree() else None): 0}
    stack = [0]
    while M.U():
        x = stack[-1]
        opens = M.open_doors(x)
        if not opens:
            stack.pop()
            nav.cross(0, "travel")
            continue
        a = opens[0]
        M.taken.add((x, a))
        robot.note(f"explore e = ({x}, {a})")
        robot.go(nav.rel(a), "explore")
        here = robot.knots_here()
        if not here:
            u = new_vertex(robot, M, nav, x, a)
            ids[robot.knot(0)] = u
            stack.append(u)
            continue
        kid, kd = here[0]
        y = ids[kid]
        c = (-kd) % M.deg[y]
        M.link(x, a, y, c)
        nav.at(y, c)
        robot.note(f"loop augmentation ({x}, {a}) ~ ({y}, {c})")
        if M.U():
            nav.cross(c, "travel")
    return M


def knots_greedy(robot):
    M, nav = start_map(robot)
    robot.tie()
    ids = {robot.knot(0 if robot.degree() else None): 0}
    while M.U():
        k, a = take_closest(robot, M, nav)
        here = robot.knots_here()
        if not here:
            u = new_vertex(robot, M, nav, k, a)
            ids[robot.knot(0)] = u
            continue
        kid, kd = here[0]
        y = ids[kid]
        c = (-kd) % M.deg[y]
        M.link(k, a, y, c)
        nav.at(y, c)
        robot.note(f"loop augmentation ({k}, {a}) ~ ({y}, {c})")
    return M


def string_dfs(robot, bounded):
    """circumference (bounded=False) and bounded --length l (bounded=True)."""
    M, nav = start_map(robot)
    robot.tie()
    stack = [0]

    def free_end_door():
        f = robot.free_end_here()
        return None if f is None else (nav.s, (nav.off + f[1]) % M.deg[nav.s])

    def loop(x, a, found):
        M.link(x, a, *found)
        robot.note(f"loop augmentation ({x}, {a}) ~ {found}")
        if M.U():
            robot.pick_up()
            robot.rewind()
            nav.at(x, a)

    while M.U():
        x = stack[-1]
        opens = M.open_doors(x)
        if opens:
            a = opens[0]
            if robot.go(nav.rel(a), "explore"):
                M.taken.add((x, a))
                robot.note(f"explore e = ({x}, {a})")
                only_new = not robot.tied_here() and robot.seg_doors() == {0: 1}
                if only_new:
                    off = [v for v in M.candidates() if v not in stack] if bounded else []
                    if not off:
                        stack.append(new_vertex(robot, M, nav, x, a))
                        continue
                    robot.drop()
                    robot.go(0, "validate")
                    nav.at(x, a)
                    found, left = None, set(off)
                    while found is None and left:
                        y = M.nearest(nav.s, left)
                        left.discard(y)
                        nav.go_to(y, "validate")
                        found = free_end_door()
                    if found is not None:
                        loop(x, a, found)
                    else:
                        nav.go_to(x, "retrace")
                        robot.go(nav.rel(a), "retrace")
                        robot.pick_up()
                        stack.append(new_vertex(robot, M, nav, x, a))
                    continue
                robot.drop()
                robot.go(0, "validate")
                nav.at(x, a)
                found = free_end_door()
                while found is None:
                    if nav.s == stack[0]:
                        raise Halt("free end not found along the string")
                    nav.cross(0, "validate")
                    found = free_end_door()
                loop(x, a, found)
                continue
            robot.note(f"string exhausted at vertex {x}")
        if len(stack) > 1:
            robot.rewind()
            stack.pop()
            nav.at(*M.doors[x][0])
            continue
        if not bounded:
            raise Halt("circumference: stuck at the tie vertex with U not empty")
        robot.untie()
        t = M.nearest(nav.s, M.candidates())
        nav.go_to(t, "travel")
        robot.tie()
        stack = [t]
        robot.note(f"re-tied at vertex {t}")
    return M


ALGORITHMS = ("fixed-epsilon", "movable-epsilon", "knots-vertex", "knots-door",
              "knots-greedy", "circumference", "bounded")


# ---------------------------------------------------------------- observer side


def iso(M, world):
    """Rooted embedded isomorphism, MODEL.md section 4."""
    n = len(M.deg)
    if n != world.n:
        return False
    for s in range(n):
        for i, t in enumerate(M.doors[s]):
            if t is None or M.doors[t[0]][t[1]] != (s, i):
                return False
    f, r = {0: world.start}, {0: world.start_port}
    if M.deg[0] != len(world.ports[world.start]):
        return False
    used = {world.start}
    queue = [0]
    for s in queue:
        wv = f[s]
        d = len(world.ports[wv])
        for i in range(M.deg[s]):
            ms, mj = M.doors[s][i]
            ww, wj = world.ports[wv][(i + r[s]) % d]
            if ms in f:
                if f[ms] != ww or (mj + r[ms]) % len(world.ports[ww]) != wj:
                    return False
            else:
                if ww in used or M.deg[ms] != len(world.ports[ww]):
                    return False
                f[ms], r[ms] = ww, (wj - mj) % len(world.ports[ww])
                used.add(ww)
                queue.append(ms)
    return len(f) == n


def run(world, algo, length=None, probe_return=False):
    if algo not in ALGORITHMS:
        raise ValueError(f"unknown algorithm {algo!r}; one of {', '.join(ALGORITHMS)}")
    if algo == "bounded":
        if length is None or length < 1:
            raise ValueError("bounded needs --length L with L >= 1")
    elif length is not None:
        raise ValueError(f"{algo} takes no --length")
    kind = "epsilon" if algo in ("fixed-epsilon", "movable-epsilon") else "long"
    # far above every bound of Table I, so only a looping algorithm can hit it
    budget = min(MAX_CROSSINGS, 4 * (world.m + 1) ** 2 * (world.n + 1) + 100)
    robot, body = make_robot(world, kind, length, budget)
    fn = {
        "fixed-epsilon": fixed_epsilon,
        "movable-epsilon": movable_epsilon,
        "knots-vertex": lambda r: knots_vertex(r, probe_return),
        "knots-door": knots_door,
        "knots-greedy": knots_greedy,
        "circumference": lambda r: string_dfs(r, False),
        "bounded": lambda r: string_dfs(r, True),
    }[algo]
    halted, M = None, None
    try:
        M = fn(robot)
    except Halt as h:
        halted = str(h)
    out = {"algorithm": algo}
    if length is not None:
        out["length"] = length
    out["crossings"] = sum(body.costs.values())
    out["by_intent"] = dict(body.costs)
    out["correct"] = M is not None and not M.U() and iso(M, world)
    if halted is not None:
        out["halted"] = halted
    return out, M, body


def robot_view(body):
    """The trace with every ground-truth field removed: what invariance must preserve."""
    out = []
    for ev in body.trace:
        if ev[0] == "go":
            out.append(("go", ev[1], ev[6]))
        elif ev[0] == "refused":
            out.append(("refused", ev[3]))
        elif ev[0] == "note":
            out.append(ev)
        elif ev[0] == "knot":
            out.append(("knot", ev[1]))
        else:
            out.append((ev[0],))
    return out


def compact_trace(body):
    """One token per crossing (intent initial, world vertex.port > vertex.port) and per event."""
    ini = {"explore": "E", "travel": "T", "validate": "V", "retrace": "R", "rewind": "W"}
    toks = []
    for ev in body.trace:
        if ev[0] == "go":
            toks.append(f"{ini[ev[1]]}{ev[2]}.{ev[3]}>{ev[4]}.{ev[5]}")
        elif ev[0] in ("tie", "untie", "drop", "pickup"):
            toks.append(f"[{ev[0]}@{ev[1]}]")
        elif ev[0] == "refused":
            toks.append(f"[refused@{ev[1]}]")
        elif ev[0] == "note" and ev[1].startswith(("non-loop", "loop", "confirm", "re-tied")):
            toks.append("(" + ev[1].replace("non-loop augmentation: ", "").replace("loop augmentation ", "loop ")
                        .replace("confirm: ", "") + ")")
    return " ".join(toks)


def print_trace(body):
    k = 0
    for ev in body.trace:
        if ev[0] == "go":
            k += 1
            _, intent, v, q, w, j, i = ev
            print(f"  {k:4d} {intent:8s} {v}.{q} -> {w}.{j}   (relative door {i})")
        elif ev[0] == "note":
            print(f"       # {ev[1]}")
        else:
            print(f"       [{' '.join(map(str, ev))}]")


# ---------------------------------------------------------------- world builders


def from_edges(n, edges, rng=None, start=0, start_port=0, orders=None):
    """edges: list of (u, v). Port order per vertex: orders[v] (list of edge-end keys) or shuffled."""
    ends = [[] for _ in range(n)]
    for e, (u, v) in enumerate(edges):
        ends[u].append((e, 0))
        ends[v].append((e, 1))
    if orders is not None:
        ends = [list(o) for o in orders]
    elif rng is not None:
        for l in ends:
            rng.shuffle(l)
    where = {}
    for v, l in enumerate(ends):
        for p, key in enumerate(l):
            where[key] = (v, p)
    ports = [[where[(e, 1 - s)] for (e, s) in l] for l in ends]
    return World(ports, start, start_port)


def cycle(n):
    # vertex i: port 0 -> i+1, port 1 -> i-1 (for n >= 3)
    return from_edges(n, [(i, (i + 1) % n) for i in range(n)],
                      orders=[[(i, 0), ((i - 1) % n, 1)] for i in range(n)])


def lattice(k):
    idx = lambda r, c: r * k + c
    ports = []
    for r in range(k):
        for c in range(k):
            ps = []
            for dr, dc in ((-1, 0), (0, 1), (1, 0), (0, -1)):  # N, E, S, W
                rr, cc = r + dr, c + dc
                if 0 <= rr < k and 0 <= cc < k:
                    ps.append(idx(rr, cc))
            ports.append(ps)
    pw = [[(w, ports[w].index(v)) for w in ps] for v, ps in enumerate(ports)]
    return World(pw, 0, 0)


def random_world(rng, nmax=7, extra_max=5, nmin=1):
    n = rng.randint(nmin, nmax)
    edges = [(i, rng.randrange(i)) for i in range(1, n)]
    kind = rng.random()
    extra = 0 if kind < 0.15 else rng.randint(0, extra_max)
    for _ in range(extra):
        r = rng.random()
        if r < 0.25 or n == 1:
            u = rng.randrange(n)
            edges.append((u, u))
        elif r < 0.45 and edges:
            edges.append(rng.choice(edges))          # a parallel edge (or another loop)
        else:
            edges.append((rng.randrange(n), rng.randrange(n)))
    rng.shuffle(edges)
    perm = list(range(n))
    rng.shuffle(perm)
    edges = [(perm[u], perm[v]) for (u, v) in edges]
    w = from_edges(n, edges, rng)
    s = rng.randrange(n)
    d = len(w.ports[s])
    return World(w.ports, s, rng.randrange(d) if d else 0)


def twin(world, rng):
    perm = list(range(world.n))
    rng.shuffle(perm)
    w = world.relabelled(perm)
    for v in range(w.n):
        if rng.random() < 0.7 and w.ports[v]:
            w = w.rotated(v, rng.randrange(len(w.ports[v])))
    return w


def named_worlds():
    W = []
    W.append(("cycle-4", cycle(4)))
    # triangle 0-1-2 plus a tail vertex 3 hanging off 2
    W.append(("triangle-tail", from_edges(4, [(0, 1), (1, 2), (2, 0), (2, 3)], orders=[
        [(0, 0), (2, 1)],            # 0: to 1, to 2
        [(1, 0), (0, 1)],            # 1: to 2, to 0
        [(2, 0), (3, 0), (1, 1)],    # 2: to 0, to 3, to 1
        [(3, 1)],                    # 3: to 2
    ])))
    tt = W[-1][1]
    W.append(("triangle-tail-from-3", World(tt.ports, 3, 0)))
    W.append(("cycle-3", cycle(3)))
    W.append(("cycle-6", cycle(6)))
    for k in (3, 4, 5):
        W.append((f"lattice-{k}x{k}", lattice(k)))
    W.append(("star-5", from_edges(5, [(0, i) for i in range(1, 5)], orders=[
        [(0, 0), (1, 0), (2, 0), (3, 0)], [(0, 1)], [(1, 1)], [(2, 1)], [(3, 1)]])))
    # vertex 0: self-loop (ports 0,1) and edge to 1 (port 2); vertex 1: edge (0), self-loop (1,2)
    W.append(("self-loops", from_edges(2, [(0, 0), (0, 1), (1, 1)], orders=[
        [(0, 0), (0, 1), (1, 0)], [(1, 1), (2, 0), (2, 1)]])))
    W.append(("one-loop", from_edges(1, [(0, 0)])))
    W.append(("point", World([[]], 0, 0)))
    # two rooms, three parallel corridors, planar: order reverses at the far end
    W.append(("two-rooms-3", from_edges(2, [(0, 1)] * 3, orders=[
        [(0, 0), (1, 0), (2, 0)], [(2, 1), (1, 1), (0, 1)]])))
    # Petersen: outer i: (i+1, spoke, i-1); inner 5+i: (spoke, 5+(i+2), 5+(i-2))
    ped = [(i, (i + 1) % 5) for i in range(5)] + [(i, i + 5) for i in range(5)] + \
          [(5 + i, 5 + (i + 2) % 5) for i in range(5)]
    orders = [[(i, 0), (5 + i, 0), ((i - 1) % 5, 1)] for i in range(5)] + \
             [[(5 + i, 1), (10 + i, 0), (10 + (i - 2) % 5, 1)] for i in range(5)]
    W.append(("petersen", from_edges(10, ped, orders=orders)))
    rng = random.Random(20261212)
    for i in range(20):
        W.append((f"random-{i:02d}", random_world(rng, nmax=9, extra_max=8, nmin=3)))
    return W


def configs(world):
    out = [(a, None) for a in ALGORITHMS if a != "bounded"]
    ls = sorted(set([1, 2, 3, 4, world.n]))
    out += [("bounded", l) for l in ls]
    return out


# ---------------------------------------------------------------- self-test


def selftest(count, seed0=1):
    t0 = time.time()
    passed = failed = halted = 0
    failures = []

    def check(cond, what):
        nonlocal passed, failed
        if cond:
            passed += 1
        else:
            failed += 1
            failures.append(what)

    # the perception boundary, checked on the source: robot-side code never names ground truth
    import inspect
    robot_side = (Map, Nav, new_vertex, start_map, take_closest, fixed_epsilon, movable_epsilon,
                  knots_vertex, knots_door, knots_greedy, string_dfs)
    for obj in robot_side:
        src = inspect.getsource(obj)
        for word in ("World", "world", "ports", "Body", "body", "st", "trace", "make_robot"):
            check(not re.search(r"\b" + word + r"\b", src), f"{obj.__name__} mentions {word!r}")

    worlds = [(name, w) for name, w in named_worlds()]
    for s in range(count):
        rng = random.Random(seed0 + s)
        big = s % 5 == 4
        worlds.append((f"seed-{seed0 + s}", random_world(rng, 12 if big else 7, 12 if big else 5)))
    for name, w in worlds:
        tw = twin(w, random.Random(name))
        res = {}
        for algo, l in configs(w) + [("bounded", w.n + 3)]:
            tag = f"{name} {algo} {l}"
            try:
                out, M, body = run(w, algo, l)
            except Exception as ex:  # a crash is a failure, not the end of the test
                check(False, f"{tag} raised {ex!r}")
                continue
            res[(algo, l)] = out
            if "halted" in out:
                check(algo == "knots-vertex" and "cannot be inferred" in out["halted"], tag + " halted: " + out["halted"])
                halted += 1
            else:
                check(out["correct"], tag + " map not correct")
                check(out["by_intent"]["explore"] == w.m, tag + " explore != m")
            if algo == "knots-door":
                check(out["crossings"] <= 2 * w.m, tag + f" knots-door {out['crossings']} > 2m")
            out2, M2, body2 = run(tw, algo, l)
            check(out2 == out and (M is None) == (M2 is None) and (M is None or M.doors == M2.doors)
                  and robot_view(body) == robot_view(body2), tag + " twin differs")
            if algo == "knots-vertex":
                outr, _, _ = run(w, algo, None, probe_return=True)
                check(outr["correct"] or "halted" in outr, tag + " probe-return variant wrong")
        circ = res.get(("circumference", None))
        for l in (w.n, w.n + 3):
            check(circ is not None and res.get(("bounded", l), {}).get("by_intent") == circ["by_intent"],
                  f"{name} bounded {l} != circumference")
    # crossing totals checked by hand, crossing by crossing (README.md, "Hand checks")
    algos = ("fixed-epsilon", "movable-epsilon", "knots-vertex", "knots-door", "knots-greedy",
             "circumference", ("bounded", 1), ("bounded", 2), ("bounded", 3), ("bounded", 4))
    by_hand = {
        "cycle-4": (4, 20, 5, 4, 4, 8, 23, 16, 11, 8),
        "triangle-tail": (5, 14, 6, 5, 5, 8, 16, 11, 8, 8),
        "triangle-tail-from-3": (9, 13, 5, 4, 4, 7, 16, 16, 9, 7),
    }
    named = dict(named_worlds())
    for wname, totals in by_hand.items():
        for algo, total in zip(algos, totals):
            a, l = algo if isinstance(algo, tuple) else (algo, None)
            out, _, _ = run(named[wname], a, l)
            check(out["crossings"] == total and out["correct"],
                  f"{wname} {a} {l}: {out['crossings']} crossings, hand count {total}")
    dt = time.time() - t0
    for f in failures[:40]:
        print("FAIL", f)
    print(f"worlds: {len(worlds)}, knots-vertex halts (ambiguous entry door): {halted}, time {dt:.1f}s")
    print(f"{passed} passed, {failed} failed")
    return failed == 0


# ---------------------------------------------------------------- expected.json


def write_expected(here):
    wdir = os.path.join(here, "worlds")
    os.makedirs(wdir, exist_ok=True)
    entries = []
    for name, w in named_worlds():
        path = os.path.join(wdir, name + ".json")
        with open(path + ".tmp", "w") as f:
            json.dump(w.to_exchange(), f, indent=1)
            f.write("\n")
        os.replace(path + ".tmp", path)
        results = []
        for algo, l in configs(w):
            out, _, _ = run(w, algo, l)
            results.append(out)
        kv, _, _ = run(w, "knots-vertex", None, probe_return=True)
        entries.append({"world": name, "file": f"worlds/{name}.json", "n": w.n, "m": w.m,
                        "results": results,
                        "variants": {"knots-vertex+probe-return": kv}})
    doc = {"generator": "tests/reference/clew_ref.py --expected", "worlds": entries}
    p = os.path.join(here, "expected.json")
    with open(p + ".tmp", "w") as f:
        json.dump(doc, f, indent=1)
        f.write("\n")
    os.replace(p + ".tmp", p)
    print(f"wrote {len(entries)} worlds to {wdir} and {p}")


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("world", nargs="?")
    ap.add_argument("algo", nargs="?")
    ap.add_argument("--length", type=int)
    ap.add_argument("--trace", action="store_true")
    ap.add_argument("--probe-return", action="store_true",
                    help="knots-vertex variant: cross back after the probe")
    ap.add_argument("--selftest", action="store_true")
    ap.add_argument("--count", type=int, default=400)
    ap.add_argument("--expected", action="store_true")
    a = ap.parse_args(argv)
    here = os.path.dirname(os.path.abspath(__file__))
    if a.selftest:
        return 0 if selftest(a.count) else 1
    if a.expected:
        write_expected(here)
        return 0
    if not a.world or not a.algo:
        ap.error("WORLD.json and ALGO are required")
    try:
        with open(a.world) as f:
            world = World.from_exchange(json.load(f))
    except (OSError, ValueError, KeyError, TypeError) as e:
        print(f"{a.world}: {e}", file=sys.stderr)
        return 2
    try:
        out, M, body = run(world, a.algo, a.length, a.probe_return)
    except ValueError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    if a.trace:
        print_trace(body)
    print(json.dumps(out))
    return 0 if out["correct"] else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
