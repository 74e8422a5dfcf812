"""Bad input raises fieldcov.InputError (a ValueError) with the CLI's message."""

import subprocess

import numpy as np
import pytest

import fieldcov


def cli_error(fieldcov_bin, *args):
    p = subprocess.run([fieldcov_bin, *args], capture_output=True, text=True)
    assert p.returncode == 2
    line = p.stderr.strip()
    assert line.startswith("fieldcov: ")
    return line[len("fieldcov: "):]


def test_input_error_is_value_error():
    assert issubclass(fieldcov.InputError, ValueError)


def test_bad_scenario_value_same_message_as_cli(tmp_path, fieldcov_bin, paper):
    bad = tmp_path / "bad.toml"
    text = open(paper).read().replace("alpha = 0.01", "alpha = -3")
    bad.write_text(text)
    with pytest.raises(fieldcov.InputError) as e:
        fieldcov.load_scenario(bad)
    msg = str(e.value)
    line = text.splitlines().index("alpha = -3") + 1
    assert msg.startswith(f"{bad}:{line}:")
    assert "learner.alpha" in msg
    assert msg == cli_error(fieldcov_bin, "validate", str(bad))


def test_unknown_key_and_bad_override(paper, fieldcov_bin):
    with pytest.raises(fieldcov.InputError) as e:
        fieldcov.load_scenario(paper, {"learner.alpah": 0.1})
    assert "learner.alpah" in str(e.value)
    assert str(e.value) == cli_error(fieldcov_bin, "validate", paper, "--set",
                                     "learner.alpah=0.1")
    with pytest.raises(fieldcov.InputError) as e:
        fieldcov.parallel_env(paper, overrides={"robots.count": 0})
    assert "robots.count" in str(e.value)
    with pytest.raises(fieldcov.InputError):
        fieldcov.parallel_env(paper, delta=9)


def test_missing_file_and_toml_syntax(tmp_path):
    with pytest.raises(fieldcov.InputError):
        fieldcov.load_scenario(tmp_path / "nope.toml")
    broken = tmp_path / "broken.toml"
    broken.write_text('name = "x"\n[field\n')
    with pytest.raises(fieldcov.InputError) as e:
        fieldcov.parallel_env(broken)
    assert str(e.value).startswith(f"{broken}:2:")


def test_bad_world_learner_policy(paper):
    with pytest.raises(fieldcov.InputError) as e:
        fieldcov.parallel_env(paper, world="continuous")
    assert "grid or physics" in str(e.value)
    with pytest.raises(fieldcov.InputError):
        fieldcov.VectorEnv(paper, num_envs=2, world="nope")
    with pytest.raises(fieldcov.InputError):
        fieldcov.train(paper, episodes=1, learner="fancy")
    with pytest.raises(fieldcov.InputError):
        fieldcov.BaselinePolicy("greedy")


def test_bad_qtable(tmp_path):
    bad = tmp_path / "q.bin"
    bad.write_bytes(b"not a table")
    with pytest.raises(fieldcov.InputError) as e:
        fieldcov.QTable.load(str(bad))
    assert str(bad) in str(e.value)


def test_bad_actions(paper):
    env = fieldcov.parallel_env(paper)
    env.reset()
    with pytest.raises(ValueError):
        env.step({"robot_0": 0, "robot_1": 0})  # robot_2 missing
    with pytest.raises(ValueError):
        env.step({"robot_0": 0, "robot_1": 0, "robot_2": 4})  # 4 moves only
    with pytest.raises(ValueError):
        fieldcov.VectorEnv(paper, num_envs=0)
    with pytest.raises(ValueError):
        fieldcov.parallel_env(paper, render_mode="human")
    with pytest.raises(ValueError):
        fieldcov.parallel_env(paper, max_steps=0)
