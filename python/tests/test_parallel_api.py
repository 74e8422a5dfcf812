"""The PettingZoo Parallel API contract, checked as pettingzoo.test.parallel_api_test checks
it (without importing PettingZoo), in both worlds."""

import numpy as np
import pytest

import fieldcov


def run_api_test(env, num_cycles, seed=0):
    """pettingzoo.test.parallel_api_test's checks, as assertions."""
    assert isinstance(env.metadata, dict)
    assert "rgb_array" in env.metadata["render_modes"] and env.metadata["render_fps"] > 0
    obs, infos = env.reset(seed=seed)
    assert isinstance(obs, dict) and isinstance(infos, dict)
    assert set(env.agents) <= set(env.possible_agents)
    assert set(obs) == set(env.agents) and set(infos) == set(env.agents)
    for a in env.possible_agents:
        # The same space object every call.
        assert env.observation_space(a) is env.observation_space(a)
        assert env.action_space(a) is env.action_space(a)
    for a, o in obs.items():
        assert env.observation_space(a).contains(o), a
    live = set(env.agents)
    finished = set()
    for _ in range(num_cycles):
        actions = {a: env.action_space(a).sample(infos[a]["action_mask"].astype(np.int8))
                   for a in env.agents}
        for a, act in actions.items():
            assert env.action_space(a).contains(act)
        obs, rewards, terms, truncs, infos = env.step(actions)
        for a in env.agents:
            assert a not in finished, "an agent came back after it terminated"
        for d in (obs, rewards, terms, truncs, infos):
            assert isinstance(d, dict)
            assert set(d) == live, "every live agent in every dict, and no other"
        for a, o in obs.items():
            assert env.observation_space(a).contains(o)
            assert isinstance(rewards[a], float)
            assert isinstance(terms[a], bool) and isinstance(truncs[a], bool)
        assert set(env.agents) <= set(env.possible_agents)
        for a in list(live):
            if terms[a] or truncs[a]:
                live.remove(a)
                finished.add(a)
        assert set(env.agents) == live
        if not env.agents:
            assert finished == set(env.possible_agents)
            break
    return finished


@pytest.mark.parametrize("world", ["grid", "physics"])
def test_parallel_api_contract(paper, world):
    # Truncation after 25 joint steps: the agents leave and the episode is over.
    env = fieldcov.parallel_env(paper, world=world, max_steps=25)
    finished = run_api_test(env, 100)
    assert finished == set(env.possible_agents)
    assert env.agents == []
    with pytest.raises(RuntimeError):
        env.step({a: 0 for a in env.possible_agents})


def test_agents_and_spaces(paper):
    env = fieldcov.parallel_env(paper)
    assert env.possible_agents == ["robot_0", "robot_1", "robot_2"]
    assert env.agents == []
    env.reset()
    assert env.agents == env.possible_agents
    space = env.observation_space("robot_0")
    assert space.shape == (5, 5) and space.dtype == np.uint8  # delta 2
    act = env.action_space("robot_1")
    assert act.n == 4 and act.shape == () and act.dtype == np.int64
    assert not act.contains(4) and act.contains(3) and not act.contains(-1)
    env3 = fieldcov.parallel_env(paper, robots=5, delta=1, overrides={"robots.actions": 8})
    env3.reset()
    assert len(env3.possible_agents) == 5
    assert env3.observation_space("robot_4").shape == (3, 3)
    assert env3.action_space("robot_0").n == 8


def test_termination_when_covered(paper):
    # The planner covers the paper field: every agent terminates on the same step, then leaves.
    env = fieldcov.parallel_env(paper)
    planner = fieldcov.PlannerPolicy()
    obs, infos = env.reset()
    steps = 0
    while env.agents and steps < 1000:
        obs, rewards, terms, truncs, infos = env.step(planner.act(env))
        steps += 1
    assert env.agents == []
    assert all(terms.values()) and not any(truncs.values())
    assert infos["robot_0"]["covered"] == infos["robot_0"]["target_cells"] == 85
    assert steps > 28  # at least the parity bound, 29 joint steps (docs/paper/tables.md)
    assert not (env.state() == fieldcov.CELL_TYPES.index("uncovered")).any()


def test_observation_is_the_window(paper):
    env = fieldcov.parallel_env(paper)
    obs, infos = env.reset()
    full = env.state()
    rows, cols = full.shape
    for a in env.agents:
        col, row = infos[a]["cell"]
        o = obs[a]
        assert o[2, 2] == fieldcov.CELL_TYPES.index("robot")
        for dr in range(-2, 3):
            for dc in range(-2, 3):
                r, c = row + dr, col + dc
                want = full[r, c] if 0 <= r < rows and 0 <= c < cols else 4
                assert o[dr + 2, dc + 2] == want
        # The mask: a move is allowed where the neighbour is free.
        mask = infos[a]["action_mask"]
        for k, (dc, dr) in enumerate([(-1, 0), (0, -1), (1, 0), (0, 1)]):
            assert mask[k] == (o[2 + dr, 2 + dc] in (0, 1))


def test_same_seed_same_trajectory(paper):
    def trajectory(seed):
        env = fieldcov.parallel_env(paper, max_steps=60)
        obs, _ = env.reset(seed=seed)
        out = [np.stack([obs[a] for a in env.possible_agents])]
        while env.agents:
            acts = {a: env.action_space(a).sample() for a in env.agents}
            obs, r, _, _, infos = env.step(acts)
            out.append((tuple(acts.values()), tuple(r.values()),
                        tuple(infos[a]["cell"] for a in env.possible_agents)))
        return out

    a, b, c = trajectory(7), trajectory(7), trajectory(8)
    assert len(a) == len(b) == 61
    assert all(np.array_equal(x, y) if isinstance(x, np.ndarray) else x == y
               for x, y in zip(a, b))
    assert a[1:] != c[1:]


def test_render_and_state(paper):
    env = fieldcov.parallel_env(paper, render_mode="rgb_array", render_size=(320, 240))
    env.reset()
    img = env.render()
    assert img.shape == (240, 320, 3) and img.dtype == np.uint8
    assert img.std() > 0  # a picture, not a blank
    env.step({a: 2 for a in env.agents})
    assert not np.array_equal(img, env.render())
    st = env.state()
    assert st.shape == (12, 12) and st.dtype == np.uint8
    assert (st == 3).sum() == 3
    env.close()
    plain = fieldcov.parallel_env(paper)
    plain.reset()
    with pytest.warns(UserWarning):
        assert plain.render() is None


def test_physics_infos(paper):
    env = fieldcov.parallel_env(paper, world="physics", max_steps=5)
    obs, infos = env.reset()
    obs, rewards, terms, truncs, infos = env.step({a: 2 for a in env.agents})
    info = infos["robot_0"]
    assert set(info["outcome"]) >= {"arrived", "stalled", "timed_out", "end_error_m"}
    assert info["energy_j"] > 0 and info["sim_time_s"] > 0
    assert "collisions" in info


def test_observations_are_what_the_robots_sense(paper):
    # With sensing noise the observation is the misread window the learner sees, not the true
    # cells: every free cell read as an obstacle (phantom_obstacle = 1), the robot itself at the
    # centre. With limited communication a robot sees only the coverage it knows of.
    obstacle, uncovered, robot = (fieldcov.CELL_TYPES.index(t)
                                  for t in ("obstacle", "uncovered", "robot"))
    env = fieldcov.parallel_env(paper, overrides={"noise.sensing.phantom_obstacle": 1.0})
    obs, _ = env.reset()
    for o in obs.values():
        assert o[2, 2] == robot
        assert not (o == uncovered).any()
    ideal, _ = fieldcov.parallel_env(paper).reset()
    assert any((ideal[a] == uncovered).any() for a in ideal)
    near = fieldcov.parallel_env(paper, overrides={"communication.range": 0.0})
    far = fieldcov.parallel_env(paper)
    near.reset()
    far.reset()
    planner = fieldcov.PlannerPolicy()
    differs = False
    for _ in range(20):
        o_near = near.step(planner.act(far))[0]
        o_far = far.step(planner.act(far))[0]
        differs = differs or any((o_near[a] != o_far[a]).any() for a in o_far)
    assert differs, "robots out of range see the others' coverage as uncovered"
