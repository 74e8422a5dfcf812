#!/usr/bin/env python3
"""Tabular Q-learning in a few lines of numpy on fieldcov.parallel_env: the paper's learner
(Zhu et al.), written in Python, against the C++ learner's Table I figures.

The algorithm is the C++ learner's (learner/qlearning.h): one Q-table shared by the robots,
keyed by the robot's (2 delta + 1)^2 window; epsilon multiplied by the decay before each
episode; one exploration coin per joint step for the whole team (all random or all greedy,
ties to the first action); after the joint step the robots update the table in robot order.
Only the random numbers differ (numpy's here, core::Rng there), so the figures agree within
their spread over seeds, not digit for digit.

    PYTHONPATH=build/python python3 examples/python/tabular_q.py --seeds 5
"""

import argparse
import pathlib
import time

import numpy as np

import fieldcov


def q_learning(env, episodes, alpha, gamma, epsilon, decay, seed):
    """Steps per episode of the paper's Q-learning on `env`."""
    rng = np.random.default_rng(seed)
    q = {}                                     # window bytes -> [Q(s, a) for a in actions]
    n_act = env.action_space(env.possible_agents[0]).n
    zero = [0.0] * n_act
    steps = []
    for _ in range(episodes):
        epsilon *= decay
        obs, _ = env.reset()
        keys = [obs[a].tobytes() for a in env.possible_agents]
        t = 0
        while env.agents:
            if rng.random() < epsilon:
                acts = rng.integers(n_act, size=len(keys)).tolist()
            else:
                acts = [(lambda r: r.index(max(r)))(q.get(k, zero)) for k in keys]
            obs, rewards, *_ = env.step(dict(zip(env.possible_agents, acts)))
            nxt = [obs[a].tobytes() for a in env.possible_agents]
            for i, a in enumerate(env.possible_agents):  # robot order, one shared table
                row = q.setdefault(keys[i], list(zero))
                best = max(q.get(nxt[i], zero))
                row[acts[i]] = (1 - alpha) * row[acts[i]] + alpha * (rewards[a] + gamma * best)
            keys = nxt
            t += 1
        steps.append(t)
    return np.array(steps)


def table_one(steps):
    """Table I's figures: max, min and mean after episode 500 (all episodes if fewer)."""
    after = steps[500:] if len(steps) > 500 else steps
    return steps.max(), steps.min(), after.mean()


def main():
    root = pathlib.Path(__file__).resolve().parents[2]
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--scenario", default=str(root / "scenarios" / "paper-12x12.toml"))
    p.add_argument("--robots", type=int, default=3)
    p.add_argument("--delta", type=int, default=2)
    p.add_argument("--episodes", type=int, default=1000)
    p.add_argument("--seeds", type=int, default=5)
    p.add_argument("--no-cpp", action="store_true", help="skip the C++ learner's runs")
    args = p.parse_args()

    env = fieldcov.parallel_env(args.scenario, robots=args.robots, delta=args.delta)
    hp = env.scenario.learner
    rows = {"python (numpy)": [], "C++ learner": []}
    t0 = time.perf_counter()
    for seed in range(1, args.seeds + 1):
        steps = q_learning(env, args.episodes, hp["alpha"], hp["gamma"], hp["epsilon"],
                           hp["decay"], seed)
        rows["python (numpy)"].append(table_one(steps))
    py_seconds = time.perf_counter() - t0
    if not args.no_cpp:
        for seed in range(1, args.seeds + 1):
            cols = fieldcov.train(args.scenario, seed=seed, episodes=args.episodes,
                                  robots=args.robots, delta=args.delta).episodes
            rows["C++ learner"].append(table_one(cols["steps"]))
    print(f"{env.scenario.name}, N = {args.robots}, delta = {args.delta}, {args.episodes} "
          f"episodes, seeds 1..{args.seeds} (Python learner: {py_seconds:.1f} s)")
    print("| learner | max | min | avg after ep. 500 |")
    print("|---|---:|---:|---:|")
    for name, figures in rows.items():
        if not figures:
            continue
        f = np.array(figures, dtype=float)
        m, s = f.mean(axis=0), f.std(axis=0, ddof=1) if len(f) > 1 else np.zeros(3)
        print(f"| {name} | {m[0]:.0f} ± {s[0]:.0f} | {m[1]:.1f} ± {s[1]:.1f} | "
              f"{m[2]:.1f} ± {s[2]:.1f} |")


if __name__ == "__main__":
    main()
