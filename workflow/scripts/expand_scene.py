"""One scene file per parameter point and seed, from a template.

A template is a scene file (docs/scenes.md) with `${key}` placeholders
(Python's `string.Template`). The workflow fills in `name` and `seed`, the
ensemble's `fixed` values and one point of its `vary` grid. Every
placeholder must get a value and every value given must be used (a
misspelt parameter is an error naming it, not a silent default), and the
result must be valid TOML; the runner then checks the keys and ranges.

Command line: `expand_scene.py TEMPLATE OUT key=value ...`.
"""

import string
import sys
import tomllib
from pathlib import Path


class TemplateError(ValueError):
    """A template and its values do not fit; the message names the key."""


def toml_value(value):
    """The TOML spelling of a configuration value: numbers as numbers,
    booleans as `true`/`false`, strings quoted."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, float)):
        return repr(value)
    return str(value)


def expand(template_path, values):
    """The scene text of `template_path` with `values` (dict key -> value)
    filled in; `TemplateError` names a missing or unused key and a result
    that is not TOML."""
    text = Path(template_path).read_text()
    template = string.Template(text)
    if not template.is_valid():
        raise TemplateError(f"{template_path}: a `$` that is not a placeholder")
    wanted = set(template.get_identifiers())
    missing = sorted(wanted - set(values))
    unused = sorted(set(values) - wanted)
    if missing:
        raise TemplateError(f"{template_path}: no value for placeholder {', '.join(missing)}")
    if unused:
        raise TemplateError(f"{template_path}: no placeholder for parameter {', '.join(unused)}")
    scene = template.substitute({k: toml_value(v) for k, v in values.items()})
    try:
        tomllib.loads(scene)
    except tomllib.TOMLDecodeError as e:
        raise TemplateError(f"{template_path} with {values}: not TOML: {e}") from e
    return scene


def parse_value(text):
    """A command-line value: an integer, a number, or a string."""
    for kind in (int, float):
        try:
            return kind(text)
        except ValueError:
            pass
    return text


def main(argv):
    if len(argv) < 2 or any("=" not in a for a in argv[2:]):
        sys.exit("usage: expand_scene.py TEMPLATE OUT key=value ...")
    values = dict(a.split("=", 1) for a in argv[2:])
    try:
        scene = expand(argv[0], {k: parse_value(v) for k, v in values.items()})
    except TemplateError as e:
        sys.exit(str(e))
    Path(argv[1]).parent.mkdir(parents=True, exist_ok=True)
    Path(argv[1]).write_text(scene)


if __name__ == "__main__":
    main(sys.argv[1:])
