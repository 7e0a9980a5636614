"""The study's configuration: the grid, the planners and policies, the ablations, the scenes.

>>> ExperimentConfig(policies=("delay", "teleport"))
Traceback (most recent call last):
...
bitangent.errors.ConfigError: unknown policy(ies) ['teleport']; known: delay, wait, paper, paper_fixed
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field, fields

import yaml

from ..errors import ConfigError
from ..motion import POLICIES
from .scenes import SceneConfig

__all__ = ["ExperimentConfig", "ABLATIONS", "TREE_PLANNERS"]

# Ablations of §7.3: name -> planner options (static) or the paper policy's dyn_check.
ABLATIONS = {
    "tangent_rule=paper_perpendicular": {"tangent_rule": "paper_perpendicular"},
    "order=paper_center": {"order": "paper_center"},
    "blocked=drop": {"blocked": "drop"},
    "blocked=wrap_cluster": {"blocked": "wrap_cluster"},
    "shortcut=false": {"shortcut": False},
    "inflate=false": {"inflate": False},
    "dyn_check=paper_fixed": None,  # the 'paper' policy with fixes D2-D5, default paths
}
TREE_PLANNERS = ("pst", "vct")  # the planners the static ablations apply to


@dataclass(frozen=True)
class ExperimentConfig:
    n_static: tuple = (2, 4)
    n_dynamic: tuple = (2, 4, 6)
    seeds: int = 200
    base_seed: int = 20210001
    planners: tuple = ("pst", "vct", "visibility")
    policies: tuple = ("delay", "wait", "paper")
    ablations: tuple = ()
    bootstrap: int = 10_000
    d_max: int = 2000
    people_margin: float = 0.0  # clearance demanded from people beyond touching
    figures: bool = True
    scene: dict = field(default_factory=dict)  # SceneConfig overrides

    def __post_init__(self):
        for name in ("n_static", "n_dynamic", "planners", "policies", "ablations"):
            object.__setattr__(self, name, tuple(getattr(self, name)))
        unknown = set(self.ablations) - set(ABLATIONS)
        if unknown:
            raise ConfigError(f"unknown ablation(s) {sorted(unknown)}; known: {list(ABLATIONS)}")
        bad = set(self.policies) - set(POLICIES)
        if bad:
            raise ConfigError(f"unknown policy(ies) {sorted(bad)}; known: {', '.join(POLICIES)}")
        sc = self.scene_config
        if max(self.n_static) > sc.max_static or max(self.n_dynamic) > sc.max_people:
            raise ConfigError(f"grid needs up to {max(self.n_static)} obstacles and "
                             f"{max(self.n_dynamic)} people; scene.max_static={sc.max_static}, "
                             f"scene.max_people={sc.max_people}")

    @property
    def scene_config(self) -> SceneConfig:
        known = {f.name for f in fields(SceneConfig)}
        unknown = set(self.scene) - known
        if unknown:
            raise ConfigError(f"experiment config: unknown scene key(s) {sorted(unknown)}; "
                              f"known: {sorted(known)}")
        return SceneConfig(**{k: tuple(v) if isinstance(v, list) else v
                                     for k, v in self.scene.items()})

    @classmethod
    def from_dict(cls, data: dict) -> ExperimentConfig:
        """Flat fields, or the spec §9 layout with an `experiment:` section."""
        data = {**data, **data.get("experiment", {})}
        data.pop("experiment", None)
        data.pop("scene_resolved", None)  # written by to_dict for the record; scene rules
        known = {f.name for f in fields(cls)}
        unknown = set(data) - known
        if unknown:
            raise ConfigError(f"experiment config: unknown key(s) {sorted(unknown)}; "
                             f"known: {sorted(known)}")
        return cls(**data)

    @classmethod
    def from_file(cls, path) -> ExperimentConfig:
        try:
            with open(path, encoding="utf-8") as f:
                data = yaml.safe_load(f) or {}
        except OSError as e:
            raise ConfigError(f"{path}: cannot read the file ({e.strerror or e})") from None
        except yaml.YAMLError as e:
            raise ConfigError(f"{path}: not valid YAML or JSON: {e}") from None
        if not isinstance(data, dict):
            raise ConfigError(f"{path}: expected a mapping at the top level")
        try:
            return cls.from_dict(data)
        except TypeError as e:
            raise ConfigError(f"{path}: {e}") from None

    def to_dict(self) -> dict:
        out = {k: list(v) if isinstance(v, tuple) else v for k, v in asdict(self).items()}
        out["scene_resolved"] = {k: list(v) if isinstance(v, tuple) else v
                                 for k, v in asdict(self.scene_config).items()}
        return out
