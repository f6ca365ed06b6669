"""An agent that breaks the protocol on purpose (tests/agent/bad_agents_test.sh).

Usage: bad_agent.py MODE [SEED EPOCH STEP]   (MODE "fine" never misbehaves)

It plays north every step until the (seed, epoch, step) given (default 0 1 1; step 1 is the answer
to reset, step k the answer to the k-1-th step message, STEP "report" the epoch's report), then
misbehaves as MODE says. Modes of the handshake (version, noprotocol) misbehave at once. Every
mode first writes "bad_agent: MODE" to stderr, which the suite keeps in the agent's log."""
import json
import os
import signal
import sys
import time

mode = sys.argv[1]
target = (int(sys.argv[2]), int(sys.argv[3]), sys.argv[4]) if len(sys.argv) > 4 else (0, 1, "1")
sys.stderr.write("bad_agent: %s\n" % mode)
sys.stderr.flush()


def say(text):
    sys.stdout.write(text + "\n")
    sys.stdout.flush()


def misbehave():
    if mode == "exit":
        sys.exit(3)
    if mode == "killed":
        os.kill(os.getpid(), signal.SIGKILL)
    if mode == "notjson":
        say("hello there")
    elif mode == "array":
        say("[1, 2]")
    elif mode == "unknownkey":
        say('{"action": 1, "confidence": 0.5}')
    elif mode == "range":
        say('{"action": 7}')
    elif mode == "missing":
        say('{"acton": 1}')
    elif mode == "silent":
        time.sleep(60)
    elif mode == "megabytes":
        sys.stdout.write('{"action": "' + "x" * (3 << 20) + '"}\n')
        sys.stdout.flush()
        time.sleep(60)
    elif mode == "values":
        say('{"values": [1, 2, 3]}')
    else:
        sys.exit("bad_agent: unknown mode " + mode)


seed = epoch = step = 0
for line in sys.stdin:
    m = json.loads(line)
    kind = m["type"]
    if kind == "hello":
        if mode == "version":
            say('{"protocol": 2}')
        elif mode == "noprotocol":
            say('{"columns": []}')
        else:
            say('{"protocol": 1}')
        continue
    if kind == "start":
        seed = m["seed"]
        continue
    if kind == "bye":
        sys.exit(4 if mode == "byestatus" else 0)
    if kind == "reset":
        epoch, step = m["epoch"], 1
        here = "1"
    else:
        ended = m["terminated"] or m["truncated"]
        step += 1
        here = "report" if ended else str(step)
    if (seed, epoch, here) == target and mode not in ("version", "noprotocol", "byestatus", "fine"):
        misbehave()
    elif here == "report":
        say("{}")
    else:
        say('{"action": 0}')
