"""``fieldcov.VectorEnv``: K copies of a world stepped together in C++ on T threads.

Arrays in and out, no Python loop per robot or per copy: ``step(actions[K, N])`` returns
``observations[K, N, S, S]`` (uint8 cell types), ``rewards[K, N]`` (float64),
``terminations[K]``, ``truncations[K]`` (bool) and ``infos`` (arrays: ``cells[K, N, 2]``,
``covered[K]``, ``steps[K]``, ``episodes[K]``). Autoreset is Gymnasium's *next-step* mode: the
step after a copy terminated or was truncated resets that copy (its actions are ignored, its
rewards are 0, both flags false) and returns its first observation.

The arrays are written in place by C++ and returned as the same numpy objects every step (no
allocation per step): copy them (``obs.copy()``) to keep a step's values past the next step.
"""

import numpy as np

from . import _fieldcov
from .parallel import CELL_TYPES, load_scenario
from .spaces import Box, MultiDiscrete


class VectorEnv:
    """K copies of `scenario` in `world` (see the module's docstring)."""

    metadata = {"autoreset_mode": "next_step", "render_modes": []}

    def __init__(self, scenario, num_envs=8, threads=1, world="grid", robots=None, delta=None,
                 overrides=None, max_steps=None):
        self.scenario = load_scenario(scenario, overrides, robots, delta)
        self.world = world
        physics = _fieldcov.parse_world(world)
        if max_steps is None:
            probe = (_fieldcov.PhysicsEnv if physics else _fieldcov.GridEnv)(self.scenario)
            max_steps = probe.max_steps_default
        self.max_steps = int(max_steps)
        cls = _fieldcov.PhysicsVector if physics else _fieldcov.GridVector
        self._core = cls(self.scenario, int(num_envs), int(threads), self.max_steps)
        self.num_envs = self._core.num_envs
        self.num_agents = self._core.robots
        self.threads = int(threads)
        self.possible_agents = [f"robot_{i}" for i in range(self.num_agents)]
        b = self._core.buffers()
        self._obs = b["observations"]
        self._rewards = b["rewards"]
        self._term = b["terminations"].view(np.bool_)
        self._trunc = b["truncations"].view(np.bool_)
        self._infos = {"cells": b["cells"], "covered": b["covered"], "steps": b["steps"],
                       "episodes": b["episodes"]}
        side = self._core.side
        self.single_observation_space = Box(0, len(CELL_TYPES) - 1,
                                            (self.num_agents, side, side), np.uint8)
        self.observation_space = Box(0, len(CELL_TYPES) - 1,
                                     (self.num_envs, self.num_agents, side, side), np.uint8)
        self.single_action_space = MultiDiscrete(np.full(self.num_agents, self._core.actions))
        self.action_space = MultiDiscrete(
            np.full((self.num_envs, self.num_agents), self._core.actions))
        self._reset_done = False

    @property
    def core(self):
        return self._core

    def target_cells(self, k=0):
        """Target cells of copy k (they differ between copies on seeded layouts)."""
        return self._core.target_cells(int(k))

    def reset(self, seed=None, options=None):
        """Resets every copy: ``(observations, infos)``. With `seed` (an int, copy k gets
        seed + k; or a list of K seeds) the action spaces are seeded and, on a scenario whose
        layout or placement is drawn from a seed, copy k draws the layout of its seed, as
        ``parallel_env(...).reset(seed=seed + k)`` does."""
        seeds = None
        if seed is not None:
            if isinstance(seed, (list, tuple, np.ndarray)):
                seeds = [int(s) for s in seed]
                if len(seeds) != self.num_envs:
                    raise ValueError(f"reset: {len(seeds)} seeds for {self.num_envs} copies")
            else:
                seeds = [int(seed) + k for k in range(self.num_envs)]
            self.action_space.seed(seeds[0])
            self.single_action_space.seed(seeds[0])
        self._core.reset(seeds)
        self._reset_done = True
        return self._obs, self._infos

    def step(self, actions):
        """One step of every copy (``actions``: integers of shape (K, N))."""
        if not self._reset_done:
            raise RuntimeError("step: call reset() first")
        self._core.step(actions)
        return self._obs, self._rewards, self._term, self._trunc, self._infos

    def close(self):
        pass

    def __repr__(self):
        return (f"fieldcov.VectorEnv({self.scenario.name!r}, num_envs={self.num_envs}, "
                f"threads={self.threads}, world={self.world!r})")
