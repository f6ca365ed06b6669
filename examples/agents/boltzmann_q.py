#!/usr/bin/env python3
"""The paper's Q-learner with Boltzmann exploration, as an agent of the twofacets protocol.

    twofacets run --scenario S1 --agent-cmd 'python3 examples/agents/boltzmann_q.py' --seeds 0-99 --out D

The same algorithm as the built-in preset q_tmin0.05 (spec/agents/base.toml and q_tmin0.05.toml;
spec/algorithms.md P1-P3), written again from the spec with nothing but what the protocol tells
the agent (docs/agent-protocol.md):
  L1  every Q(s, a) uniform in [q_low, q_high) = [0, 1), in pair order, at every start;
  B1  the action drawn from exp((Q(s, a) - max Q(s, .)) / T) with one uniform draw, by the
      subtraction form of the spec;
  B2  T starts at t0 = 9, becomes max(floor, T * decay) after every choice (decay 0.9,
      floor 0.05) and is never reset (A1 "run");
  L2  target = reward if the step entered the goal (terminated), else reward + gamma max Q(s', .)
      with gamma the handshake's discount (0.999): a bump (s' = s, reward -2) and a move
      (reward 0) are the same rule; a cap (truncated) is not terminal;
  L3  Q(s, a) = (1 - rate) Q(s, a) + rate target, rate 1 (an assignment).
At the end of every epoch it reports V(s) = max Q(s, .) for every state (the estimation error,
P3) and its temperature and learning rate. Its generator is Python's random.Random seeded with
agent_seed, not the suite's pcg64: the same algorithm on other random numbers, so its results
agree with q_tmin0.05's in distribution, not bit for bit (tests/agent/agreement_test.cpp).
Python 3 standard library only.
"""
import argparse
import json
import math
import random
import sys

PROTOCOL = 1
ACTION_LINES = ['{"action":%d}\n' % a for a in range(64)]


class BoltzmannQ:
    """One learner; start() forgets everything, so one process can serve many seeds."""

    def __init__(self, options):
        self.options = options
        self.rng = random.Random()
        self.states = self.actions = 0
        self.gamma = options.gamma
        self.q = []
        self.temperature = options.t0
        self.state = self.action = 0

    def hello(self, message):
        self.states, self.actions = message["states"], message["actions"]
        if self.gamma is None:
            self.gamma = message["discount"]

    def start(self, agent_seed):
        self.rng.seed(agent_seed)
        o, uniform = self.options, self.rng.random
        width = o.q_high - o.q_low
        self.q = [[o.q_low + width * uniform() for _ in range(self.actions)] for _ in range(self.states)]  # L1
        self.temperature = o.t0

    def choose(self, state):
        row, t = self.q[state], self.temperature
        top = max(row)
        weights = [math.exp((v - top) / t) for v in row]  # B1
        total = 0.0
        for w in weights:
            total += w
        u = self.rng.random() * total
        chosen = 0
        for a, w in enumerate(weights):
            if w <= 0:
                continue
            if u < w:
                chosen = a
                break
            u -= w
            chosen = a
        self.temperature = max(self.options.floor, t * self.options.decay)  # B2
        self.state, self.action = state, chosen
        return chosen

    def learn(self, reward, next_state, terminated):
        target = reward if terminated else reward + self.gamma * max(self.q[next_state])  # L2
        row, rate = self.q[self.state], self.options.rate
        row[self.action] = (1.0 - rate) * row[self.action] + rate * target  # L3

    def report(self):
        return {"values": [max(row) for row in self.q],
                "record": {"temperature": self.temperature, "learning_rate": self.options.rate}}


def serve(agent, lines, write, flush):
    for line in lines:
        message = json.loads(line)
        kind = message["type"]
        if kind == "step":
            terminated = message["terminated"]
            agent.learn(message["reward"], message["state"], terminated)
            if terminated or message["truncated"]:
                write(json.dumps(agent.report()) + "\n")
            else:
                write(ACTION_LINES[agent.choose(message["state"])])
        elif kind == "reset":
            write(ACTION_LINES[agent.choose(message["state"])])
        elif kind == "start":
            agent.start(message["agent_seed"])
            continue  # start has no answer
        elif kind == "hello":
            if message["protocol"] != PROTOCOL:
                sys.exit("boltzmann_q: the suite speaks protocol %s, this agent %d" % (message["protocol"], PROTOCOL))
            agent.hello(message)
            write(json.dumps({"protocol": PROTOCOL}) + "\n")
        elif kind == "bye":
            return 0
        flush()
    return 0


def options(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--t0", type=float, default=9.0, help="initial temperature (section 3)")
    p.add_argument("--decay", type=float, default=0.9, help="temperature factor per choice (section 3)")
    p.add_argument("--floor", type=float, default=0.05, help="lowest temperature, inf(T) (section 3.3, Fig. 3)")
    p.add_argument("--gamma", type=float, default=None, help="discount (default: the handshake's)")
    p.add_argument("--rate", type=float, default=1.0, help="learning rate (A3: 1, an assignment)")
    p.add_argument("--q-low", type=float, default=0.0, help="initial Q values from [q-low, q-high) (A2)")
    p.add_argument("--q-high", type=float, default=1.0)
    return p.parse_args(argv)


if __name__ == "__main__":
    sys.exit(serve(BoltzmannQ(options(sys.argv[1:])), sys.stdin, sys.stdout.write, sys.stdout.flush))
