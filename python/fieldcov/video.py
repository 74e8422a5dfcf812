"""Pictures and videos from Python: ``render_field`` (a scenario as loaded, as
``fieldcov render``), ``record_episode`` (an MP4 of an env episode, frames from ``env.render()``,
encoded by the ffmpeg pipe of render/video.h) and ``VideoRecorder`` (record while stepping)."""

import os

from . import _fieldcov
from .parallel import load_scenario


def render_field(scenario, world="grid", size=(640, 640), path=None, robots=None, delta=None,
                 overrides=None):
    """The scenario at the start of an episode (raster, starts, windows) as an H x W x 3 uint8
    array; with `path`, also written as a PNG."""
    s = load_scenario(scenario, overrides, robots, delta)
    core = (_fieldcov.PhysicsEnv if _fieldcov.parse_world(world) else _fieldcov.GridEnv)(s)
    image = core.render(int(size[0]), int(size[1]))
    if path is not None:
        _fieldcov.write_png(os.fspath(path), image)
    return image


class VideoRecorder:
    """Writes ``env.render()`` frames to an MP4: ``capture()`` after reset and after each step,
    ``close()`` at the end (the file appears then). The env needs render_mode="rgb_array"."""

    def __init__(self, env, path, fps=None):
        if env.render_mode != "rgb_array":
            raise ValueError("VideoRecorder: the env needs render_mode='rgb_array'")
        w, h = env.render_size
        if w % 2 or h % 2:
            raise ValueError("VideoRecorder: render_size must have even sides (H.264)")
        self.env = env
        self.path = os.fspath(path)
        self._writer = _fieldcov.VideoWriter(self.path, w, h,
                                             float(fps or env.metadata["render_fps"]))

    def capture(self):
        self._writer.write(self.env.render())

    @property
    def frames(self):
        return self._writer.frames

    def close(self):
        self._writer.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        if exc[0] is None:
            self.close()


def record_episode(env, policy, path, fps=None, seed=None, max_steps=None):
    """Runs one episode of `policy` (anything with ``act(env) -> {agent: action}``) on `env` and
    writes it to the MP4 `path`, one frame per joint step. Returns the number of joint steps."""
    env.reset(seed=seed)
    steps = 0
    with VideoRecorder(env, path, fps) as rec:
        rec.capture()
        while env.agents and (max_steps is None or steps < max_steps):
            env.step(policy.act(env))
            steps += 1
            rec.capture()
    return steps
