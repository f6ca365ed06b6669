"""examples/agents/boltzmann_q.py fed each step's reward one step late (the first step of a
seed gets 0), as a protocol that sent a reward with the wrong step would feed it
(tests/agent/agreement_test.cpp: the agreement test must reject it).
Usage: broken_reward.py EXAMPLES_DIR"""
import sys

sys.path.insert(0, sys.argv[1])
import boltzmann_q  # noqa: E402


class LateRewards(boltzmann_q.BoltzmannQ):
    late = 0.0

    def start(self, agent_seed):
        super().start(agent_seed)
        self.late = 0.0

    def learn(self, reward, next_state, terminated):
        self.late, reward = reward, self.late
        super().learn(reward, next_state, terminated)


if __name__ == "__main__":
    agent = LateRewards(boltzmann_q.options([]))
    sys.exit(boltzmann_q.serve(agent, sys.stdin, sys.stdout.write, sys.stdout.flush))
