"""``fieldcov.train``: the C++ learner (``fieldcov train`` without its run folder)."""

import json

from . import _fieldcov
from .parallel import load_scenario


class TrainResult:
    """What ``train`` returns: ``summary`` (the dict of summary.json), ``episodes`` (the
    columns of episodes.csv as numpy arrays: ``pandas.DataFrame(result.episodes)``) and
    ``qtable`` (a ``fieldcov.QTable``). Unpacks as ``summary, episodes, qtable``."""

    def __init__(self, summary, episodes, qtable):
        self.summary = summary
        self.episodes = episodes
        self.qtable = qtable

    def __iter__(self):
        return iter((self.summary, self.episodes, self.qtable))

    def __repr__(self):
        s = self.summary
        return (f"TrainResult({s['scenario']!r}, world={s['world']!r}, episodes={s['episodes']}, "
                f"final_greedy_steps={s['final_greedy_steps']})")


def train(scenario, world="grid", seed=1, learner="paper", episodes=None, robots=None,
          delta=None, overrides=None, layouts=None):
    """Trains a Q-table as ``fieldcov train SCENARIO --world W --seed S --learner L`` does
    (`episodes`, `robots`, `delta`, `overrides` as ``--episodes``, ``--robots``, ``--delta``,
    ``--set``; `layouts` as ``--layouts``), with the same results for the same arguments.
    Returns a ``TrainResult``. Bad input raises ``fieldcov.InputError``."""
    extra = dict(overrides or {})
    if episodes is not None:
        extra["learner.episodes"] = int(episodes)
    s = load_scenario(scenario, extra if extra else None, robots, delta)
    text, columns, table = _fieldcov.train(s, world, int(seed), learner, layouts)
    return TrainResult(json.loads(text), columns, table)
