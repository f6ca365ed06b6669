"""examples/agents/boltzmann_q.py fed each step's state one step late (the state before the
action instead of after it), as a protocol that sent the observation before applying the move
would feed it (tests/agent/agreement_test.cpp: the agreement test must reject it).
Usage: broken_state.py EXAMPLES_DIR"""
import sys

sys.path.insert(0, sys.argv[1])
import boltzmann_q  # noqa: E402


class LateStates(boltzmann_q.BoltzmannQ):
    previous = 0
    pending = None

    def start(self, agent_seed):
        # Each seed from nothing: a state left from the seed this process served before would make
        # the rows depend on which process served which seed, and so on the thread schedule.
        super().start(agent_seed)
        self.previous, self.pending = 0, None

    def learn(self, reward, next_state, terminated):
        self.pending, self.previous = self.previous, next_state
        super().learn(reward, self.pending, terminated)

    def choose(self, state):
        if self.pending is None:  # reset: the epoch's first state is right
            self.previous = state
        else:
            state, self.pending = self.pending, None
        return super().choose(state)


if __name__ == "__main__":
    agent = LateStates(boltzmann_q.options([]))
    sys.exit(boltzmann_q.serve(agent, sys.stdin, sys.stdout.write, sys.stdout.flush))
