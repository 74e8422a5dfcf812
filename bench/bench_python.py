#!/usr/bin/env python3
"""Throughput of the Python module (docs/python.md, issue 16's targets), on the paper field:

  1. parallel_env.step from a Python loop with random actions, 3 robots (target >= 50 000
     joint steps/s): actions drawn ahead into an array (the env's own cost: the per-step dicts)
     and drawn per step with action_space(agent).sample() (what a naive loop pays on top);
  2. VectorEnv with K = 1024 copies on T = 2 threads (target >= 10 M robot-steps/s in the grid
     world), and the physics world's rate beside it;
  3. one Python-driven episode against the same joint steps in C++ (GridEnv.play: step and
     read every window, as the env does), as a ratio.

Not run by ctest (a benchmark, not a test):

    PYTHONPATH=build/python python3 bench/bench_python.py [--quick] [--repeats 3]
"""

import argparse
import pathlib
import time

import numpy as np

import fieldcov


def best_of(repeats, fn):
    return max(fn() for _ in range(repeats))


def parallel_rate(scenario, steps, sample):
    env = fieldcov.parallel_env(scenario, max_steps=1000)
    rng = np.random.default_rng(0)
    drawn = rng.integers(0, 4, size=(steps, 3)).tolist()
    agents = env.possible_agents
    env.reset(seed=0)
    t0 = time.perf_counter()
    if sample:
        spaces = [env.action_space(a) for a in agents]
        for _ in range(steps):
            if not env.agents:
                env.reset()
            env.step({a: s.sample() for a, s in zip(agents, spaces)})
    else:
        for joint in drawn:
            if not env.agents:
                env.reset()
            env.step(dict(zip(agents, joint)))
    return steps / (time.perf_counter() - t0)


def vector_rate(scenario, world, num_envs, threads, steps, max_steps):
    venv = fieldcov.VectorEnv(scenario, num_envs=num_envs, threads=threads, world=world,
                              max_steps=max_steps)
    rng = np.random.default_rng(0)
    pool = [rng.integers(0, 4, size=(num_envs, venv.num_agents)) for _ in range(16)]
    venv.reset(seed=0)
    venv.step(pool[0])
    t0 = time.perf_counter()
    for t in range(steps):
        venv.step(pool[t % 16])
    dt = time.perf_counter() - t0
    return steps * num_envs * venv.num_agents / dt


def episode_ratio(scenario, episodes):
    """Random-move episodes driven from Python against the same joint steps in C++: every
    episode's actions are drawn ahead, the Python loop steps them through parallel_env until
    the field is covered, then GridEnv.play steps the same actions (reset, step, read every
    window) in C++."""
    rng = np.random.default_rng(1)
    scripts = [rng.integers(0, 4, size=(20_000, 3)) for _ in range(episodes)]
    lists = [script.tolist() for script in scripts]
    env = fieldcov.parallel_env(scenario, max_steps=20_000)
    agents = env.possible_agents
    used = []
    t0 = time.perf_counter()
    for script in lists:
        env.reset()
        n = 0
        for joint in script:
            env.step(dict(zip(agents, joint)))
            n += 1
            if not env.agents:
                break
        used.append(n)
    py = time.perf_counter() - t0
    core = fieldcov.parallel_env(scenario).core
    t0 = time.perf_counter()
    for script, n in zip(scripts, used):
        core.reset()
        assert core.play(script[:n], True) == n
    cpp = time.perf_counter() - t0
    return sum(used), py, cpp


def main():
    root = pathlib.Path(__file__).resolve().parents[1]
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--scenario", default=str(root / "scenarios" / "paper-12x12.toml"))
    p.add_argument("--repeats", type=int, default=3)
    p.add_argument("--quick", action="store_true")
    args = p.parse_args()
    s, r = args.scenario, args.repeats
    q = 10 if args.quick else 1

    rows = []
    rate = best_of(r, lambda: parallel_rate(s, 200_000 // q, sample=False))
    rows.append(("parallel_env.step, 3 robots, actions drawn ahead", f"{rate:,.0f}",
                 "joint steps/s", f"{rate / 50_000:.2f} x 50 000"))
    rate = best_of(r, lambda: parallel_rate(s, 100_000 // q, sample=True))
    rows.append(("parallel_env.step, 3 robots, action_space.sample() per agent",
                 f"{rate:,.0f}", "joint steps/s", f"{rate / 50_000:.2f} x 50 000"))
    for threads in (1, 2):
        rate = best_of(r, lambda: vector_rate(s, "grid", 1024, threads, 2000 // q, 1000))
        rows.append((f"VectorEnv grid, K = 1024, T = {threads}", f"{rate / 1e6:,.2f} M",
                     "robot-steps/s", f"{rate / 10e6:.2f} x 10 M"))
    for threads in (1, 2):
        rate = best_of(1, lambda: vector_rate(s, "physics", 1024, threads, 10 if not args.quick
                                              else 2, 1000))
        rows.append((f"VectorEnv physics, K = 1024, T = {threads}", f"{rate:,.0f}",
                     "robot-steps/s", "(no target)"))
    n, py, cpp = min((episode_ratio(s, 200 // q) for _ in range(r)), key=lambda x: x[1])
    rows.append((f"{200 // q} random-move episodes ({n} joint steps), Python loop",
                 f"{n / py:,.0f}", "joint steps/s", ""))
    rows.append(("the same episodes in C++ (reset, step, every window)", f"{n / cpp:,.0f}",
                 "joint steps/s", f"Python / C++ time: {py / cpp:.1f} x"))

    print(f"fieldcov {fieldcov.__version__}, {pathlib.Path(s).name}, best of {r}")
    print("| measure | rate | unit | against the target |")
    print("|---|---:|---|---|")
    for row in rows:
        print("| " + " | ".join(row) + " |")


if __name__ == "__main__":
    main()
