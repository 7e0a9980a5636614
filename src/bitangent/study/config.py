"""The study's configuration: the grid, the planners and policies, the ablations, the scenes.

>>> ExperimentConfig(policies=("delay", "teleport"))
Traceback (most recent call last):
...
bitangent.errors.ConfigError: unknown policy(ies) ['teleport']; known: delay, wait, paper, paper_fixed, paper_straight, replan
"""

from __future__ import annotations

import itertools
from dataclasses import asdict, dataclass, field, fields

from ..errors import BitangentError, ConfigError
from ..planners import PLANNERS, get_planner
from ..run import ONLINE_PLANNER, PAPER_LITERAL_POLICY, POLICIES, REPLAN, literal_options
from ..scenario.documents import DocumentError, parse_yaml
from .scenes import SceneConfig, config_size, count

__all__ = ["ExperimentConfig", "ABLATIONS", "TREE_PLANNERS", "DESIGNS"]


# Ablations of §7.3: name -> planner options (static) or the paper policy's dyn_check.
ABLATIONS = {
    "tangent_rule=paper_perpendicular": {"tangent_rule": "paper_perpendicular"},
    "order=paper_center": {"order": "paper_center"},
    "blocked=drop": {"blocked": "drop"},
    "blocked=wrap_cluster": {"blocked": "wrap_cluster"},
    "shortcut=false": {"shortcut": False},
    "inflate=false": {"inflate": False},
    "model=hull": {"model": "hull"},  # PST and the exact planner on the spec's mitre hull
    "dyn_check=paper_fixed": None,  # the 'paper' policy with fixes D2-D5, default paths
}
TREE_PLANNERS = ("pst", "vct")  # the planners the static ablations apply to
DESIGNS = ("nested", "independent")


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
    # the replan policy's acceleration limit (scene units/s², robot.max_accel); None: none.
    # The offline policies change speed at once and refuse a limit
    replan_max_accel: float | None = None
    figures: bool = True
    scene: dict = field(default_factory=dict)  # SceneConfig overrides
    # {planner: {option: value}} for every plan of the study; the exact planner's `model`
    # follows PST's unless given, so a gap to the optimum is on PST's own obstacle model
    planner_options: dict = field(default_factory=dict)
    paper_literal: bool = False  # the paper as printed (run.literal), under planner_options
    # nested: one scene per seed, its cells nested in it (paired across cells); independent:
    # a fresh scene per (seed, cell), as one scene per configuration in the paper
    design: str = "nested"
    # the sweep: {scene key: [values]}; each combination is a grid point with `seeds` seeds
    # of its own, seed i of every point drawing from the same random streams
    grid: dict = field(default_factory=dict)

    def __post_init__(self):
        for name in ("n_static", "n_dynamic", "planners", "policies", "ablations"):
            object.__setattr__(self, name, _items(getattr(self, name), name))
        for name in ("n_static", "n_dynamic"):
            if not getattr(self, name):
                raise ConfigError(f"{name}: expected at least one count, got []")
            for i, n in enumerate(getattr(self, name)):
                count(n, f"{name}[{i}]", 0)
        for name, low in (("seeds", 1), ("base_seed", 0), ("bootstrap", 1), ("d_max", 0)):
            count(getattr(self, name), name, low)
        config_size(self.people_margin, "people_margin", allow_zero=True)
        if REPLAN in self.policies and ONLINE_PLANNER not in self.planners:
            raise ConfigError(f"policy 'replan' plans its own paths with the exact planner "
                              f"({ONLINE_PLANNER!r}), which planners {list(self.planners)} "
                              f"lack: add it")
        if self.replan_max_accel is not None:
            config_size(self.replan_max_accel, "replan_max_accel", allow_zero=False)
            if REPLAN not in self.policies:
                raise ConfigError(f"replan_max_accel is {self.replan_max_accel!r}, but "
                                  f"policies {list(self.policies)} have no 'replan': only "
                                  f"the online policy honours an acceleration limit")
        if not isinstance(self.figures, bool):
            raise ConfigError(f"figures: expected true or false, got {self.figures!r}")
        if not isinstance(self.scene, dict):
            raise ConfigError(f"scene: expected a mapping of scene keys, got {self.scene!r}")
        unknown_planners = set(self.planners) - set(PLANNERS)
        if unknown_planners:
            raise ConfigError(f"unknown planner(s) {sorted(unknown_planners)}; known: "
                              f"{', '.join(PLANNERS)}")
        unknown = set(self.ablations) - set(ABLATIONS)
        if unknown:
            raise ConfigError(f"unknown ablation(s) {sorted(unknown)}; known: {list(ABLATIONS)}")
        bad = set(self.policies) - set(POLICIES)
        if bad:
            raise ConfigError(f"unknown policy(ies) {sorted(bad)}; known: {', '.join(POLICIES)}")
        if not isinstance(self.paper_literal, bool):
            raise ConfigError(f"paper_literal: expected true or false, got {self.paper_literal!r}")
        if self.design not in DESIGNS:
            raise ConfigError(f"design: expected one of {', '.join(DESIGNS)}, got {self.design!r}")
        self._check_planner_options()
        if self.paper_literal and PAPER_LITERAL_POLICY not in self.policies:
            object.__setattr__(self, "policies", self.policies + (PAPER_LITERAL_POLICY,))
        for sc in map(self._scene_config, self.grid_points):
            if max(self.n_static) > sc.max_static or max(self.n_dynamic) > sc.max_people:
                raise ConfigError(f"grid needs up to {max(self.n_static)} obstacles and "
                                  f"{max(self.n_dynamic)} people; scene.max_static="
                                  f"{sc.max_static}, scene.max_people={sc.max_people}")

    def _check_planner_options(self) -> None:
        if not isinstance(self.planner_options, dict):
            raise ConfigError(f"planner_options: expected a mapping of planner names, got "
                              f"{self.planner_options!r}")
        for name, options in self.planner_options.items():
            if name not in PLANNERS:
                raise ConfigError(f"planner_options: unknown planner {name!r}; known: "
                                  f"{', '.join(PLANNERS)}")
            if not isinstance(options, dict):
                raise ConfigError(f"planner_options.{name}: expected a mapping of options, "
                                  f"got {options!r}")
            try:
                get_planner(name, **options)
            except BitangentError as e:
                raise ConfigError(f"planner_options.{name}: {e}") from None

    def options_for(self, planner: str, changes: dict | None = None) -> dict:
        """The options `planner` plans with: the literal preset (if asked), the config's,
        then `changes` (an ablation), each kept only if the planner takes it. The exact
        planner takes PST's `model` unless its own is given."""
        specs = PLANNERS[planner].specs()
        given = dict(self.planner_options.get(planner, {}))
        if planner == "visibility" and "model" not in given:
            given["model"] = self.options_for("pst").get("model", "hull_cut")
        merged = {**(literal_options(planner) if self.paper_literal else {}), **given,
                  **(changes or {})}
        return {k: v for k, v in merged.items() if k in specs}

    def point_robot(self, variant: str) -> bool:
        """Do the tree planners plan for a point in this variant (their paths may graze)?"""
        return not self.options_for("pst", ABLATIONS.get(variant)).get("inflate", True)

    @property
    def scene_config(self) -> SceneConfig:
        """The scene of every seed (without a grid), or of the grid's first point."""
        return self._scene_config(self.grid_points[0])

    @property
    def grid_points(self) -> list[dict]:
        """Every combination of the grid's values, the last key varying fastest ([{}]
        without a grid); checked: each key is a scene key with a non-empty list of values."""
        if not isinstance(self.grid, dict):
            raise ConfigError(f"grid: expected a mapping of scene keys to lists, got {self.grid!r}")
        for key, values in self.grid.items():
            if key not in _SCENE_KEYS:
                raise ConfigError(f"grid: unknown scene key {key!r}; known: {sorted(_SCENE_KEYS)}")
            if not isinstance(values, (list, tuple)) or not values:
                raise ConfigError(f"grid.{key}: expected a non-empty list of values, got "
                                  f"{values!r}")
        return [dict(zip(self.grid, combo)) for combo in itertools.product(*self.grid.values())]

    @property
    def scene_indices(self) -> int:
        """Seed indices of the whole run: `seeds` per grid point."""
        return self.seeds * len(self.grid_points)

    def scene_config_at(self, index: int) -> tuple[SceneConfig, int]:
        """(the scene config, the seed within its grid point) of seed index `index`."""
        point, seed = divmod(index, self.seeds)
        return self._scene_config(self.grid_points[point]), seed

    def _scene_config(self, point: dict) -> SceneConfig:
        unknown = set(self.scene) - _SCENE_KEYS
        if unknown:
            raise ConfigError(f"experiment config: unknown scene key(s) {sorted(unknown)}; "
                              f"known: {sorted(_SCENE_KEYS)}")
        values = {**self.scene, **point}
        try:
            return SceneConfig(**{k: tuple(v) if isinstance(v, list) else v
                                  for k, v in values.items()})
        except ConfigError as e:
            raise ConfigError(f"{e} (grid point {point})" if point else str(e)) from None

    @classmethod
    def from_dict(cls, data: dict) -> ExperimentConfig:
        """Flat fields, or the spec §9 layout with an `experiment:` section."""
        section = data.get("experiment", {})
        if not isinstance(section, dict):
            raise ConfigError(f"experiment: expected a mapping, got {section!r}")
        data = {**data, **section}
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
        """A YAML or JSON file, read by the strict safe loader (a repeated key is refused)."""
        try:
            with open(path, encoding="utf-8") as f:
                data = parse_yaml(f.read())
        except OSError as e:
            raise ConfigError(f"{path}: cannot read the file ({e.strerror or e})") from None
        except UnicodeDecodeError:
            raise ConfigError(f"{path}: not a text file (UTF-8 expected)") from None
        except DocumentError as e:
            raise ConfigError(f"{path}: {e}") from None
        if data is None or data == {}:  # a slip, not a wish for the whole default study
            raise ConfigError(f"{path}: the config is empty; give the keys to set (seeds, "
                              f"n_static, ...), or leave out --config for the default study")
        if not isinstance(data, dict):
            raise ConfigError(f"{path}: expected a mapping at the top level")
        try:
            return cls.from_dict(data)
        except (ConfigError, TypeError) as e:  # named with the file it came from
            raise ConfigError(f"{path}: {e}") from None

    def to_dict(self) -> dict:
        out = {k: list(v) if isinstance(v, tuple) else v for k, v in asdict(self).items()}
        out["scene_resolved"] = {k: list(v) if isinstance(v, tuple) else v
                                 for k, v in asdict(self.scene_config).items()}
        return out


_SCENE_KEYS = frozenset(f.name for f in fields(SceneConfig))


def _items(value, key: str) -> tuple:
    """A list of the config (a list or tuple; a lone string or number is refused)."""
    if not isinstance(value, (list, tuple)):
        raise ConfigError(f"{key}: expected a list, got {value!r}")
    return tuple(value)
