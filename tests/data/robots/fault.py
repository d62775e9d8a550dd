"""A robot that misbehaves in one chosen way, for clew's fault tests:
python3 fault.py MODE [PIDFILE]."""

import json
import os
import sys
import time

mode = sys.argv[1]
if len(sys.argv) > 2:
    with open(sys.argv[2], "w") as f:
        f.write(str(os.getpid()))


def send(msg):
    sys.stdout.write(json.dumps(msg) + "\n")
    sys.stdout.flush()
    return json.loads(sys.stdin.readline())


hello = json.loads(sys.stdin.readline())
degree = hello["senses"]["degree"]

if mode == "crash":
    send({"do": "go", "door": 0, "intent": "explore"})
    sys.stderr.write("fault.py: crashing on purpose\n")
    sys.exit(7)
elif mode == "hang":
    send({"do": "go", "door": 0, "intent": "explore"})
    time.sleep(3600)
elif mode == "flood":
    chunk = "x" * 65536
    while True:
        sys.stdout.write(chunk)
elif mode == "flood_lines":
    while True:
        sys.stdout.write('{"do": "go", "door": 0}\n')
elif mode == "malformed":
    send({"do": "go", "door": 0})
    sys.stdout.write("{this is not json\n")
    sys.stdout.flush()
    sys.stdin.readline()
elif mode == "unknown":
    send({"do": "teleport", "to": 3})
elif mode == "bad_door":
    send({"do": "go", "door": degree + 5})
elif mode == "tie":
    send({"do": "tie", "door": 0})
elif mode == "knot":
    send({"do": "tie"})
    send({"do": "knot"})
elif mode == "untie_fixed":
    send({"do": "untie"})
elif mode == "take_fixed_marker":
    send({"do": "take_marker"})
elif mode == "bad_map":
    send({"do": "done", "map": {"start": 0, "start_port": 0,
                                 "vertices": [{"doors": [{"to": 5, "door": 0}]}]}})
elif mode == "wrong_map":
    send({"do": "done", "map": {"start": 0, "start_port": 0,
                                 "vertices": [{"doors": [None] * degree}]}})
elif mode == "give_up":
    send({"do": "give_up", "reason": "this world is too hard"})
elif mode == "walk_refused":
    # bounded --length 1: the second step of the walk needs a second segment.
    send({"do": "tie"})
    a = send({"do": "walk", "doors": [0, 0, 0], "intent": "explore"})
    sys.stderr.write(json.dumps(a) + "\n")
    send({"do": "give_up", "reason": "walked %d, ok %s" % (a["walked"], a["ok"])})
sys.exit(0)
