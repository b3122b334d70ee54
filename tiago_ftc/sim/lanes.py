"""The closed-loop step over several runs at once: CasADi's generated C, one SIMD lane per run.

A sweep's runs share one loop and differ only in their inputs, so its batch driver can step
``L`` runs per call: every work variable of the generated step becomes a vector of ``L``
doubles (GCC's vector extensions), each arithmetic statement one vector instruction. Each
lane does exactly the scalar code's operations in the scalar code's order, so every lane's
numbers are the scalar step's, bit for bit: ``+ − × ÷`` and negation are correctly rounded
per lane, the flags keep FMA contraction off, ``casadi_sq`` is a product and, for AVX2,
``floor`` the round-toward-−∞ instruction (exact, four lanes at a time); every other
statement (``sin``, ``cos``, ``fmin`` …) runs per lane on CasADi's own expression, with each
``sin``/``cos`` pair of the same argument as one ``sincos`` call (what gcc already does for
the scalar code).

The plant's trigonometry is arithmetic (:mod:`tiago_ftc.model.trig`), so the lanes vectorise
it too; what the lanes buy is in docs/performance.md.
"""

from __future__ import annotations

import re

import casadi as ca

__all__ = ["lanes_source", "lanes_unit", "lanes_declaration", "LANE_TYPE"]

#: C type of one work variable: ``L`` doubles (the source defines it for its own ``L``).
LANE_TYPE = "tiago_ftc_vd"

_VAR = re.compile(r"\ba(\d+)\b")
_DECL = re.compile(r"^casadi_real (a\d+(?:, a\d+)*);$")
_INPUT = re.compile(r"^(a\d+)=arg\[(\d+)\]\? arg\[\2\]\[(\d+)\] : 0;$")
_OUTPUT = re.compile(r"^if \(res\[(\d+)\]!=0\) res\[\1\]\[(\d+)\]=(a\d+);$")
_ASSIGN = re.compile(r"^(a\d+)=(.+);$")
_NUMBER = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"
_CONST = re.compile(rf"^{_NUMBER}$")
# arithmetic only: variables, numbers, + - * / and parentheses (no call, no comparison)
_ARITH = re.compile(rf"^(?:\s|a\d+|{_NUMBER}|[-+*/()])+$")
_TRIG = re.compile(r"^(sin|cos)\((a\d+)\)$")
_SQ = re.compile(r"^casadi_sq\((a\d+)\)$")
_FLOOR = re.compile(r"^floor\((a\d+)\)$")


def _dump(step: ca.Function, name: str) -> str:
    """CasADi's C file ``name.c`` for ``step`` alone (its helpers prefixed ``name_``)."""
    cg = ca.CodeGenerator(f"{name}.c")
    cg.add(step)
    return cg.dump()


def _body(src: str) -> list[str] | None:
    """The statements of the one function of CasADi's generated file ``src``, or None."""
    head = "static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {\n"
    if src.count(head) != 1 or "casadi_f1(" in src:
        return None  # a step that calls other functions: not straight-line code
    body = src[src.index(head) + len(head) :]
    body = body[: body.index("\n}\n")]
    lines = [ln.strip() for ln in body.splitlines() if ln.strip()]
    if not lines or lines[-1] != "return 0;":
        return None
    return lines[:-1]


# Over 100 lines on purpose: one pass over CasADi's generated statements that rewrites each
# into its vector form; the cases of that rewrite are one table read top to bottom.
def lanes_source(
    step: ca.Function,
    name: str,
    lanes: int,
    target: str | None = None,
    *,
    static: bool = True,
    generated: str | None = None,
) -> str | None:
    """C function ``void name(const vd* arg0, …, vd* res0, …)`` evaluating ``step`` in each of
    ``lanes`` lanes: input ``i`` entry ``j`` of lane ``l`` is ``arg{i}[j][l]``.

    Parameters
    ----------
    step : casadi.Function
        An SX function (the closed-loop step with the true premises: ``(s, u) -> (s_next,
        log, z)``).
    name : str
        Name of the generated C function.
    lanes : int
        Lanes per vector (2, 4 or 8).
    target : str, optional
        GCC ``target`` attribute of the function (e.g. ``"avx2"``); the rest of the library
        keeps the baseline instruction set.
    static : bool
        A static function (placed after CasADi's code for the same function, whose helpers
        it calls); else one with hidden linkage (:func:`lanes_unit`).
    generated : str, optional
        CasADi's generated file for ``step`` alone, if the caller has it (else made here).

    Returns
    -------
    str or None
        The C source (a type definition, a broadcast helper and the function; to be placed
        after CasADi's generated code, whose helpers it calls), or None where the step's code
        has a statement this translation does not know (the caller then steps run by run).
    """
    if lanes not in (2, 4, 8) or not step.is_a("SXFunction"):
        return None
    lines = _body(_dump(step, name) if generated is None else generated)
    if lines is None:
        return None
    # sin and cos of the same variable, with no write to it (nor to the first result) between:
    # one sincos at the first, its other value kept in a temporary until the second
    pending: dict[str, tuple[int, str]] = {}
    partner: dict[int, int] = {}
    for k, ln in enumerate(lines):
        m = _ASSIGN.match(ln)
        if not m:
            continue
        dst, rhs = m.groups()
        t = _TRIG.match(rhs)
        if t:
            fn, arg = t.groups()
            if arg in pending and pending[arg][1] != fn:
                partner[pending[arg][0]] = k
                del pending[arg]
            else:
                pending[arg] = (k, fn)
        # a write ends every pending pair on that variable
        pending = {a: v for a, v in pending.items() if a != dst}
    second = {v: k for k, v in partner.items()}
    vd = LANE_TYPE
    out = [
        f"typedef double {vd} __attribute__((vector_size({8 * lanes})));",
        f"static inline {vd} {name}_bc(casadi_real c) {{",
        f"  {vd} v;",
        "  int l;",
        f"  for (l = 0; l < {lanes}; ++l) v[l] = c;",
        "  return v;",
        "}",
    ]
    vfloor = target == "avx2" and lanes in (4, 8)
    if vfloor:
        # floor as AVX's round-toward-minus-infinity, four lanes an instruction: exact, as floor
        out += [
            f"typedef double {name}_v4 __attribute__((vector_size(32)));",
            f'static inline __attribute__((target("{target}"))) {vd} {name}_floor({vd} x) {{',
            f"  union {{ {vd} v; {name}_v4 h[{lanes // 4}]; }} u;",
            "  u.v = x;",
        ]
        out += [f"  u.h[{i}] = __builtin_ia32_roundpd256(u.h[{i}], 9);" for i in range(lanes // 4)]
        out += ["  return u.v;", "}"]
    out += [
        (f'__attribute__((target("{target}"))) ' if target else "")
        + ("static " if static else '__attribute__((visibility("hidden"))) ')
        + f"void {name}("
        + ", ".join(
            [f"const {vd}* arg{i}" for i in range(step.n_in())]
            + [f"{vd}* res{i}" for i in range(step.n_out())]
        )
        + ") {",
        "  int l;",
    ]
    if partner:
        out.append(f"  {vd} " + ", ".join(f"t{k}" for k in partner) + ";")
    for k, ln in enumerate(lines):
        if m := _DECL.match(ln):
            out.append(f"  {vd} {m.group(1)};")
        elif m := _INPUT.match(ln):
            dst, i, j = m.groups()
            out.append(f"  {dst}=arg{i}[{j}];")
        elif m := _OUTPUT.match(ln):
            i, j, src = m.groups()
            out.append(f"  res{i}[{j}]={src};")
        elif m := _ASSIGN.match(ln):
            dst, rhs = m.groups()
            if _CONST.match(rhs):
                out.append(f"  {dst}={name}_bc({rhs});")
            elif k in partner:
                fn, arg = _TRIG.match(rhs).groups()
                s, c = (dst, f"t{k}") if fn == "sin" else (f"t{k}", dst)
                # gcc makes the two calls on one value a single sincos, as in the scalar code
                out.append(
                    f"  for (l = 0; l < {lanes}; ++l) {{ const casadi_real x = {arg}[l]; "
                    f"{s}[l] = sin(x); {c}[l] = cos(x); }}"
                )
            elif k in second:
                out.append(f"  {dst}=t{second[k]};")
            elif _ARITH.match(rhs) and _VAR.search(rhs):
                out.append(f"  {dst}={rhs};")  # one vector operation (numbers broadcast)
            elif m2 := _SQ.match(rhs):
                out.append(f"  {dst}=({m2.group(1)}*{m2.group(1)});")  # casadi_sq(x) is x*x
            elif (m2 := _FLOOR.match(rhs)) and vfloor:
                out.append(f"  {dst}={name}_floor({m2.group(1)});")
            elif re.search(r"\b(arg|res|w|iw)\b", rhs):
                return None  # reads the work arrays: not a statement of values
            else:
                per_lane = _VAR.sub(r"a\1[l]", rhs)
                out.append(f"  for (l = 0; l < {lanes}; ++l) {dst}[l]={per_lane};")
        else:
            return None
    out.append("}")
    return "\n".join(out) + "\n"


#: Where CasADi's generated file leaves its helper functions for its own functions.
_PREAMBLE_END = "/* Configuration this file was compiled with */"


def lanes_declaration(step: ca.Function, name: str, lanes: int) -> str:
    """The lane type and the prototype of :func:`lanes_unit`'s function, for the file that
    calls it."""
    vd = LANE_TYPE
    params = [f"const {vd}*"] * step.n_in() + [f"{vd}*"] * step.n_out()
    return (
        f"typedef double {vd} __attribute__((vector_size({8 * lanes})));\n"
        f"void {name}({', '.join(params)});\n"
    )


def lanes_unit(step: ca.Function, name: str, lanes: int, target: str | None = None) -> str | None:
    """A C file of its own with :func:`lanes_source`'s function (hidden linkage), compiled
    beside the rest of the library, in parallel (1.3–1.4 s of wall time against 2.3–2.8 s as
    one file, measured on the step with glibc's trigonometry): CasADi's preamble for ``step``
    (types, prefixed helpers such as ``fmin``; the prefix is ``name``'s, so nothing clashes
    with the other file's) and the function. None
    where the step does not translate or the preamble is not where it is expected."""
    if not step.is_a("SXFunction"):
        return None
    src = _dump(step, name)
    if src.count(_PREAMBLE_END) != 1:
        return None
    body = lanes_source(step, name, lanes, target, static=False, generated=src)
    return None if body is None else src[: src.index(_PREAMBLE_END)] + body
