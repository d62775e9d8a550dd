"""Walks door 0 forever, reading every answer: never done."""
import json
import sys

sys.stdin.readline()
while True:
    sys.stdout.write('{"do": "go", "door": 0}\n')
    sys.stdout.flush()
    if not sys.stdin.readline():
        break
