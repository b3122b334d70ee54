"""``tiago-ftc model``: derive the dynamics and print the closed forms and premise bounds."""

from __future__ import annotations

from pathlib import Path

import typer
from rich.markup import escape
from rich.table import Table

from tiago_ftc.cli.common import handle_errors, print_json, print_table, report_console
from tiago_ftc.config.loader import default_config_path


@handle_errors
def model(
    robot: Path = typer.Option(
        None,
        "--robot",
        help="Robot YAML or URDF (default configs/robot/tiago_head.yaml).",
    ),
    json_out: bool = typer.Option(False, "--json", help="Print one JSON object on stdout."),
) -> None:
    """Derive the head dynamics (Newton–Euler, CasADi) and summarise the TS premises."""
    from tiago_ftc.config.loader import load_robot
    from tiago_ftc.model.dynamics import HeadDynamics
    from tiago_ftc.synthesis.defaults import torque_need, usable_torque_limits
    from tiago_ftc.takagi_sugeno.summary import model_summary

    path = robot or default_config_path("robot", "tiago_head")
    dyn = HeadDynamics.from_file(path)
    s = model_summary(dyn)
    need = torque_need(dyn)
    notes: list[str] = []
    usable, placeholders = usable_torque_limits(load_robot(path, notes=notes), need)
    s["loader_notes"] = notes  # values the URDF's loader chose in place of the file's
    s["torque_need"] = [float(x) for x in need]
    s["usable_torque_limit"] = [float(x) for x in usable]  # what a derived synthesis uses
    if json_out:
        print_json(s)
        return
    console = report_console()  # the summary is the command's result: stdout
    console.print(f"[bold]{s['robot']}[/] ({path})")
    c21 = "" if s["C21_amplitude"] is None else f", |C21|max = {s['C21_amplitude']:.6f} kg·m²"
    console.print(  # + 0.0: a symbolic zero may come out as -0.0
        f"M11 ∈ [{s['M11']['lower']:.6f}, {s['M11']['upper']:.6f}] kg·m², "
        f"M22 = {s['M22']:.6f} kg·m², M12(0) = {s['M12_at_zero'] + 0.0:.3g} kg·m²{c21}"
    )
    console.print(
        f"TS structure: {s['ts_structure']}, {s['n_premises']} premises, {s['n_rules']} rules"
    )
    for k, v in s["gravity_torque_at_limits"].items():
        console.print(f"G2 at {k} ({v['theta2_deg']:.0f}°) = {v['G2'] + 0.0:.4f} N·m")
    _print_cautions(console, s, dyn, notes, placeholders, usable)
    _print_premise_tables(s)
    _print_forms(console, s)


def _print_cautions(
    console, s: dict, dyn, notes: list[str], placeholders: list[int], usable
) -> None:
    """What the summary ``s`` warns of: vertices that are no plant, a gravity-loaded first joint,
    the loader's notes and placeholder effort limits."""
    from tiago_ftc.synthesis.defaults import PLACEHOLDER_EFFORT

    bad = s["nonphysical_rules"]
    if bad:
        fit = s["physical_range"]
        hint = (
            "narrower position limits may help"
            if fit is None
            else f"with joint {fit['joint']!r} limited to [{fit['position_deg'][0]:.1f}, "
            f"{fit['position_deg'][1]:.1f}] deg every vertex is one, with margin (set its "
            "limits.position_deg in a robot YAML)"
        )
        console.print(
            f"{len(bad)} of {s['n_rules']} vertices are no mechanical plant (an indefinite "
            "inverse mass matrix where independent premise ranges combine): a common Lyapunov "
            f"design may be infeasible; {hint} ({', '.join(bad[:4])}"
            + (", …)" if len(bad) > 4 else ")"),
            soft_wrap=True,
        )
    if s["G1_max"] > 1e-6:
        console.print(
            f"gravity also loads the first joint (|G1| up to {s['G1_max']:.4f} N·m): its axis is "
            "not vertical, so this is not a pan–tilt head as the thesis's is (G is compensated "
            "either way; the TS model is exact for any 2-DOF chain)"
        )
    for note in notes:
        console.print(escape(note), soft_wrap=True)
    for j in placeholders:
        console.print(
            f"joint {j + 1}: effort limit {dyn.chain.torque_limits[j]:g} N·m is over "
            f"{PLACEHOLDER_EFFORT:g}× its torque need ({s['torque_need'][j]:.3g} N·m): read as a "
            f"URDF placeholder, a derived synthesis uses {usable[j]:.3g} N·m (docs/synthesis.md)",
            soft_wrap=True,
        )


def _print_premise_tables(s: dict) -> None:
    """The premises' bounds, exact and (where the model has them) the thesis's."""
    from tiago_ftc.synthesis.defaults import THESIS_ROBOT

    for title, key in (
        ("exact premises (default)", "premises"),
        ("thesis premises", "thesis_premises"),
    ):
        if not s[key]:
            continue
        # the thesis's printed bounds (Table 3.4) only beside the thesis's own head: another
        # head with the same premise structure has bounds of its own, not the thesis's
        thesis = s["robot"] == THESIS_ROBOT and any(p["thesis_lower"] is not None for p in s[key])
        t = Table(title=title)
        columns = ("premise", "lower", "upper") + (
            ("thesis lower", "thesis upper") if thesis else ()
        )
        for c in columns:
            t.add_column(c, justify="right" if c != "premise" else "left")
        for p in s[key]:
            row = [p["name"], f"{p['lower']:.6g}", f"{p['upper']:.6g}"]
            if thesis:
                row += [
                    "—" if p["thesis_lower"] is None else f"{p['thesis_lower']:.6g}",
                    "—" if p["thesis_upper"] is None else f"{p['thesis_upper']:.6g}",
                ]
            t.add_row(*row)
        print_table(t)


def _print_forms(console, s: dict) -> None:
    """Both TS forms' premises, rules and one-step errors, and the embedding errors."""
    for form, what in (
        ("standard", "x⁺ = A(z)x + B(z)u, synthesised"),
        ("descriptor", "E(z)x⁺ = A(z)x + Bu, M on the left"),
    ):
        f, err = s["forms"][form], s["one_step_error"][form]
        console.print(
            f"{form} form ({what}): {len(f['premises'])} premises, {f['rules']} rules "
            f"({', '.join(f['premises'])}); one-step error vs the nonlinear step: max rel "
            f"{err['max_rel']:.2e}, RMS rel {err['rms_rel']:.2e}",
            soft_wrap=True,
        )
    e, te = s["exact_embedding_error"], s["thesis_embedding_error"]
    console.print(f"TS embedding error, exact premises: max rel {e['max_rel']:.2e}")
    if te is None:
        return
    console.print(
        f"TS embedding error, thesis premises: max rel {te['max_rel']:.3f}, RMS rel {te['rms_rel']:.3f}, "
        f"max abs {te['max_abs']:.3g} rad/s²"
    )
