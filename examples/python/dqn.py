#!/usr/bin/env python3
"""A small DQN in PyTorch on fieldcov, with parameter sharing: one network maps any robot's
(2 delta + 1)^2 window (one-hot cell types) to its move values, trained on the paper field from
the transitions of every robot of a fieldcov.VectorEnv (K copies stepped in C++). Its greedy
steps are printed beside the tabular learner's (C++, `fieldcov.train`) and the baselines'.

    PYTHONPATH=build/python python3 examples/python/dqn.py --minutes 4

Needs PyTorch (Debian python3-torch: scripts/setup.sh --torch).
"""

import argparse
import pathlib
import time

import numpy as np
import torch
from torch import nn

import fieldcov

N_TYPES = len(fieldcov.CELL_TYPES)


def one_hot(windows):
    """uint8 windows (..., S, S) -> float one-hot (..., S * S * 6)."""
    t = torch.as_tensor(windows, dtype=torch.long)
    return nn.functional.one_hot(t.flatten(-2), N_TYPES).flatten(-2).float()


def make_net(side, actions, hidden):
    return nn.Sequential(nn.Linear(side * side * N_TYPES, hidden), nn.ReLU(),
                         nn.Linear(hidden, hidden), nn.ReLU(), nn.Linear(hidden, actions))


def greedy_steps(net, scenario, cap, world="grid", epsilon=0.0, seed=0):
    """Joint steps of one episode of the network's moves (every robot takes its window's best
    move; with `epsilon`, a random one with that probability) and the coverage reached (None
    steps when it did not finish within `cap`)."""
    env = fieldcov.parallel_env(scenario, world=world, max_steps=cap)
    rng = np.random.default_rng(seed)
    obs, infos = env.reset()
    steps = 0
    terms = {}
    while env.agents:
        with torch.no_grad():
            q = net(one_hot(np.stack([obs[a] for a in env.possible_agents])))
        acts = q.argmax(dim=1).tolist()
        if epsilon > 0.0:
            acts = [int(rng.integers(len(q[0]))) if rng.random() < epsilon else a for a in acts]
        obs, _, terms, _, infos = env.step(dict(zip(env.possible_agents, acts)))
        steps += 1
    info = infos["robot_0"]
    done = all(terms.values())
    return (steps if done else None), info["covered"] / info["target_cells"]


def train(args):
    torch.manual_seed(args.seed)
    torch.set_num_threads(args.torch_threads)
    rng = np.random.default_rng(args.seed)
    venv = fieldcov.VectorEnv(args.scenario, num_envs=args.envs, threads=args.threads,
                              max_steps=args.episode_cap)
    K, N = venv.num_envs, venv.num_agents
    side = venv.single_observation_space.shape[-1]
    A = int(venv.single_action_space.nvec[0])
    net, target = make_net(side, A, args.hidden), make_net(side, A, args.hidden)
    target.load_state_dict(net.state_dict())
    opt = torch.optim.Adam(net.parameters(), lr=args.lr)
    cap = args.buffer
    buf_o = np.zeros((cap, side, side), np.uint8)
    buf_n = np.zeros((cap, side, side), np.uint8)
    buf_a = np.zeros(cap, np.int64)
    buf_r = np.zeros(cap, np.float32)
    buf_d = np.zeros(cap, np.float32)
    size = pos = 0
    obs, infos = venv.reset(seed=args.seed)
    obs = obs.copy()
    fresh = np.zeros(K, bool)  # the copy's last step ended its episode: this step resets it
    t0 = time.perf_counter()
    updates = vsteps = episodes = 0
    eps = 1.0
    finished_steps = []
    while time.perf_counter() - t0 < args.minutes * 60:
        eps = max(args.eps_end, 1.0 - vsteps / args.eps_steps)
        with torch.no_grad():
            q = net(one_hot(obs.reshape(K * N, side, side)))
        acts = q.argmax(dim=1).numpy().reshape(K, N)
        explore = rng.random((K, N)) < eps
        acts[explore] = rng.integers(A, size=int(explore.sum()))
        nobs, rew, term, trunc, infos = venv.step(acts)
        live = ~fresh  # next-step autoreset: a resetting copy's step is no transition
        idx = np.flatnonzero(np.repeat(live, N))
        if idx.size:
            m = idx.size
            slots = (pos + np.arange(m)) % cap
            buf_o[slots] = obs.reshape(K * N, side, side)[idx]
            buf_n[slots] = nobs.reshape(K * N, side, side)[idx]
            buf_a[slots] = acts.reshape(-1)[idx]
            buf_r[slots] = rew.reshape(-1)[idx] / 10.0
            buf_d[slots] = np.repeat(term, N)[idx]  # truncation bootstraps, termination not
            pos, size = (pos + m) % cap, min(cap, size + m)
        ended = (term | trunc) & live
        episodes += int(ended.sum())
        finished_steps += infos["steps"][term & live].tolist()
        fresh = term | trunc
        obs = nobs.copy()
        vsteps += 1
        if size >= args.batch:
            for _ in range(args.updates_per_step):
                b = rng.integers(size, size=args.batch)
                with torch.no_grad():
                    best = net(one_hot(buf_n[b])).argmax(dim=1, keepdim=True)  # double DQN
                    nq = target(one_hot(buf_n[b])).gather(1, best).squeeze(1)
                    y = torch.as_tensor(buf_r[b]) + args.gamma * (1 - torch.as_tensor(buf_d[b])) * nq
                qa = net(one_hot(buf_o[b])).gather(1, torch.as_tensor(buf_a[b])[:, None]).squeeze(1)
                loss = nn.functional.smooth_l1_loss(qa, y)
                opt.zero_grad()
                loss.backward()
                opt.step()
                updates += 1
                if updates % args.target_every == 0:
                    target.load_state_dict(net.state_dict())
        if args.verbose and vsteps % 500 == 0:
            recent = finished_steps[-50:]
            print(f"  {time.perf_counter() - t0:6.0f} s  vector steps {vsteps}  eps {eps:.2f}  "
                  f"episodes {episodes}  mean steps of the last completed "
                  f"{np.mean(recent) if recent else float('nan'):.1f}", flush=True)
    return net, dict(seconds=time.perf_counter() - t0, vector_steps=vsteps, updates=updates,
                     episodes=episodes, robot_steps=vsteps * K * N)


def main():
    root = pathlib.Path(__file__).resolve().parents[2]
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--scenario", default=str(root / "scenarios" / "paper-12x12.toml"))
    p.add_argument("--minutes", type=float, default=4.0)
    p.add_argument("--envs", type=int, default=32)
    p.add_argument("--threads", type=int, default=1, help="VectorEnv threads")
    p.add_argument("--torch-threads", type=int, default=1)
    p.add_argument("--hidden", type=int, default=64)
    p.add_argument("--lr", type=float, default=1e-3)
    p.add_argument("--gamma", type=float, default=0.9)
    p.add_argument("--batch", type=int, default=64)
    p.add_argument("--buffer", type=int, default=200_000)
    p.add_argument("--updates-per-step", type=int, default=1)
    p.add_argument("--target-every", type=int, default=500)
    p.add_argument("--eps-steps", type=int, default=3000, help="vector steps from eps 1 to the end")
    p.add_argument("--eps-end", type=float, default=0.05)
    p.add_argument("--episode-cap", type=int, default=400)
    p.add_argument("--greedy-cap", type=int, default=1000)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--cpp-seeds", type=int, default=5, help="tabular C++ runs to compare (0: none)")
    p.add_argument("--verbose", action="store_true")
    args = p.parse_args()

    net, stats = train(args)
    steps, coverage = greedy_steps(net, args.scenario, args.greedy_cap)
    print(f"DQN: {stats['seconds']:.0f} s, {stats['vector_steps']} vector steps "
          f"({stats['robot_steps']} robot steps), {stats['updates']} updates, "
          f"{stats['episodes']} training episodes")
    rows = [("DQN, shared network (greedy)",
             f"{steps}" if steps is not None else f"not finished in {args.greedy_cap} "
             f"({100 * coverage:.0f}% covered)")]
    runs = [greedy_steps(net, args.scenario, args.greedy_cap, epsilon=0.05, seed=s)
            for s in range(20)]
    done = [n for n, _ in runs if n is not None]
    rows.append(("DQN, epsilon 0.05 (20 episodes)",
                 f"{np.mean(done):.1f} ({len(done)}/20 completed)" if done else "none completed"))
    if args.cpp_seeds > 0:
        greedy = []
        for seed in range(1, args.cpp_seeds + 1):
            s = fieldcov.train(args.scenario, seed=seed).summary
            greedy.append(s["final_greedy_steps"])
        done = [g for g in greedy if g is not None]
        rows.append((f"tabular Q-learning, C++ (final greedy, seeds 1..{args.cpp_seeds})",
                     f"{np.mean(done):.1f} ({len(done)}/{len(greedy)} completed)" if done
                     else f"none completed of {len(greedy)}"))
    env = fieldcov.parallel_env(args.scenario)
    for name in ("frontier", "planner"):
        pol = fieldcov.policy(name)
        env.reset()
        n = 0
        while env.agents:
            env.step(pol.act(env))
            n += 1
        rows.append((f"{name} baseline", str(n)))
    print("| policy | greedy joint steps to cover the paper field (N = 3, delta = 2) |")
    print("|---|---:|")
    for name, value in rows:
        print(f"| {name} | {value} |")
    return steps, coverage


if __name__ == "__main__":
    main()
