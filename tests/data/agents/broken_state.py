"""examples/agents/boltzmann_q.py fed every state shifted by one, as a protocol that numbered
states wrong would feed it (tests/agent/agreement_test.cpp: the agreement test must reject it).
Usage: broken_state.py EXAMPLES_DIR"""
import sys

sys.path.insert(0, sys.argv[1])
import boltzmann_q  # noqa: E402


class ShiftedStates(boltzmann_q.BoltzmannQ):
    def choose(self, state):
        return super().choose((state + 1) % self.states)

    def learn(self, reward, next_state, terminated):
        super().learn(reward, (next_state + 1) % self.states, terminated)


if __name__ == "__main__":
    agent = ShiftedStates(boltzmann_q.options([]))
    sys.exit(boltzmann_q.serve(agent, sys.stdin, sys.stdout.write, sys.stdout.flush))
