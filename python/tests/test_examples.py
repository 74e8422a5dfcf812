"""The examples under examples/python/: the numpy Q-learner learns as the C++ learner does, and
the DQN runs for a short budget (when torch imports; slow)."""

import importlib.util
import sys

import numpy as np
import pytest

import fieldcov
from conftest import ROOT


def load_example(name):
    path = ROOT / "examples" / "python" / f"{name}.py"
    spec = importlib.util.spec_from_file_location(f"example_{name}", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_tabular_q_learns_like_the_cpp_learner(paper):
    ex = load_example("tabular_q")
    env = fieldcov.parallel_env(paper)
    hp = env.scenario.learner
    steps = ex.q_learning(env, 120, hp["alpha"], hp["gamma"], hp["epsilon"], hp["decay"], seed=1)
    assert len(steps) == 120 and (steps >= 29).all()  # never below the parity bound
    cpp = fieldcov.train(paper, seed=1, episodes=120).episodes["steps"]
    # It learns: the last 30 episodes are far shorter than the first 30, in both learners, and
    # the two learners' late episodes are of the same size.
    assert steps[-30:].mean() < 0.5 * steps[:30].mean()
    assert cpp[-30:].mean() < 0.5 * cpp[:30].mean()
    assert 0.5 < steps[-30:].mean() / cpp[-30:].mean() < 2.0
    mx, mn, avg = ex.table_one(steps)
    assert mx == steps.max() and mn == steps.min() and avg == steps.mean()


@pytest.mark.slow
def test_dqn_short_budget(paper):
    pytest.importorskip("torch")
    ex = load_example("dqn")
    args = type("Args", (), dict(
        scenario=paper, minutes=0.1, envs=8, threads=1, torch_threads=1, hidden=32, lr=1e-3,
        gamma=0.9, batch=64, buffer=10_000, updates_per_step=1, target_every=100,
        eps_steps=200, eps_end=0.05, episode_cap=100, seed=1, verbose=False))()
    net, stats = ex.train(args)
    assert stats["vector_steps"] > 50 and stats["updates"] > 0
    steps, coverage = ex.greedy_steps(net, paper, cap=50)
    assert 0.0 < coverage <= 1.0
    assert steps is None or steps <= 50
