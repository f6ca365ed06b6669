#!/usr/bin/env python3
"""A uniformly random agent for the twofacets agent protocol (docs/agent-protocol.md).

    twofacets run --scenario S1 --agent-cmd 'python3 examples/agents/random_agent.py' --seeds 0-9 --out D

Every action is drawn uniformly from the agent's own generator, seeded with the handshake's
agent_seed at every start, so a run is reproducible. It reports nothing at the end of an epoch:
its rows have steps and reached_goal, and an empty estimation_error. Python 3 standard library only.
"""
import json
import random
import sys

PROTOCOL = 1


def main():
    rng = random.Random()
    actions = 4
    write, flush = sys.stdout.write, sys.stdout.flush
    for line in sys.stdin:
        message = json.loads(line)
        kind = message["type"]
        if kind == "step":
            if message["terminated"] or message["truncated"]:
                write("{}\n")  # the epoch's report: nothing to report
            else:
                write('{"action":%d}\n' % rng.randrange(actions))
        elif kind == "reset":
            write('{"action":%d}\n' % rng.randrange(actions))
        elif kind == "start":
            rng.seed(message["agent_seed"])
            continue  # start has no answer
        elif kind == "hello":
            if message["protocol"] != PROTOCOL:
                sys.exit("random_agent: the suite speaks protocol %s, this agent %d" % (message["protocol"], PROTOCOL))
            actions = message["actions"]
            write(json.dumps({"protocol": PROTOCOL}) + "\n")
        elif kind == "bye":
            return 0
        flush()
    return 0


if __name__ == "__main__":
    sys.exit(main())
