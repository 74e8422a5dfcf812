"""A Python episode equals `fieldcov replay` with the same actions, step for step: cells,
rewards and the done flag of every robot after every joint step, in both worlds."""

import subprocess

import numpy as np
import pytest

import fieldcov


def python_episode(scenario, world, steps, seed, **kw):
    env = fieldcov.parallel_env(scenario, world=world, **kw)
    obs, infos = env.reset(seed=seed)
    rng = np.random.default_rng(seed)
    rows = [[(0, i + 1, "", *infos[a]["cell"], None, False)
             for i, a in enumerate(env.possible_agents)]]
    script = []
    for s in range(steps):
        if not env.agents:
            break
        acts = {a: int(rng.integers(env.action_space(a).n)) for a in env.agents}
        script.append([acts[a] for a in env.possible_agents])
        obs, rewards, terms, truncs, infos = env.step(acts)
        rows.append([(s + 1, i + 1, fieldcov.ACTIONS[acts[a]], *infos[a]["cell"], rewards[a],
                      terms[a]) for i, a in enumerate(env.possible_agents)])
    return script, rows


def cli_trace(fieldcov_bin, tmp_path, scenario, world, script, extra=()):
    actions = tmp_path / "actions.csv"
    with open(actions, "w") as f:
        f.write("step,robot,action\n")
        for s, joint in enumerate(script):
            for i, a in enumerate(joint):
                f.write(f"{s + 1},{i + 1},{fieldcov.ACTIONS[a]}\n")
    trace = tmp_path / "trace.csv"
    subprocess.run([fieldcov_bin, "replay", scenario, "--world", world, "--actions", str(actions),
                    "--out", str(trace), *extra], check=True, capture_output=True)
    lines = trace.read_text().splitlines()
    assert lines[0] == "step,robot,action,col,row,reward,done"
    out = []
    for line in lines[1:]:
        step, robot, action, col, row, reward, done = line.split(",")
        out.append((int(step), int(robot), action, int(col), int(row),
                    float(reward) if reward else None, done == "1"))
    return out


@pytest.mark.parametrize("world,steps", [("grid", 400), ("physics", 40)])
def test_python_episode_equals_replay(paper, fieldcov_bin, tmp_path, world, steps):
    script, rows = python_episode(paper, world, steps, seed=3)
    trace = cli_trace(fieldcov_bin, tmp_path, paper, world, script)
    flat = [r for step in rows for r in step]
    assert len(flat) == len(trace) == 3 * (len(script) + 1)
    for mine, theirs in zip(flat, trace):
        if mine[0] == 0:
            assert mine[:5] == theirs[:5]
        else:
            assert mine == theirs, (mine, theirs)
    # The episode moved the robots (the test is not of robots standing still).
    assert len({r[3:5] for r in flat if r[1] == 1}) > 5


def test_replay_with_robots_delta_and_diagonals(paper, fieldcov_bin, tmp_path):
    kw = dict(robots=2, delta=1, overrides={"robots.actions": 8})
    script, rows = python_episode(paper, "grid", 150, seed=11, **kw)
    trace = cli_trace(fieldcov_bin, tmp_path, paper, "grid", script,
                      ["--robots", "2", "--delta", "1", "--set", "robots.actions=8"])
    flat = [r for step in rows for r in step][2:]
    assert flat == trace[2:]
    assert any(r[2].startswith(("up_", "down_")) for r in trace)
