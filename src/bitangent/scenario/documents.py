"""Reading JSON and YAML documents strictly, for scenario files and study configurations.

A key given twice in one mapping is refused (JSON and YAML parsers would keep the last one
silently), a UTF-8 byte-order mark is skipped, and YAML reads the numbers a person writes
(`1e-2`, `1E5`, `-.5`) as numbers, where YAML 1.1 reads them as strings. YAML is read by a
subclass of PyYAML's SafeLoader: plain data only, nothing constructed, nothing evaluated.

>>> parse_yaml("dt: 1e-2\\nspeed: 1E5\\nstep: -.5\\nn: +3")
{'dt': 0.01, 'speed': 100000.0, 'step': -0.5, 'n': 3}
>>> parse_json('{"robot": 1, "robot": 2}')
Traceback (most recent call last):
...
bitangent.scenario.documents.RepeatedKeyError: the key 'robot' appears twice in one object
"""

from __future__ import annotations

import functools
import json
import re

__all__ = ["DocumentError", "RepeatedKeyError", "parse_json", "parse_yaml"]

BOM = "\ufeff"

# What YAML 1.1 leaves as strings but a person means as a float: an exponent without a dot
# or without a sign (1e-2, 1E5, 2.5e3), and a signed leading dot (-.5).
_PLAIN_FLOAT = re.compile(r"""^[-+]?(?:
      [0-9][0-9_]*(?:\.[0-9_]*)?[eE][-+]?[0-9]+
    | \.[0-9_]+(?:[eE][-+]?[0-9]+)?
    )$""", re.X)


class DocumentError(ValueError):
    """A document that does not parse as `form` (JSON, YAML); the message is one line."""

    def __init__(self, form: str, problem: str):
        self.form, self.problem = form, problem
        super().__init__(f"not valid {form}: {problem}")


class RepeatedKeyError(DocumentError):
    """A mapping gives one key twice: well-formed, but ambiguous."""

    def __str__(self) -> str:
        return self.problem


def parse_json(text: str):
    """JSON, refusing repeated keys. NaN and Infinity parse (the values name them)."""
    try:
        return json.loads(text.removeprefix(BOM), object_pairs_hook=_unique_keys)
    except json.JSONDecodeError as e:
        raise DocumentError("JSON", str(e)) from None


def _unique_keys(pairs):
    out = {}
    for key, value in pairs:
        if key in out:
            raise RepeatedKeyError("JSON", f"the key {key!r} appears twice in one object")
        out[key] = value
    return out


def parse_yaml(text: str):
    """YAML (and so most JSON) with the strict safe loader."""
    import yaml  # imported lazily: a JSON file never needs it

    try:
        return yaml.load(text.removeprefix(BOM), Loader=_strict_loader())
    except yaml.MarkedYAMLError as e:
        mark = e.problem_mark
        where = f" (line {mark.line + 1}, column {mark.column + 1})" if mark else ""
        raise DocumentError("YAML", f"{e.problem}{where}") from None
    except yaml.YAMLError as e:
        raise DocumentError("YAML", " ".join(str(e).split())) from None


@functools.cache
def _strict_loader():
    import yaml

    class StrictSafeLoader(yaml.SafeLoader):
        """SafeLoader that refuses a repeated key and reads 1e-2 as a number."""

        def construct_mapping(self, node, deep=False):
            seen = set()
            for key_node, _ in node.value:
                if key_node.tag == "tag:yaml.org,2002:merge":
                    continue  # <<: *anchor, merged by SafeLoader; its keys may be overridden
                key = self.construct_object(key_node, deep=deep)
                try:
                    repeated = key in seen
                except TypeError:  # unhashable: SafeLoader names it itself
                    continue
                if repeated:
                    mark = key_node.start_mark
                    raise RepeatedKeyError("YAML", f"the key {key!r} appears twice in one "
                                           f"mapping (line {mark.line + 1}, column "
                                           f"{mark.column + 1})")
                seen.add(key)
            return super().construct_mapping(node, deep=deep)

    StrictSafeLoader.add_implicit_resolver("tag:yaml.org,2002:float", _PLAIN_FLOAT,
                                           list("-+0123456789."))
    return StrictSafeLoader
