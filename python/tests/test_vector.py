"""VectorEnv: copy k equals a single env with copy k's seed, next-step autoreset, threads do
not change results, shapes and dtypes."""

import numpy as np
import pytest

import fieldcov


def single_run(scenario, world, seed, actions, max_steps):
    """The single env with `seed`, stepped with `actions` and autoreset as the vector env does."""
    env = fieldcov.parallel_env(scenario, world=world, max_steps=max_steps)
    obs, infos = env.reset(seed=seed)
    out = [np.stack([obs[a] for a in env.possible_agents])]
    rewards_out, flags = [], []
    for joint in actions:
        if not env.agents:  # next-step autoreset
            obs, infos = env.reset(seed=seed)
            r, term, trunc = [0.0] * len(env.possible_agents), False, False
        else:
            obs, rew, terms, truncs, infos = env.step(
                {a: int(joint[i]) for i, a in enumerate(env.possible_agents)})
            r = [rew[a] for a in env.possible_agents]
            term, trunc = terms["robot_0"], truncs["robot_0"]
        out.append(np.stack([obs[a] for a in env.possible_agents]))
        rewards_out.append(r)
        flags.append((term, trunc))
    return out, rewards_out, flags


@pytest.mark.parametrize("world,scenario_fixture,steps", [
    ("grid", "random_field", 90), ("grid", "paper", 90), ("physics", "random_field", 12)])
def test_copy_k_equals_single_env(request, world, scenario_fixture, steps):
    scenario = request.getfixturevalue(scenario_fixture)
    K, seed, max_steps = 4, 100, 40
    venv = fieldcov.VectorEnv(scenario, num_envs=K, threads=2, world=world, max_steps=max_steps)
    obs, infos = venv.reset(seed=seed)
    rng = np.random.default_rng(5)
    actions = rng.integers(0, 4, size=(steps, K, venv.num_agents))
    got_obs = [[obs[k].copy()] for k in range(K)]
    got_r = [[] for _ in range(K)]
    got_f = [[] for _ in range(K)]
    for t in range(steps):
        obs, rew, term, trunc, infos = venv.step(actions[t])
        for k in range(K):
            got_obs[k].append(obs[k].copy())
            got_r[k].append(rew[k].tolist())
            got_f[k].append((bool(term[k]), bool(trunc[k])))
    for k in range(K):
        want_obs, want_r, want_f = single_run(scenario, world, seed + k, actions[:, k],
                                              max_steps)
        assert all(np.array_equal(a, b) for a, b in zip(got_obs[k], want_obs)), k
        assert got_r[k] == want_r, k
        assert got_f[k] == want_f, k
    if world == "grid":
        # 90 steps with a cap of 40: every copy was truncated and autoreset at least once.
        assert all(any(tr for _, tr in got_f[k]) for k in range(K))
    if scenario_fixture == "random_field":
        # Seeded layouts: the copies' fields differ.
        assert len({venv.target_cells(k) for k in range(K)}) > 1 or \
            not np.array_equal(got_obs[0][0], got_obs[1][0])


def test_threads_do_not_change_results(paper):
    rng = np.random.default_rng(1)
    actions = rng.integers(0, 4, size=(50, 64, 3))
    results = []
    for threads in (1, 2, 3):
        venv = fieldcov.VectorEnv(paper, num_envs=64, threads=threads, max_steps=30)
        venv.reset(seed=0)
        acc = []
        for t in range(50):
            obs, rew, term, trunc, infos = venv.step(actions[t])
            acc.append((obs.copy(), rew.copy(), term.copy(), trunc.copy()))
        results.append(acc)
    for other in results[1:]:
        for a, b in zip(results[0], other):
            assert all(np.array_equal(x, y) for x, y in zip(a, b))


def test_shapes_and_autoreset(paper):
    venv = fieldcov.VectorEnv(paper, num_envs=3, threads=1, max_steps=2)
    obs, infos = venv.reset()
    assert obs.shape == (3, 3, 5, 5) and obs.dtype == np.uint8
    assert venv.observation_space.contains(obs)
    a = venv.action_space.sample()
    assert a.shape == (3, 3) and venv.action_space.contains(a)
    obs, rew, term, trunc, infos = venv.step(a)
    assert rew.shape == (3, 3) and rew.dtype == np.float64
    assert term.dtype == np.bool_ and trunc.shape == (3,)
    assert not trunc.any() and (infos["steps"] == 1).all()
    obs, rew, term, trunc, infos = venv.step(a)
    assert trunc.all() and (infos["steps"] == 2).all()
    obs, rew, term, trunc, infos = venv.step(a)  # the autoreset step
    assert not trunc.any() and (rew == 0).all() and (infos["steps"] == 0).all()
    assert (infos["episodes"] == 2).all()
    with pytest.raises(ValueError):
        venv.step(np.zeros((2, 3), dtype=np.int64))
    with pytest.raises(ValueError):
        venv.step(np.full((3, 3), 4))
