"""Scene assignments on the host side: the `scene.set` text the FMU reads
(`key.path=VALUE; ...`, VALUE a TOML value, `bullet[2]` 0-based), and the
same assignments applied to a scene's TOML as a dict (for the figures a run
derives from its scene, such as the distance bound)."""

import math
import re
import tomllib
import zipfile

STEP = re.compile(r"^([A-Za-z0-9_]+)(?:\[(\d+)\])?$")


def toml_value(v):
    """A Python value as TOML text."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        return repr(v) if math.isfinite(v) else ("inf" if v > 0 else "-inf")
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(toml_value(x) for x in v) + "]"
    raise TypeError(f"no TOML value for {v!r}")


def set_text(assignments):
    """The `scene.set` string of {key path: value}, in order."""
    items = [f"{k}={toml_value(v)}" for k, v in assignments.items()]
    for item in items:
        if ";" in item or "\n" in item:
            raise ValueError(f"scene.set separates items by ; and new lines: {item!r} cannot be one")
    return "; ".join(items)


def apply(doc, path, value):
    """Set `path` (dotted, `name[i]` indexing an array of tables) in `doc`."""
    steps = [parse_step(p, path) for p in path.split(".")]
    table = doc
    for key, index in steps[:-1]:
        table = table.setdefault(key, {})
        if index is not None:
            table = table[index]
        if not isinstance(table, dict):
            raise ValueError(f"{path}: {key} is not a table")
    key, index = steps[-1]
    if index is None:
        table[key] = value
    else:
        table[key][index] = value


def parse_step(part, path):
    m = STEP.match(part)
    if not m:
        raise ValueError(f"{path}: expected a dotted key path such as net.mesh_m or bullet[0].speed_m_s")
    return m.group(1), None if m.group(2) is None else int(m.group(2))


def scene_doc(base_text, assignments):
    """The scene's TOML as a dict with the assignments applied."""
    doc = tomllib.loads(base_text)
    for k, v in assignments.items():
        apply(doc, k, v)
    return doc


def base_text(fmu_path, base_scene):
    """A preset's TOML from the FMU's resources, or a scene file's."""
    if base_scene.endswith(".toml"):
        with open(base_scene) as f:
            return f.read()
    with zipfile.ZipFile(fmu_path) as z:
        return z.read(f"resources/scenes/{base_scene}.toml").decode()
