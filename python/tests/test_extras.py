"""train, QTable, the baselines as policies, render_field and video from Python."""

import json
import shutil
import subprocess

import numpy as np
import pytest

import fieldcov

TIMING = {"train_seconds", "moves_per_second", "version"}


def test_train_equals_cli(paper, fieldcov_bin, tmp_path):
    result = fieldcov.train(paper, seed=4, episodes=30)
    summary, episodes, table = result
    run = tmp_path / "run"
    subprocess.run([fieldcov_bin, "train", paper, "--seed", "4", "--episodes", "30", "--out",
                    str(run), "--quiet", "--no-figures"], check=True, capture_output=True)
    cli = json.loads((run / "summary.json").read_text())
    strip = lambda d: {k: v for k, v in d.items() if k not in TIMING}
    assert strip(summary) == strip(cli)
    assert summary["episodes"] == 30 and summary["robots"] == 3
    # The columns of episodes.csv, equal to the CLI's.
    lines = (run / "episodes.csv").read_text().splitlines()
    assert len(episodes["steps"]) == 30
    assert [int(l.split(",")[1]) for l in lines[1:]] == episodes["steps"].tolist()
    assert episodes["steps"].max() == summary["steps_max"]
    pd = pytest.importorskip("pandas")
    frame = pd.DataFrame(episodes)
    assert list(frame.columns[:3]) == ["episode", "steps", "reward"] and len(frame) == 30
    # The table equals the CLI's qtable.bin.
    table.save(str(tmp_path / "mine.bin"))
    assert (tmp_path / "mine.bin").read_bytes() == (run / "qtable.bin").read_bytes()


def test_qtable_greedy_drives_the_greedy_episode(paper, tmp_path):
    summary, _, table = fieldcov.train(paper, seed=2, episodes=60)
    path = tmp_path / "q.bin"
    table.save(str(path))
    loaded = fieldcov.QTable.load(str(path))
    assert loaded.delta == 2 and loaded.actions == 4 and loaded.design == "observation"
    assert len(loaded) == summary["q_states"] > 0
    env = fieldcov.parallel_env(paper, max_steps=summary["greedy_max_steps"])
    obs, _ = env.reset()
    pol = fieldcov.QTablePolicy(loaded)
    steps = 0
    while env.agents:
        q = loaded.values(obs["robot_0"])
        assert q.shape == (4,)
        assert loaded.greedy(obs["robot_0"]) == int(np.argmax(q))  # first max wins ties
        obs, *_ = env.step(pol.act(env))
        steps += 1
    # The same greedy episode train ran after training (final_greedy_steps, or the cap).
    assert steps == (summary["final_greedy_steps"] or summary["greedy_max_steps"])
    batch = loaded.values(np.stack([obs[a] for a in env.possible_agents]))
    assert batch.shape == (3, 4)
    with pytest.raises(ValueError):
        loaded.values(np.zeros((3, 3), dtype=np.uint8))


def eval_steps(fieldcov_bin, tmp_path, scenario, policy, world="grid"):
    out = tmp_path / f"eval-{policy}-{world}"
    subprocess.run([fieldcov_bin, "eval", scenario, "--policy", policy, "--world", world,
                    "--episodes", "1", "--out", str(out), "--quiet"], check=True,
                   capture_output=True)
    return json.loads((out / "summary.json").read_text())["steps_min"]


@pytest.mark.parametrize("name,world", [("frontier", "grid"), ("planner", "grid"),
                                        ("planner", "physics")])
def test_baselines_on_env_equal_eval(paper, fieldcov_bin, tmp_path, name, world):
    # The baseline acting through the env takes the steps `fieldcov eval --policy` reports.
    want = eval_steps(fieldcov_bin, tmp_path, paper, name, world)
    assert want is not None and want > 20
    env = fieldcov.parallel_env(paper, world=world)
    pol = fieldcov.policy(name)
    for _ in range(2 if world == "grid" else 1):  # a second episode re-plans from the reset
        env.reset()
        n = 0
        while env.agents:
            _, _, terms, _, _ = env.step(pol.act(env))
            n += 1
        assert n == want and all(terms.values())


def test_render_field_png(paper, tmp_path):
    img = fieldcov.render_field(paper, size=(200, 160), path=tmp_path / "f.png")
    assert img.shape == (160, 200, 3) and img.dtype == np.uint8
    assert (tmp_path / "f.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    phys = fieldcov.render_field(paper, world="physics", size=(200, 160))
    assert phys.shape == img.shape


@pytest.mark.skipif(shutil.which("ffmpeg") is None, reason="ffmpeg not installed")
def test_record_episode_video(paper, tmp_path):
    env = fieldcov.parallel_env(paper, render_mode="rgb_array", render_size=(160, 160))
    out = tmp_path / "ep.mp4"
    steps = fieldcov.record_episode(env, fieldcov.PlannerPolicy(), out, fps=10)
    assert steps > 28
    assert out.stat().st_size > 1000
    probe = shutil.which("ffprobe")
    if probe:
        frames = subprocess.run([probe, "-v", "error", "-count_frames", "-select_streams", "v:0",
                                 "-show_entries", "stream=nb_read_frames", "-of", "csv=p=0",
                                 str(out)], capture_output=True, text=True).stdout.strip()
        assert int(frames) == steps + 1  # the reset state and one per joint step
