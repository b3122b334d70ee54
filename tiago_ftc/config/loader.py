"""Read YAML into the pydantic models; turn every problem into one readable ConfigError."""

from __future__ import annotations

import difflib
import typing
from pathlib import Path
from typing import Any, TypeVar

import yaml
from pydantic import BaseModel, ValidationError

from tiago_ftc.errors import ConfigError

__all__ = [
    "load_yaml",
    "load_config",
    "load_robot",
    "format_loc",
    "default_config_path",
    "CONFIG_ROOT",
    "DATA_ROOT",
    "resolve_resource",
]

M = TypeVar("M", bound=BaseModel)

#: Shipped configs live beside the package in a source checkout.
CONFIG_ROOT = Path(__file__).resolve().parents[2] / "configs"
#: Shipped data (fault and reference tables, actuator measurements) beside the configs.
DATA_ROOT = CONFIG_ROOT.parent / "data"

#: Kinds of file a config names that ship with the project: (folder, suffix). A bare name
#: (``actuator: mx64_true``, ``csv: leaning_person``) resolves to the shipped file, so that a
#: config copied anywhere still runs.
SHIPPED_RESOURCES = {
    "actuator": (CONFIG_ROOT / "actuator", ".yaml"),
    "fault table": (DATA_ROOT / "faults", ".csv"),
    "reference table": (DATA_ROOT / "references", ".csv"),
    "robot": (CONFIG_ROOT / "robot", ".yaml"),
    "synthesis": (CONFIG_ROOT / "synthesis", ".yaml"),
}


def resolve_resource(value: str, path: Path, kind: str) -> Path:
    """The file a config at ``path`` names in ``value``.

    An absolute path is itself; a relative one is relative to the config's folder; a bare
    name (no folder) with no such file beside the config is a file of that name with the kind's
    suffix beside it, else a shipped resource of ``kind`` (:data:`SHIPPED_RESOURCES`). The file need not exist: the
    caller says what is missing.
    """
    f = Path(value)
    if f.is_absolute():
        return f
    beside = Path(path).resolve().parent / f
    if len(f.parts) == 1 and kind in SHIPPED_RESOURCES and not beside.is_file():
        root, suffix = SHIPPED_RESOURCES[kind]
        name = f.name if f.suffix else f.name + suffix
        for candidate in (beside.with_name(name), root / name):
            if candidate.is_file():
                return candidate
    return beside


def _not_found(kind: str, f: Path) -> str:
    """``actuator file not found: … (shipped: mx64, mx64_true)``."""
    root, suffix = SHIPPED_RESOURCES.get(kind, (None, ""))
    names = sorted(p.stem for p in root.glob(f"*{suffix}")) if root and root.is_dir() else []
    shipped = f" (or a shipped {kind} by name: {', '.join(names)})" if names else ""
    return f"{kind} file not found: {f}{shipped}"


def default_config_path(kind: str, name: str) -> Path:
    """Path of a shipped config, e.g. ``default_config_path("robot", "tiago_head")``."""
    return CONFIG_ROOT / kind / f"{name}.yaml"


#: Tags of the config's tagged unions (a fixed or an automatic region): in an error's location,
#: not in the file.
_UNION_TAGS = {"fixed", "auto"}


def format_loc(loc: tuple[Any, ...]) -> str:
    """Render a pydantic error location as ``joints[1].link.mass``."""
    out = ""
    for part in loc:
        if part in _UNION_TAGS:
            continue  # which member of a tagged union: not a key the user wrote
        if isinstance(part, int):
            out += f"[{part}]"
        else:
            out += f".{part}" if out else str(part)
    return out or "(top level)"


#: PyYAML's safe loader, in C (libyaml) when PyYAML was built with it: the same documents, about
#: ten times faster (an experiment reads a hundred config files before it starts).
_SAFE_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


def load_yaml(path: str | Path) -> dict[str, Any]:
    """Parse a YAML mapping, raising :class:`ConfigError` for every failure mode."""
    path = Path(path)
    if not path.is_file():
        raise ConfigError("file not found (expected a YAML file)", file=str(path))
    try:
        data = yaml.load(path.read_text(encoding="utf-8"), Loader=_SAFE_LOADER)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f"line {mark.line + 1}, column {mark.column + 1}: " if mark else ""
        problem = getattr(exc, "problem", None) or str(exc)
        raise ConfigError(f"malformed YAML: {where}{problem}", file=str(path)) from None
    except UnicodeDecodeError:
        raise ConfigError("not a UTF-8 text file", file=str(path)) from None
    if data is None:
        data = {}
    if not isinstance(data, dict):
        raise ConfigError(
            f"expected a mapping at the top level, got {type(data).__name__}", file=str(path)
        )
    return data


def validate(data: dict[str, Any], model: type[M], file: str | None = None) -> M:
    """Validate a mapping against ``model``; errors become one message with key paths."""
    try:
        return model.model_validate(data)
    except ValidationError as exc:
        lines = []
        for err in exc.errors():
            msg = err["msg"].removeprefix("Value error, ")
            got = err.get("input")
            got_txt = "" if isinstance(got, dict | list) or got is None else f" (got {got!r})"
            if err["type"] == "extra_forbidden" and err["loc"]:
                msg += _did_you_mean(model, err["loc"])
                got_txt = ""
            lines.append((format_loc(err["loc"]), msg + got_txt))
        first_path, first_msg = lines[0]
        more = "".join(f"\n  {p}: {m}" for p, m in lines[1:])
        raise ConfigError(first_msg + more, file=file, key_path=first_path) from None


def _models_in(annotation: Any) -> list[type[BaseModel]]:
    """The pydantic models an annotation can hold (through unions, lists, tuples, dicts)."""
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return [annotation]
    out: list[type[BaseModel]] = []
    for arg in typing.get_args(annotation):
        out += _models_in(arg)
    return out


def _did_you_mean(model: type[BaseModel], loc: tuple[Any, ...]) -> str:
    """``; did you mean 'duration'?`` for an unknown key, from the keys valid at its place."""
    models = [model]
    for part in loc[:-1]:
        if isinstance(part, int):
            continue  # an item of a list or tuple: the same models
        if part in _UNION_TAGS:  # the tagged union's member: automatic regions have a mode
            models = [m for m in models if ("mode" in m.model_fields) == (part == "auto")]
            continue
        nxt: list[type[BaseModel]] = []
        for m in models:
            field = m.model_fields.get(str(part))
            nxt += _models_in(field.annotation) if field is not None else []
        # a dict's key (a variant's name) or a union's tag is no field: the value is of the
        # models already here
        models = nxt or models
    valid = sorted({name for m in models for name in m.model_fields})
    close = difflib.get_close_matches(str(loc[-1]), valid, n=1, cutoff=0.6)
    if close and close[0] != loc[-1]:
        return f"; did you mean {close[0]!r}?"
    return f"; valid keys here: {', '.join(valid)}" if valid else ""


def load_config(path: str | Path, model: type[M]) -> M:
    """Load and validate a YAML file against a pydantic model.

    A robot may also come from a URDF (docs/robots.md): a ``.urdf`` file, or a robot YAML with an
    ``urdf:`` key (path relative to the YAML, head joints, overrides).
    """
    from tiago_ftc.config.models import RobotConfig
    from tiago_ftc.config.scenario import ScenarioConfig

    if model is RobotConfig:
        return load_robot(path)  # type: ignore[return-value]
    data = load_yaml(path)
    if model is ScenarioConfig:
        data = _inline_fault_table(data, Path(path))
        data = _inline_reference_table(data, Path(path))
        data = _inline_servos(data, Path(path))
    return validate(data, model, file=str(path))


def _inline_servos(data: dict, path: Path) -> dict:
    """Read ``hardware.actuator`` / ``hardware.identified`` actuator YAML paths into the config.

    The resolved scenario then carries the servo's values (so its hash changes with them);
    a servo given inline as a mapping is kept as it is.
    """
    from tiago_ftc.config.servo import ActuatorConfig

    hw = data.get("hardware") if isinstance(data, dict) else None
    if not isinstance(hw, dict):
        return data
    hw = dict(hw)
    for key in ("actuator", "identified"):
        ref = hw.get(key)
        if not isinstance(ref, str):
            continue
        f = resolve_resource(ref, path, "actuator")
        if not f.is_file():
            raise ConfigError(_not_found("actuator", f), file=str(path), key_path=f"hardware.{key}")
        hw[key] = validate(load_yaml(f), ActuatorConfig, file=str(f)).model_dump(mode="json")
    return {**data, "hardware": hw}


def _inline_fault_table(data: dict, path: Path) -> dict:
    """Read a ``fault.magnitude.csv`` table into ``samples`` (errors name row and column).

    Anything that is not a table fault is left to the model's validation, which names it.
    """
    fault = data.get("fault") if isinstance(data, dict) else None
    mag = fault.get("magnitude") if isinstance(fault, dict) else None
    if not isinstance(mag, dict) or mag.get("kind") != "table" or mag.get("csv") is None:
        return data
    f = _table_path(mag["csv"], path, "fault table", "fault.magnitude.csv")
    cols = _read_table(f, "fault table", ("t", "force"), ("phi_deg",))
    out = dict(data)
    out["fault"] = dict(fault)
    out["fault"]["magnitude"] = {**mag, "samples": cols}
    return out


def _inline_reference_table(data: dict, path: Path) -> dict:
    """Read a ``reference.table.csv`` trajectory into ``samples`` (errors name row and column)."""
    ref = data.get("reference") if isinstance(data, dict) else None
    table = ref.get("table") if isinstance(ref, dict) and ref.get("kind") == "table" else None
    if not isinstance(table, dict) or table.get("csv") is None:
        return data
    f = _table_path(table["csv"], path, "reference table", "reference.table.csv")
    cols = _read_table(
        f,
        "reference table",
        ("t", "theta1_deg", "theta2_deg"),
        ("dtheta1_deg_s", "dtheta2_deg_s"),
    )
    return {**data, "reference": {**ref, "table": {**table, "samples": cols}}}


def _table_path(value: object, path: Path, what: str, key_path: str) -> Path:
    """``value`` relative to the scenario file ``path``; not a path, or missing: exit 2
    naming the key."""
    if not isinstance(value, str) or not value:
        raise ConfigError(
            f"expected the path of a CSV file (a string), got {value!r}",
            file=str(path),
            key_path=key_path,
        )
    f = resolve_resource(value, path, what)
    if not f.is_file():
        raise ConfigError(_not_found(what, f), file=str(path), key_path=key_path)
    return f


def _read_table(
    f: Path, what: str, required: tuple[str, ...], optional: tuple[str, ...]
) -> dict[str, list[float]]:
    """The named columns of a CSV table with a header row; ``t`` strictly increasing.

    Every error names the file, the row (1 = the header) and the column.
    """
    import csv as _csv
    import math

    with f.open(newline="", encoding="utf-8") as fh:
        rows = list(_csv.reader(fh))
    expected = ", ".join(required) + "".join(f"[, {c}]" for c in optional)
    if not rows:
        raise ConfigError(f"empty {what} (expected a header {expected})", file=str(f))
    header = [h.strip() for h in rows[0]]
    for need in required:
        if need not in header:
            raise ConfigError(
                f"missing column {need!r} (header: {', '.join(header)}; expected {expected})",
                file=str(f),
                key_path="row 1",
            )
    cols = {c: [] for c in required + optional if c in header}
    last_t = -math.inf
    for r, row in enumerate(rows[1:], start=2):
        if not any(cell.strip() for cell in row):
            continue
        for c in cols:
            i = header.index(c)
            cell = row[i].strip() if i < len(row) else ""
            try:
                v = float(cell)
            except ValueError:
                raise ConfigError(
                    f"not a number: {cell!r}", file=str(f), key_path=f"row {r}, column {c!r}"
                ) from None
            if not math.isfinite(v):
                raise ConfigError(
                    f"not finite: {cell!r}", file=str(f), key_path=f"row {r}, column {c!r}"
                )
            if c == "t":
                if v <= last_t:
                    raise ConfigError(
                        f"t = {v:g} s is not after the previous row's {last_t:g} s",
                        file=str(f),
                        key_path=f"row {r}, column 't'",
                    )
                last_t = v
            cols[c].append(v)
    if len(cols["t"]) < 2:
        raise ConfigError(f"a {what} needs at least two rows", file=str(f))
    return cols


def load_robot(path: str | Path, *, notes: list[str] | None = None):
    """A :class:`~tiago_ftc.config.models.RobotConfig` from a robot YAML or a URDF file.

    ``notes`` receives a sentence for every value a URDF's loader chose in place of the file's
    (:func:`~tiago_ftc.config.urdf.load_urdf_robot`)."""
    from tiago_ftc.config.models import RobotConfig
    from tiago_ftc.config.urdf import UrdfRobotFile, load_urdf_robot

    path = Path(path)
    if path.suffix.lower() == ".urdf":
        return load_urdf_robot(path, notes=notes)
    data = load_yaml(path)
    if "urdf" not in data:
        return validate(data, RobotConfig, file=str(path))
    spec = validate(data, UrdfRobotFile, file=str(path))
    urdf = Path(spec.urdf.path)
    if not urdf.is_absolute():
        urdf = path.resolve().parent / urdf
    return load_urdf_robot(
        urdf, joints=spec.urdf.joints, overrides=spec, name=spec.name, notes=notes
    )
