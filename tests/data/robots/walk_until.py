"""Ties the string, knots the start, then walks door 1 round a cycle until it
sees a knot: reports the walk's answer in its give-up reason."""
import json
import sys

sys.stdin.readline()


def send(msg):
    sys.stdout.write(json.dumps(msg) + "\n")
    sys.stdout.flush()
    return json.loads(sys.stdin.readline())


send({"do": "tie"})
send({"do": "knot"})
a = send({"do": "walk", "doors": [1] * 10, "intent": "explore", "until": ["knot"]})
send({"do": "give_up", "reason": "walked %s stopped %s knots %s"
      % (a["walked"], a.get("stopped"), a["senses"].get("knots"))})
