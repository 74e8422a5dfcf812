"""``fieldcov.parallel_env``: a coverage world as a PettingZoo Parallel API environment.

The simulation is the C++ world (``env::GridWorld`` or ``env::PhysicsCoverageWorld``): one
``step`` is exactly one C++ joint step, with the robots moving in robot order. This wrapper only
turns its arrays into the per-agent dicts of the Parallel API.
"""

import os
import warnings

import numpy as np

from . import _fieldcov
from .spaces import Box, Discrete

#: Cell type codes of observations and of ``state()`` (discretizer/observation.h).
CELL_TYPES = ("uncovered", "covered", "obstacle", "robot", "out_of_bounds", "unknown")
#: Action indices (env/actions.h): the first four are the paper's moves.
ACTIONS = ("left", "up", "right", "down", "up_left", "up_right", "down_left", "down_right")


def _toml_value(value):
    """A Python value as the TOML text of a --set override."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    if isinstance(value, (float, np.floating)):
        return repr(float(value))
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_toml_value(v) for v in value) + "]"
    return str(value)


def _override_pairs(overrides):
    if overrides is None:
        return []
    if isinstance(overrides, dict):
        items = overrides.items()
    else:
        items = overrides
    pairs = []
    for item in items:
        if isinstance(item, str):
            key, sep, value = item.partition("=")
            if not sep:
                raise _fieldcov.InputError(f"--set: {item}: expected KEY=VALUE")
            pairs.append((key.strip(), value.strip()))
        else:
            key, value = item
            pairs.append((str(key), _toml_value(value)))
    return pairs


def load_scenario(path, overrides=None, robots=None, delta=None):
    """Loads a scenario file (TOML or MovingAI .map) with `overrides` ({"learner.alpha": 0.1} or
    ["learner.alpha=0.1"], as ``--set``) and `robots` / `delta` (as ``--robots`` / ``--delta``).
    Bad input raises ``fieldcov.InputError`` (a ``ValueError``) with the CLI's
    ``file:line:column: key: ...`` message."""
    if isinstance(path, _fieldcov.Scenario):
        if overrides is None and robots is None and delta is None:
            return path
        base = list(path.overrides)
        return _fieldcov.Scenario(path.path, base + _override_pairs(overrides),
                                  int(robots or 0), int(delta or 0))
    return _fieldcov.Scenario(os.fspath(path), _override_pairs(overrides), int(robots or 0),
                              int(delta or 0))


def _core_class(world):
    return _fieldcov.PhysicsEnv if _fieldcov.parse_world(world) else _fieldcov.GridEnv


class ParallelEnv:
    """The PettingZoo Parallel API on a fieldcov world (see ``parallel_env``)."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 10, "name": "fieldcov_v0",
                "is_parallelizable": True}

    def __init__(self, scenario, world="grid", robots=None, delta=None, overrides=None,
                 max_steps=None, render_mode=None, render_size=(640, 640)):
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode: expected None or 'rgb_array', got {render_mode!r}")
        self.scenario = load_scenario(scenario, overrides, robots, delta)
        self.world = world
        self._core = _core_class(world)(self.scenario)
        self.render_mode = render_mode
        self.render_size = (int(render_size[0]), int(render_size[1]))
        if max_steps is None:
            max_steps = self._core.max_steps_default
        if int(max_steps) < 1:
            raise ValueError("max_steps must be at least 1")
        self.max_steps = int(max_steps)
        n = self._core.robots
        self.possible_agents = [f"robot_{i}" for i in range(n)]
        self._index = {a: i for i, a in enumerate(self.possible_agents)}
        side = self._core.side
        self._observation_spaces = {
            a: Box(0, len(CELL_TYPES) - 1, (side, side), np.uint8) for a in self.possible_agents}
        self._action_spaces = {a: Discrete(self._core.actions) for a in self.possible_agents}
        self.agents = []
        self._physics = self._core.physics

    # --- sizes ---
    @property
    def num_agents(self):
        return len(self.agents)

    @property
    def max_num_agents(self):
        return len(self.possible_agents)

    @property
    def unwrapped(self):
        return self

    @property
    def core(self):
        """The C++ env (fieldcov._fieldcov.GridEnv / PhysicsEnv) this wrapper steps."""
        return self._core

    def observation_space(self, agent):
        return self._observation_spaces[agent]

    def action_space(self, agent):
        return self._action_spaces[agent]

    # --- the episode ---
    def reset(self, seed=None, options=None):
        """Starts an episode: ``(observations, infos)``. `seed` seeds the spaces (agent i's
        action space with seed + i) and, on a scenario whose layout or robot placement is drawn
        from a seed ([field.random] or robots.placement = "random"), draws that layout (as
        ``fieldcov eval --layout-seed``); ``options={"layout_seed": s}`` names the layout alone."""
        layout_seed = None
        if seed is not None:
            for i, a in enumerate(self.possible_agents):
                self._action_spaces[a].seed(seed + i)
                self._observation_spaces[a].seed(seed + len(self.possible_agents) + i)
            layout_seed = int(seed)
        if options and "layout_seed" in options:
            layout_seed = int(options["layout_seed"])
        self._core.reset(layout_seed)
        self.agents = list(self.possible_agents)
        obs, _, infos, _ = self._transition(None)
        return obs, infos

    def step(self, actions):
        """One joint step: ``(observations, rewards, terminations, truncations, infos)``. Every
        live agent needs an action. The team terminates together when every target cell is
        covered, and is truncated after `max_steps` joint steps; then ``agents`` is empty."""
        if not self.agents:
            raise RuntimeError("step: the episode has ended (or not begun): call reset()")
        try:
            joint = [actions[a] for a in self.agents]
        except KeyError as e:
            raise ValueError(f"step: no action for {e.args[0]} (every live agent needs one)") \
                from None
        obs, rewards, infos, done = self._transition(joint)
        truncated = (not done) and self._core.steps >= self.max_steps
        agents = self.agents
        terminations = dict.fromkeys(agents, done)
        truncations = dict.fromkeys(agents, truncated)
        if done or truncated:
            self.agents = []
        return obs, rewards, terminations, truncations, infos

    def _transition(self, joint):
        o, r, m, cells, covered, steps, done = self._core.transition(joint)
        agents = self.possible_agents
        obs = dict(zip(agents, o))
        rewards = dict(zip(agents, r.tolist()))
        target = self._core.target_cells
        infos = {a: {"cell": cells[i], "covered": covered, "target_cells": target,
                     "steps": steps, "action_mask": m[i]} for i, a in enumerate(agents)}
        if self._physics:
            last = self._core.last_step()
            totals = self._core.metrics()
            outcomes = last["outcomes"] if joint is not None else [None] * len(agents)
            for i, a in enumerate(agents):
                info = infos[a]
                info["outcome"] = outcomes[i]
                info["collisions"] = totals["collisions"]
                info["energy_j"] = totals["energy_j"]
                info["sim_time_s"] = totals["sim_time_s"]
                info["step_collisions"] = (last["robot_robot_contacts"]
                                           + last["robot_static_contacts"]) if joint else 0
        return obs, rewards, infos, done

    # --- the rest of the API ---
    def state(self):
        """The whole field as cell type codes (rows x cols, uint8; ``CELL_TYPES``)."""
        return self._core.coverage_map()

    def state_space(self):
        return Box(0, len(CELL_TYPES) - 1, (self._core.rows, self._core.cols), np.uint8)

    def render(self):
        """``render_mode="rgb_array"``: the field, coverage and robots as an H x W x 3 uint8
        array (``render_size``). Without a render mode: a warning and None."""
        if self.render_mode is None:
            warnings.warn("render: no render_mode was given (use render_mode='rgb_array')")
            return None
        w, h = self.render_size
        return self._core.render(w, h)

    def close(self):
        pass

    def __repr__(self):
        return (f"fieldcov.parallel_env({self.scenario.name!r}, world={self.world!r}, "
                f"robots={len(self.possible_agents)}, delta={self._core.delta})")


def parallel_env(scenario, world="grid", robots=None, delta=None, overrides=None, max_steps=None,
                 render_mode=None, render_size=(640, 640)):
    """A fieldcov scenario (a path or a ``fieldcov.Scenario``) as a PettingZoo-style parallel
    environment. `robots` / `delta` / `overrides` act as ``--robots`` / ``--delta`` / ``--set``;
    `max_steps` truncates an episode (default: the CLI's evaluation cap, learner.max_steps in the
    grid world, at most 20 joint steps per target cell in the physics world)."""
    return ParallelEnv(scenario, world=world, robots=robots, delta=delta, overrides=overrides,
                       max_steps=max_steps, render_mode=render_mode, render_size=render_size)
