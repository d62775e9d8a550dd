"""A client for clew's robot protocol (docs/robots.md), standard library only.

    from clew_robot import Robot
    r = Robot()                # reads clew's greeting from stdin
    r.degree, r.knots, r.senses
    r.go(0, "explore")         # True if it moved, False if refused (no string left)
    r.done(my_map)             # my_map[v][door] = (w, door_there) or None

Every method sends one message and waits for clew's answer; the senses are
updated from it. A fault clew reports raises `Fault`.
"""

import json
import sys

VERSION = 1


class Fault(Exception):
    """clew ended the run: the robot broke the protocol or a rule."""


class Robot:
    def __init__(self, stdin=None, stdout=None):
        self._in = stdin or sys.stdin
        self._out = stdout or sys.stdout
        hello = self._read()
        if hello.get("version") != VERSION:
            raise Fault("clew speaks protocol version %r, this client %d"
                        % (hello.get("version"), VERSION))
        self.oracle = hello["oracle"]
        self.senses = hello["senses"]
        self.refused = None

    # The exchange.

    def _read(self):
        line = self._in.readline()
        if not line:
            raise Fault("clew closed the connection")
        msg = json.loads(line)
        if msg.get("fault"):
            raise Fault(msg["fault"])
        return msg

    def _ask(self, msg):
        self._out.write(json.dumps(msg, separators=(",", ":")) + "\n")
        self._out.flush()
        answer = self._read()
        if "senses" in answer:
            self.senses = answer["senses"]
        self.refused = answer.get("refused")
        return answer

    # Senses (MODEL.md section 2), all in doors relative to the entry door.

    @property
    def degree(self):
        return self.senses["degree"]

    @property
    def string(self):
        """{door: segments} for the doors with string along them."""
        return {d: c for d, c in self.senses.get("string", [])}

    @property
    def tied(self):
        """None, or {"door": d or None}: the tied end is here."""
        return self.senses.get("tied")

    @property
    def free_end(self):
        """None, or {"door": d or None}: the free end is here."""
        return self.senses.get("free_end")

    @property
    def knots(self):
        """[(id, door or None)] of the knots here."""
        return [(k["id"], k.get("door")) for k in self.senses.get("knots", [])]

    @property
    def marker(self):
        return self.senses.get("marker", False)

    @property
    def holding(self):
        return self.senses.get("holding", False)

    @property
    def carrying(self):
        return self.senses.get("carrying", False)

    @property
    def string_here(self):
        s = self.senses
        return bool(s.get("string") or s.get("tied") or s.get("free_end") or s.get("knots"))

    # Actions.

    def go(self, door, intent=None):
        """Cross relative door `door`. False if refused for lack of string."""
        msg = {"do": "go", "door": door}
        if intent:
            msg["intent"] = intent
        return self._ask(msg)["ok"]

    def walk(self, doors, intent=None, until=()):
        """Cross several doors in one message; stops after the first arrival
        that shows one of `until` ("string", "knot", "marker", "tied",
        "free_end") or at a refused step. Returns the steps taken."""
        msg = {"do": "walk", "doors": list(doors)}
        if intent:
            msg["intent"] = intent
        if until:
            msg["until"] = list(until)
        return self._ask(msg)["walked"]

    def rewind(self):
        self._ask({"do": "rewind"})

    def tie(self, door=None):
        msg = {"do": "tie"}
        if door is not None:
            msg["door"] = door
        self._ask(msg)

    def untie(self):
        self._ask({"do": "untie"})

    def drop(self):
        self._ask({"do": "drop"})

    def pick_up(self):
        self._ask({"do": "pick_up"})

    def knot(self, door=None):
        """Tie a knot here (next to `door`, or plain); returns its id."""
        msg = {"do": "knot"}
        if door is not None:
            msg["door"] = door
        return self._ask(msg)["knot"]

    def place_marker(self):
        self._ask({"do": "place_marker"})

    def take_marker(self):
        self._ask({"do": "take_marker"})

    # Narration: optional, shown in clew's stepper and log, never checked.

    def explore(self, v, door):
        self._ask({"do": "explore", "v": v, "door": door})

    def non_loop(self, degree):
        self._ask({"do": "non_loop", "degree": degree})

    def loop(self, v, door, to_v, to_door):
        self._ask({"do": "loop", "v": v, "door": door, "to_v": to_v, "to_door": to_door})

    def recognise(self, v):
        self._ask({"do": "recognise", "v": v})

    def visit(self, v):
        self._ask({"do": "visit", "v": v})

    def test(self, k, of, v, door, path=()):
        self._ask({"do": "test", "k": k, "of": of, "v": v, "door": door, "path": list(path)})

    def reject(self, case, after=0):
        self._ask({"do": "reject", "case": case, "after": after})

    def confirm(self):
        self._ask({"do": "confirm"})

    def defer(self, v, door):
        self._ask({"do": "defer", "v": v, "door": door})

    def note(self, text):
        """Free text for clew's log (at most 200 characters are kept)."""
        self._ask({"do": "note", "text": str(text)})

    # The end.

    def done(self, doors):
        """Hand in the map: doors[v][i] = (w, j) or None; vertex 0 is the
        start and its door 0 the door 0 sensed there at the start."""
        vertices = [{"doors": [None if d is None else {"to": d[0], "door": d[1]}
                               for d in vs]} for vs in doors]
        self._ask({"do": "done", "map": {"start": 0, "start_port": 0, "vertices": vertices}})

    def give_up(self, reason=""):
        self._ask({"do": "give_up", "reason": reason})
