"""Type stubs of the jist package (the docstrings are in jist/__init__.py)."""
import os
from dataclasses import dataclass
from typing import Any, Callable, Optional, Sequence

import mujoco
import numpy as np

__version__: str
MUJOCO_VERSION: str
Progress = Callable[[dict], Any]

def compose_xml(robot: str, gripper: str, scene: Optional[str] = ..., seed: int = ...,
                arm: Optional[str] = ..., task: str = ...,
                flange: Optional[str] = ...) -> str: ...
def compose(robot: str, gripper: str, scene: Optional[str] = ..., seed: int = ...,
            arm: Optional[str] = ..., task: str = ...,
            flange: Optional[str] = ...) -> mujoco.MjModel: ...
def render(robot: str, gripper: str, scene: Optional[str] = ..., seed: int = ...,
           camera: str = ..., width: int = ..., height: int = ..., depth: bool = ...,
           segmentation: bool = ..., arm: Optional[str] = ..., task: str = ...,
           flange: Optional[str] = ...) -> dict[str, np.ndarray]: ...
def tcp_pose(robot: str, gripper: str, q: Sequence[float], scene: Optional[str] = ...,
             seed: int = ..., arm: Optional[str] = ..., task: str = ...,
             flange: Optional[str] = ...) -> np.ndarray: ...

@dataclass
class PlanResult:
    status: str
    path: np.ndarray
    joint_names: list[str]
    cost: float
    time_to_first: Optional[float]
    history: np.ndarray
    goals: np.ndarray
    goal_index: int
    counters: dict
    validation: dict
    notes: list[str]
    document: dict
    scene_xml: str
    @property
    def solved(self) -> bool: ...
    def save(self, path: str | os.PathLike) -> None: ...
    def trajectory(self, rate: float = ...) -> dict: ...
    def save_trajectory(self, path: str | os.PathLike, rate: float = ...) -> None: ...

@dataclass
class RunResult:
    success: bool
    reason: str
    plan: PlanResult
    figures: dict
    key_frames: list[str]
    video: Optional[str]
    replay: Optional[str]
    image_sheet: Optional[str]
    @property
    def execution(self) -> dict: ...
    @property
    def image_check(self) -> Optional[dict]: ...

def load_plan(path: str | os.PathLike) -> PlanResult: ...
def plan(robot: str, gripper: str, scene: str, task: str = ..., seed: int = ...,
         planner: str = ..., time: Optional[float] = ..., iterations: Optional[int] = ...,
         settings: Optional[dict] = ..., first_solution: bool = ..., arm: Optional[str] = ...,
         objects: Optional[int] = ..., clearance: Optional[float] = ...,
         paper_goal_test: bool = ..., cache_dir: Optional[str] = ...,
         progress: Optional[Progress] = ..., flange: Optional[str] = ...) -> PlanResult: ...
def run(robot: str, gripper: str, scene: str, task: str = ..., seed: int = ...,
        planner: str = ..., time: Optional[float] = ..., iterations: Optional[int] = ...,
        settings: Optional[dict] = ..., first_solution: bool = ..., arm: Optional[str] = ...,
        objects: Optional[int] = ..., clearance: Optional[float] = ...,
        video: Optional[str] = ..., frames_dir: Optional[str] = ..., size: Sequence[int] = ...,
        cache_dir: Optional[str] = ..., progress: Optional[Progress] = ...,
        flange: Optional[str] = ..., replay: Optional[str | os.PathLike] = ...,
        image_check: bool = ...,
        image_sheet: Optional[str | os.PathLike] = ...) -> RunResult: ...
def execute(plan: PlanResult | str | os.PathLike, objects: Optional[int] = ...,
            clearance: Optional[float] = ..., video: Optional[str] = ...,
            frames_dir: Optional[str] = ..., size: Sequence[int] = ...,
            progress: Optional[Progress] = ...,
            replay: Optional[str | os.PathLike] = ..., image_check: bool = ...,
            image_sheet: Optional[str | os.PathLike] = ...) -> RunResult: ...
def bench(suite: str, planners: Sequence[str] = ..., trials: int = ...,
          time: Optional[float] = ..., out: Optional[str] = ...,
          args: Sequence[str] = ...) -> list[dict]: ...
