"""fieldcov from Python: multi-robot coverage worlds (grid and physics), the PettingZoo-style
``parallel_env``, the batched ``VectorEnv``, scenarios, the C++ learner, Q-tables, the
baselines and the renderer. Everything runs in fieldcov's C++ libraries (the extension module
``fieldcov._fieldcov``); see docs/python.md."""

from . import _fieldcov
from ._fieldcov import InputError, QTable, RenderError, Scenario
from .parallel import ACTIONS, CELL_TYPES, ParallelEnv, load_scenario, parallel_env
from .policies import (BaselinePolicy, FrontierPolicy, PlannerPolicy, QTablePolicy,
                       RandomPolicy, policy)
from .spaces import Box, Discrete, MultiDiscrete
from .training import TrainResult, train
from .vector import VectorEnv
from .video import VideoRecorder, record_episode, render_field

__version__ = _fieldcov.__version__

__all__ = [
    "ACTIONS", "CELL_TYPES", "BaselinePolicy", "Box", "Discrete", "FrontierPolicy", "InputError",
    "MultiDiscrete", "ParallelEnv", "PlannerPolicy", "QTable", "QTablePolicy", "RandomPolicy",
    "RenderError", "Scenario", "TrainResult", "VectorEnv", "VideoRecorder", "load_scenario",
    "parallel_env", "policy", "record_episode", "render_field", "train",
]
