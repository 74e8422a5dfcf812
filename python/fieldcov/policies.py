"""Policies that act on a ``parallel_env``: the frontier and planner baselines (C++,
baselines/), a saved Q-table acting greedily, and uniformly random moves. Each has
``act(env) -> {agent: action}`` for the env's live agents, and ``actions(env)`` (an int64 array,
one action per robot in robot order)."""

import numpy as np

from . import _fieldcov


class BaselinePolicy:
    """A fieldcov baseline ("frontier" or "planner") in C++, on the env's own C++ state. It
    starts again (the planner plans again) whenever the env was reset."""

    def __init__(self, name):
        self._policy = _fieldcov.Baseline(name)
        self.name = self._policy.name

    def actions(self, env):
        return self._policy.act(env.core)

    def act(self, env):
        a = self._policy.act(env.core).tolist()
        return {agent: a[env._index[agent]] for agent in env.agents}

    def __repr__(self):
        return f"fieldcov.BaselinePolicy({self.name!r})"


class FrontierPolicy(BaselinePolicy):
    """Nearest known uncovered cell, claimed (baselines/frontier.h)."""

    def __init__(self):
        super().__init__("frontier")


class PlannerPolicy(BaselinePolicy):
    """Offline balanced regions and routes with full knowledge (baselines/planner.h)."""

    def __init__(self):
        super().__init__("planner")


class QTablePolicy:
    """A Q-table (``fieldcov.QTable``) acting greedily on each robot's window."""

    def __init__(self, table):
        self.table = table

    def actions(self, env):
        return np.asarray(self.table.greedy(env.core.observe()), dtype=np.int64)

    def act(self, env):
        a = self.actions(env).tolist()
        return {agent: a[env._index[agent]] for agent in env.agents}


class RandomPolicy:
    """Uniformly random moves from the agents' (seeded) action spaces."""

    def actions(self, env):
        return np.array([env.action_space(a).sample() for a in env.possible_agents],
                        dtype=np.int64)

    def act(self, env):
        return {a: env.action_space(a).sample() for a in env.agents}


def policy(name):
    """"frontier", "planner" or "random"; a path to a qtable.bin loads a QTablePolicy."""
    if name == "random":
        return RandomPolicy()
    if name in ("frontier", "planner"):
        return BaselinePolicy(name)
    return QTablePolicy(_fieldcov.QTable.load(str(name)))
