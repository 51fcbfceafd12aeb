"""Type stubs of mpc_py's native module (mpc-core through pyo3)."""

from os import PathLike
from typing import Any, Dict, List, Optional, Sequence, Union

import numpy as np
import numpy.typing as npt

MUJOCO_VERSION: str
"""The MuJoCo release this package was built against (and refuses to run without)."""
TASKS: List[str]
"""Every name ``Task(name)`` takes: the built-in tasks, then the shipped task files."""
PLANNER_SETTINGS: List[str]
"""Every planner setting a keyword argument takes, named as the CLI's flags."""

_Path = Union[str, "PathLike[str]"]
_F64 = npt.NDArray[np.float64]

class Task:
    """A task and the model it is played on (the CLI's ``--task``, ``--task-file``, ``--model``)."""

    def __init__(self, name: str = "cartpole", *, file: Optional[_Path] = None, model: Optional[_Path] = None) -> None: ...
    @property
    def name(self) -> str: ...
    @property
    def model_source(self) -> str:
        """``built-in cartpole.xml``, or the model file's path."""
    @property
    def mjcf(self) -> Optional[str]:
        """The model's MJCF where it is built in (for ``mujoco.MjModel.from_xml_string``)."""
    @property
    def nq(self) -> int: ...
    @property
    def nv(self) -> int: ...
    @property
    def na(self) -> int: ...
    @property
    def nu(self) -> int: ...
    @property
    def timestep(self) -> float: ...
    @property
    def frame_skip(self) -> int:
        """Physics steps per control step."""
    @property
    def default_steps(self) -> int:
        """The task's own episode length, control steps."""

class Planner:
    """The receding-horizon planner of a control loop: ``plan(qpos, qvel)`` returns the action to apply now.

    Settings (keyword arguments, as the CLI's flags): method ("cem", "mppi", "ps"), preset
    ("chapter", "spline", "icem"), horizon, samples, iters, init_std, std_scale ("uniform",
    "ctrl-range": init_std as a share of each actuator's half range), elite_frac, temperature,
    noise ("white", "colored"), beta, keep_elites, nominal, knots, interp ("zero", "linear"),
    gradient_iters, derivatives ("task-step", "mujoco": how the gradient step differentiates),
    derivative_skip (the gradient step linearises every (n+1)-th step and the last),
    compensate_latency (no effect in these lock-step episodes), line_search_batch (the
    gradient step's line search tries that many step lengths at once), wide_std (every fifth
    sample drawn at this std instead, MJPC's second width). Unset ones are the task's defaults. A bad name is a TypeError, a bad value a
    ValueError.
    """

    def __init__(
        self,
        task: Task,
        *,
        seed: int = 0,
        threads: Optional[int] = None,
        method: str = ...,
        preset: Optional[str] = ...,
        horizon: int = ...,
        samples: int = ...,
        iters: int = ...,
        init_std: float = ...,
        std_scale: str = ...,
        elite_frac: float = ...,
        temperature: float = ...,
        noise: str = ...,
        beta: float = ...,
        keep_elites: float = ...,
        nominal: bool = ...,
        knots: int = ...,
        interp: str = ...,
        gradient_iters: int = ...,
        derivatives: str = ...,
        derivative_skip: int = ...,
        compensate_latency: bool = ...,
        line_search_batch: int = ...,
        wide_std: float = ...,
    ) -> None: ...
    def plan(
        self,
        qpos: _F64,
        qvel: _F64,
        *,
        time: float = 0.0,
        act: Optional[_F64] = None,
        qacc_warmstart: Optional[_F64] = None,
    ) -> _F64:
        """Plans from the measured state (the GIL released) and returns the action, shape (nu,)."""
    def last_plan(self) -> Optional[Dict[str, Any]]:
        """The last plan: ``mean`` (H, nu), ``first_samples`` (N, H, nu), ``elites`` (K, H, nu), ``diverged``."""
    def mean(self) -> _F64:
        """The warm start of the next call, (H, nu)."""
    def reset(self) -> None:
        """Forget the plan and restart the noise from the seed."""
    @property
    def mj_steps(self) -> int: ...
    @property
    def settings(self) -> Dict[str, Any]:
        """The resolved settings under the CLI's JSON names, with ``seed`` and ``threads``."""

class World:
    """The task's own world, stepped as ``episode()`` steps it."""

    def __init__(self, task: Task) -> None: ...
    def reset(self) -> None: ...
    def step(self, action: _F64) -> float:
        """One control step; returns its cost."""
    def state(self) -> Dict[str, Any]:
        """``qpos``, ``qvel``, ``act``, ``qacc_warmstart`` (numpy) and ``time``: ``plan(**state)`` takes it."""
    def progress(self) -> float: ...

def episode(
    task: Union[Task, str] = "cartpole",
    *,
    seed: int = 0,
    steps: Optional[int] = None,
    threads: Optional[int] = None,
    trajectory: bool = False,
    **settings: Any,
) -> Dict[str, Any]:
    """One episode and its no-plan baseline: the dict of ``mpc --json``, key for key."""

def sweep(
    task: Union[Task, str] = "cartpole",
    *,
    seeds: Sequence[int] = (0, 1, 2),
    methods: Sequence[str] = ("cem", "mppi"),
    steps: Optional[int] = None,
    threads: Optional[int] = None,
    **settings: Any,
) -> List[Dict[str, Any]]:
    """A grid of methods x seeds: the dicts of ``mpc sweep --json``, line for line."""
