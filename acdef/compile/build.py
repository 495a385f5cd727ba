"""Front end: YAML -> validated pydantic model -> semantic checks -> IR Program.

Every problem is collected (not just the first) as a located :class:`~acdef.errors.Issue`.
The 6-DOF equations (:mod:`acdef.compile.eom`) are emitted into the same Program, so the whole
``xdot = f(x, u)`` is one IR graph that each back end evaluates or translates.
"""

from __future__ import annotations

import copy
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from pydantic import ValidationError

from acdef.compile import eom
from acdef.compile.expr import ExprError, Resolver, compile_expr, parse
from acdef.compile.tables import load_table
from acdef.errors import Issue, ModelError
from acdef.format.model import RIGID_BODY_STATES, RIGID_BODY_UNITS, Aircraft, Engine, Polynomial, VariableDef
from acdef.format.yamlio import Located, load_yaml
from acdef.ir import Program, SourceLoc

_MONO = re.compile(r"^\s*([A-Za-z_][A-Za-z0-9_]*)\s*(?:\^\s*(\d+))?\s*$")


@dataclass
class StateInfo:
    name: str
    units: str
    description: str = ""


@dataclass
class Built:
    """What the front end hands to the engine: the validated file plus its IR."""

    path: Path
    aircraft: Aircraft
    located: Located
    states: list[StateInfo]
    controls: list  # model.Control
    program: Program
    trim_exprs: dict[str, int]  # state name -> node giving its trim value
    overrides: tuple[str, ...] = ()
    engine_files: dict[str, Path] = field(default_factory=dict)


# -- pydantic errors -> located issues --------------------------------------------------

def _pydantic_issues(exc: ValidationError, doc: Located, prefix: tuple = ()) -> list[Issue]:
    out = []
    for e in exc.errors():
        loc = prefix + tuple(e["loc"])
        # drop union-branch tags pydantic inserts (e.g. 'str', 'VariableDef')
        clean = tuple(p for p in loc if not (isinstance(p, str) and (p in ("str", "float", "int", "list[float]")
                                                                       or p[:1].isupper() and p.endswith("Def")
                                                                       or p.startswith(("function-", "constrained-")))))
        typ = e["type"]
        if typ == "extra_forbidden":
            msg = f"unknown key '{clean[-1]}'"
        elif typ == "missing":
            msg = f"missing required key '{clean[-1]}'"
        else:
            msg = e["msg"]
            if typ.endswith("_type") or typ.endswith("_parsing"):
                msg += f" (got {e.get('input')!r})"
            if clean:
                msg = f"{clean[-1]}: {msg}"
        line, col = doc.where(clean)
        out.append(Issue(msg, doc.file, line, col, clean, typ))
    # dedupe identical messages at the same place (union branches repeat them)
    seen, uniq = set(), []
    for i in out:
        key = (i.line, i.col, i.message)
        if key not in seen:
            seen.add(key)
            uniq.append(i)
    return uniq


def _apply_sets(data: Any, sets: dict[str, Any]) -> None:
    """Apply ``--set path=value`` overrides (dotted path; list items by index or by name)."""
    for path, value in sets.items():
        parts = path.split(".")
        node = data
        for k, part in enumerate(parts):
            last = k == len(parts) - 1
            if isinstance(node, list):
                if part.isdigit():
                    key: Any = int(part)
                else:
                    hits = [i for i, it in enumerate(node) if isinstance(it, dict) and it.get("name") == part]
                    if not hits:
                        raise KeyError(path)
                    key = hits[0]
                if not last:
                    node = node[key]
                else:
                    node[key] = value
            elif isinstance(node, dict):
                if not last:
                    if part not in node:
                        raise KeyError(path)
                    node = node[part]
                else:
                    if part not in node and k == 0:
                        raise KeyError(path)
                    node[part] = value
            else:
                raise KeyError(path)


# -- name spaces -------------------------------------------------------------------------

class Scope:
    """One file's names (aircraft, or an included engine) compiled on demand, cycle-checked."""

    def __init__(self, builder: Builder, doc: Located, spec, base: Path, prefix: str, parent: Scope | None,
                 params: dict[str, float] | None = None):
        self.b = builder
        self.doc = doc
        self.spec = spec
        self.base = base
        self.prefix = prefix
        self.parent = parent
        self.locals: dict[str, int] = {}  # names bound directly to nodes
        self.constants: dict[str, float] = {}
        for k, blk in enumerate(spec.constants):
            for n, v in blk.values.items():
                self.constants[n] = v
        for n, v in (params or {}).items():
            self.constants[n] = v
        self.tables: dict[str, int] = {}
        bpsets = spec.breakpoints
        for name, t in spec.tables.items():
            td = load_table(prefix + name, t, bpsets, base, doc, ("tables", name), builder.issues)
            if td is not None:
                builder.prog.tables.append(td)
                self.tables[name] = len(builder.prog.tables) - 1
            else:
                self.tables[name] = -1
        self.polys: dict[str, Polynomial] = dict(spec.polynomials)
        self.vars = dict(spec.variables)
        # coefficients are names too (Cm uses CZ, Cn uses CY in every section-V build-up)
        self.coeffs: dict[str, str] = dict(getattr(spec, "coefficients", {}))
        if self.coeffs:
            self.coeffs.update(eom.body_force_expressions(self.coeffs))
        self.var_nodes: dict[str, int | None] = {}
        self._busy: list[str] = []

    def all_names(self) -> list[str]:
        own = (list(self.locals) + list(self.constants) + list(self.vars) + list(self.coeffs) + list(self.tables)
               + list(self.polys))
        return own + (self.parent.all_names() if self.parent else list(self.b.derived))

    def resolver(self, poly_env: dict[str, int] | None = None) -> Resolver:
        return Resolver(lambda n: self.name(n, poly_env), self.call, self.all_names)

    def name(self, n: str, poly_env: dict[str, int] | None = None) -> int | None:
        if poly_env is not None:
            return poly_env.get(n)
        if n in self.locals:
            return self.locals[n]
        if n in self.constants:
            return self.b.prog.const(self.constants[n])
        if n in self.vars or n in self.coeffs:
            return self.variable(n)
        if self.parent is not None:
            return self.parent.name(n)
        return self.b.builtin(n)

    def variable(self, n: str) -> int:
        if n in self.var_nodes:
            v = self.var_nodes[n]
            if v is None:
                raise ExprError(f"'{n}' could not be compiled (see its own error)", 0, "reported")
            return v
        if n in self._busy:
            cyc = self._busy[self._busy.index(n):] + [n]
            raise ExprError("dependency cycle: " + " -> ".join(cyc), 0, "cycle")
        self._busy.append(n)
        try:
            d = self.vars[n] if n in self.vars else self.coeffs[n]
            node = self.compile(d.expr if isinstance(d, VariableDef) else d, self.loc_of(n), raise_=True)
        finally:
            self._busy.pop()
        self.var_nodes[n] = node
        return node

    def loc_of(self, n: str) -> tuple:
        """Where variable or coefficient ``n`` is written in the file."""
        if n in self.vars:
            return ("variables", n) + (("expr",) if isinstance(self.vars[n], VariableDef) else ())
        return ("coefficients", n) if n in self.spec.coefficients else ("coefficients",)

    def named(self, n: str) -> int | None:
        """Compile a variable or coefficient once; a cycle is reported where it closes."""
        if n in self.var_nodes:
            return self.var_nodes[n]
        try:
            return self.variable(n)
        except ExprError as exc:
            if exc.code == "cycle":
                self.b.issues.append(self.doc.issue(str(exc), self.loc_of(n), "cycle"))
            self.var_nodes[n] = None
            return None

    def call(self, f: str, args: list[int]) -> int | None:
        if f in self.tables:
            t = self.spec.tables[f]
            if len(args) != len(t.axes):
                raise ExprError(f"table {f} has {len(t.axes)} axes ({', '.join(a.name for a in t.axes)}),"
                                f" called with {len(args)} arguments", 0, "arity")
            ti = self.tables[f]
            if ti < 0:
                raise ExprError(f"table {f} is invalid (see its own error)", 0, "reported")
            return self.b.prog.table(ti, *args)
        if f in self.polys:
            return self.polynomial(f, args)
        if self.parent is not None:
            return self.parent.call(f, args)
        return None

    def polynomial(self, f: str, args: list[int]) -> int:
        pl = self.polys[f]
        if len(args) != len(pl.variables):
            raise ExprError(f"polynomial {f} takes {len(pl.variables)} arguments ({', '.join(pl.variables)}),"
                            f" got {len(args)}", 0, "arity")
        env = dict(zip(pl.variables, args))
        p = self.b.prog
        pieces = []
        for piece in pl.pieces:
            terms = []
            for mono, coef in piece.terms.items():
                factors = [p.const(coef)]
                if mono.strip() != "1":
                    for fac in mono.split("*"):
                        m = _MONO.match(fac)
                        if not m or m.group(1) not in env:
                            raise ExprError(f"polynomial {f} is invalid (see its own error)", 0, "reported")
                        x, e = env[m.group(1)], int(m.group(2) or 1)
                        factors.extend([x] * e)  # repeated products: exact and identical in every back end
                terms.append(p.prod(*factors))
            pieces.append((piece.upto, p.sum(*terms)))
        if len(pieces) == 1:
            return pieces[0][1]
        if pl.piecewise_on is None or pl.piecewise_on not in env:
            raise ExprError(f"polynomial {f} is invalid (see its own error)", 0, "reported")
        sel = env[pl.piecewise_on]
        acc = pieces[-1][1]
        for upto, node in reversed(pieces[:-1]):
            if upto is None:
                raise ExprError(f"polynomial {f} is invalid (see its own error)", 0, "reported")
            acc = p.op("where", p.op("le", sel, p.const(upto)), node, acc)
        return acc

    def compile(self, text: str, loc: tuple, raise_: bool = False) -> int | None:
        lead = len(text) - len(text.lstrip())

        def place(off: int) -> SourceLoc:  # the YAML place of character off of the expression
            return SourceLoc(self.doc.file, *self.doc.value_where(loc, lead + off))

        try:
            return compile_expr(text, self.b.prog, self.resolver(), place)
        except ExprError as exc:
            if exc.code == "reported":  # already reported where it happened
                if raise_:
                    raise
                return None
            if raise_ and exc.code in ("cycle",):
                raise
            lead = len(text) - len(text.lstrip())
            line, col = self.doc.value_where(loc, lead + exc.col)
            where = f" in '{text.strip()}'" if len(text) < 120 else ""
            self.b.issues.append(Issue(f"{exc}{where}", self.doc.file, line, col, loc, exc.code))
            if raise_:
                raise ExprError(str(exc), 0, "reported") from None
            return None


class Builder:
    """Builds one Program for an aircraft (and its engines)."""

    def __init__(self, ac: Aircraft, doc: Located, path: Path, overrides: tuple[str, ...] = ()):
        self.ac = ac
        self.doc = doc
        self.path = path
        self.issues: list[Issue] = []
        eng_states = [StateInfo(e.state, "percent", f"power level of engine {e.name}") for e in ac.engines]
        decl = [StateInfo(s.name, s.units, s.description) for s in ac.states]
        self.states = [StateInfo(n, u) for n, u in zip(RIGID_BODY_STATES, RIGID_BODY_UNITS)] + eng_states + decl
        self.controls = list(ac.controls)
        self.overrides = overrides
        inputs = [s.name for s in self.states] + [c.name for c in self.controls] + list(overrides)
        self.prog = Program(inputs=inputs)
        self.derived: dict[str, int] = {}
        self.engine_files: dict[str, Path] = {}

    def builtin(self, n: str) -> int | None:
        return self.derived.get(n)

    def run(self) -> Built:
        ac, p = self.ac, self.prog
        self._check_names_and_sources()
        # inputs and derived quantities (atmosphere, nondimensional rates, mass data)
        for s in self.states:
            self.derived[s.name] = p.input(s.name)
        for c in self.controls:
            self.derived[c.name] = p.input(c.name)
            self.derived[c.symbol] = p.input(c.name)
        over = {n: p.input(n) for n in self.overrides}
        self.derived.update(eom.derived_quantities(p, self.derived, ac, over))
        self.derived.update(over)
        scope = Scope(self, self.doc, ac, self.path.parent, "", None)
        # engines first: their thrust is visible to the aircraft's expressions
        thrusts = []
        trim_exprs: dict[str, int] = {}
        state_dots: dict[str, int] = {}
        for k, e in enumerate(ac.engines):
            res = self._engine(k, e, scope)
            if res is None:
                continue
            thrust, pdot, cmd = res
            self.derived[f"thrust_{e.name}"] = thrust
            p.outputs[f"thrust_{e.name}"] = thrust
            p.outputs[f"{e.name}.command"] = cmd
            thrusts.append(thrust)
            state_dots[e.state] = pdot
            trim_exprs[e.state] = cmd
        total_thrust = p.sum(*thrusts)
        self.derived["thrust"] = total_thrust
        coeffs: dict[str, int | None] = {}
        for name in scope.coeffs:
            coeffs[name] = scope.named(name)
        for k, s in enumerate(ac.states):
            state_dots[s.name] = scope.compile(s.derivative, ("states", k, "derivative"))
            if s.trim is not None:
                trim_exprs[s.name] = scope.compile(s.trim, ("states", k, "trim"))
        extra_outputs = {n: scope.compile(t, ("outputs", n)) for n, t in ac.outputs.items()}
        for n in ac.variables:
            scope.named(n)
        if self.issues:
            raise ModelError(self.issues)
        body = {n: i for n, i in coeffs.items() if i is not None}
        for n, i in body.items():
            p.outputs[n] = i
        p.outputs["thrust"] = total_thrust
        xdot, outs = eom.equations_of_motion(p, self.derived, body, total_thrust, ac)
        for s in self.states[12:]:
            xdot.append(state_dots[s.name])
        for s, i in zip(self.states, xdot):
            p.outputs[f"xdot.{s.name}"] = i
        for n, i in outs.items():
            p.outputs[n] = i
        for n, i in extra_outputs.items():
            p.outputs[n] = i
        for n, i in scope.var_nodes.items():
            if i is not None:
                p.outputs.setdefault(n, i)
        for n, i in trim_exprs.items():
            p.outputs[f"trim.{n}"] = i
        return Built(self.path, ac, self.doc, self.states, self.controls, p, trim_exprs, self.overrides,
                     self.engine_files)

    def _engine(self, k: int, e, parent: Scope):
        loc = ("engines", k, "file")
        path = (self.path.parent / e.file).resolve()
        try:
            edoc = load_yaml(path)
        except ModelError as exc:
            for i in exc.issues:
                if i.code == "io":
                    self.issues.append(self.doc.issue(f"engine file not found: {e.file}", loc, "missing_file"))
                else:
                    self.issues.append(i)
            return None
        try:
            spec = Engine.model_validate(edoc.data)
        except ValidationError as exc:
            self.issues.extend(_pydantic_issues(exc, edoc))
            return None
        self.engine_files[e.name] = path
        unknown = set(e.parameters) - {n for b in spec.constants for n in b.values}
        for n in sorted(unknown):
            self.issues.append(self.doc.issue(f"engine {e.file} has no parameter '{n}'",
                                              ("engines", k, "parameters", n), "unknown_name"))
        _check_sources(spec, edoc, self.issues)
        _check_polynomials(spec, edoc, self.issues)
        escope = Scope(self, edoc, spec, path.parent, e.name + ".", None, e.parameters)
        # engine sees the aircraft's builtins but not its variables
        p = self.prog
        escope.locals["throttle"] = self.derived.get(e.throttle, -1)
        if escope.locals["throttle"] < 0:
            self.issues.append(self.doc.issue(f"unknown control '{e.throttle}'", ("engines", k, "throttle"),
                                              "unknown_name"))
            return None
        escope.locals["power"] = p.input(e.state)
        cmd = escope.compile(spec.command, ("command",))
        if cmd is None:
            return None
        escope.locals["command"] = cmd
        pdot = escope.compile(spec.power_dot, ("power_dot",))
        thrust = escope.compile(spec.thrust, ("thrust",))
        for n in spec.variables:
            escope.named(n)
        if pdot is None or thrust is None:
            return None
        for n, i in escope.var_nodes.items():
            if i is not None:
                p.outputs[f"{e.name}.{n}"] = i
        return p.op("mul", thrust, p.const(e.scale)), pdot, cmd

    def _check_names_and_sources(self) -> None:
        ac, doc = self.ac, self.doc
        _check_sources(ac, doc, self.issues)
        _check_polynomials(ac, doc, self.issues)
        keys = set(ac.coefficients)
        pairs = [{"CX", "CZ"}, {"CL", "CD"}, {"CA", "CN"}]
        moments = {"CY", "Cl", "Cm", "Cn"}
        if not moments <= keys or sum(p <= keys for p in pairs) != 1 or keys - moments - set().union(*pairs):
            self.issues.append(doc.issue(
                "coefficients must be CY, Cl, Cm, Cn plus exactly one of CX+CZ, CL+CD or CA+CN; got "
                + ", ".join(sorted(keys)), ("coefficients",), "coefficients"))
        for n, bs in ac.breakpoints.items():
            d = np.diff(bs.values)
            if not np.all(d > 0):
                j = int(np.argmin(d > 0))
                self.issues.append(doc.issue(f"breakpoints must be strictly increasing ({bs.values[j]:g} then"
                                             f" {bs.values[j + 1]:g})", ("breakpoints", n, "values"), "breakpoints"))
        seen: dict[str, tuple] = {}
        builtin = set(eom.BUILTIN_NAMES)

        def claim(name: str, loc: tuple, what: str) -> None:
            if name in builtin:
                self.issues.append(doc.issue(f"{what} '{name}' shadows a built-in name", loc, "duplicate_name"))
            elif name in seen:
                self.issues.append(doc.issue(f"{what} '{name}' is already defined at "
                                             f"{'.'.join(map(str, seen[name]))}", loc, "duplicate_name"))
            else:
                seen[name] = loc

        for k, s in enumerate(ac.engines):
            claim(s.state, ("engines", k, "state"), "engine state")
            claim(f"thrust_{s.name}", ("engines", k, "name"), "engine")
        for k, s in enumerate(ac.states):
            claim(s.name, ("states", k, "name"), "state")
        for k, c in enumerate(ac.controls):
            claim(c.name, ("controls", k, "name"), "control")
            if c.symbol != c.name:
                claim(c.symbol, ("controls", k, "symbol"), "control symbol")
        for k, blk in enumerate(ac.constants):
            for n in blk.values:
                claim(n, ("constants", k, "values", n), "constant")
        for sect in ("tables", "polynomials", "variables", "coefficients"):
            for n in getattr(ac, sect):
                claim(n, (sect, n), sect[:-1])
        for n in eom.body_force_expressions(ac.coefficients):
            claim(n, ("coefficients",), "body-axis coefficient")
        for n in ac.outputs:
            if n in seen or n in builtin:
                self.issues.append(doc.issue(f"output '{n}' clashes with an existing name", ("outputs", n),
                                             "duplicate_name"))
        for k, c in enumerate(ac.checks):
            if isinstance(c.tolerance, dict):
                extra = set(c.tolerance) - set(c.expected)
                for n in sorted(extra):
                    self.issues.append(doc.issue(f"tolerance for '{n}', which is not an expected output",
                                                 ("checks", k, "tolerance", n), "unknown_name"))
        known = set(RIGID_BODY_STATES) | {e.state for e in ac.engines} | {s.name for s in ac.states}
        known |= {c.name for c in ac.controls} | {c.symbol for c in ac.controls}
        held = {e.state for e in ac.engines} | {s.name for s in ac.states if s.trim is not None}
        for k, n in enumerate(ac.trim.free or []):
            if n in held:
                self.issues.append(doc.issue(f"trim.free: '{n}' is held at its trim value and cannot be free",
                                             ("trim", "free", k), "trim"))
            elif n not in known | {"gamma"}:
                self.issues.append(doc.issue(f"trim.free: '{n}' is not a state, control or gamma",
                                             ("trim", "free", k), "unknown_name"))
        for n in ac.trim.fix:
            if n not in known | {"gamma"}:
                self.issues.append(doc.issue(f"trim.fix: '{n}' is not a state, control or gamma",
                                             ("trim", "fix", n), "unknown_name"))
        for k, c in enumerate(ac.controls):
            if not (c.min <= c.trim_guess <= c.max):
                self.issues.append(doc.issue(f"trim_guess {c.trim_guess} is outside [{c.min}, {c.max}]",
                                             ("controls", k, "trim_guess"), "limits"))


def _check_polynomials(spec, doc: Located, issues: list[Issue]) -> None:
    """Every monomial names the polynomial's variables; pieces are selectable."""
    for name, pl in spec.polynomials.items():
        loc = ("polynomials", name)
        if len(set(pl.variables)) != len(pl.variables):
            issues.append(doc.issue(f"polynomial {name}: variables repeat", loc + ("variables",), "polynomial"))
        if len(pl.pieces) > 1 and pl.piecewise_on not in pl.variables:
            issues.append(doc.issue(f"polynomial {name} has {len(pl.pieces)} pieces: set piecewise_on to one of"
                                    f" {', '.join(pl.variables)}", loc, "polynomial"))
        for k, piece in enumerate(pl.pieces):
            if k < len(pl.pieces) - 1 and piece.upto is None:
                issues.append(doc.issue(f"polynomial {name}: every piece but the last needs 'upto'",
                                        loc + ("pieces", k), "polynomial"))
            for mono in piece.terms:
                if mono.strip() == "1":
                    continue
                for fac in mono.split("*"):
                    m = _MONO.match(fac)
                    if not m or m.group(1) not in pl.variables:
                        issues.append(doc.issue(f"polynomial {name}: bad monomial '{mono}' (products of"
                                                f" {', '.join(pl.variables)} with integer powers, e.g. 'a*b^2',"
                                                " or '1')", loc + ("pieces", k, "terms", mono), "polynomial"))
                        break


def _check_sources(spec, doc: Located, issues: list[Issue]) -> None:
    ids = {r.id for r in spec.meta.references}

    def walk(obj, loc):
        if isinstance(obj, dict):
            for k, v in obj.items():
                if k == "source" and isinstance(v, str) and v not in ids:
                    issues.append(doc.issue(f"source '{v}' is not a meta.references id (have: {', '.join(sorted(ids))})",
                                            loc + (k,), "unknown_source"))
                else:
                    walk(v, loc + (k,))
        elif isinstance(obj, list):
            for i, v in enumerate(obj):
                walk(v, loc + (i,))

    walk(doc.data, ())


# -- entry points ------------------------------------------------------------------------

def bundled_dir() -> Path:
    """Folder of the bundled aircraft (inside the installed package, or the source tree)."""
    from acdef.data import AIRCRAFT_DIR

    return AIRCRAFT_DIR


def bundled_names() -> list[str]:
    return sorted(p.stem for p in bundled_dir().glob("*.yaml"))


def resolve_path(aircraft: str) -> Path:
    p = Path(aircraft)
    if p.is_file():
        return p
    cand = bundled_dir() / f"{aircraft}.yaml"
    if "/" not in aircraft and cand.is_file():
        return cand
    if p.suffix in (".yaml", ".yml") or p.exists():
        return p  # reading it gives the located error
    raise ModelError([Issue(f"no bundled aircraft '{aircraft}' and no such file (bundled: "
                            f"{', '.join(bundled_names())})", aircraft, 0, 0, (), "not_found")])


def load(aircraft: str | Path, sets: dict[str, Any] | None = None, overrides: tuple[str, ...] = ()) -> Built:
    """Load, validate and build a model; raise :class:`ModelError` listing every problem."""
    path = resolve_path(str(aircraft))
    doc = load_yaml(path)
    if not isinstance(doc.data, dict):
        raise ModelError([doc.issue("an aircraft file must be a YAML mapping", (), "not_mapping")])
    data = doc.data
    if sets:
        data = copy.deepcopy(doc.data)
        try:
            _apply_sets(data, sets)
        except (KeyError, IndexError, TypeError) as exc:
            raise ModelError([Issue(f"--set {exc.args[0] if exc.args else ''}: no such key in the model",
                                    str(path), 0, 0, (), "bad_set")]) from None
    if data.get("kind") == "engine":
        raise ModelError([doc.issue("this is an engine file; aircraft include it under 'engines'", ("kind",),
                                    "engine_file")])
    try:
        ac = Aircraft.model_validate(data)
    except ValidationError as exc:
        issues = _pydantic_issues(exc, doc)
        raise ModelError(issues + _semantic_despite_schema(data, exc, doc, path, issues)) from None
    return Builder(ac, doc, path, overrides).run()


#: stand-ins for invalid scalars, so the rest of a broken file can still be checked
_NEUTRAL = {"geometry": {"S": 1.0, "b": 1.0, "cbar": 1.0},
            "mass": {"weight": 1.0, "Ix": 1.0, "Iy": 1.0, "Iz": 1.0, "Ixz": 0.0, "xcg": 0.0, "xcg_ref": 0.0,
                     "h_eng": 0.0}}


def _semantic_despite_schema(data: dict, exc: ValidationError, doc: Located, path: Path,
                             reported: list[Issue]) -> list[Issue]:
    """The semantic problems of a file that also has schema errors, so one run reports both.

    Entries with schema errors are set aside (a bad table, control, ...) or given neutral values
    (a bad inertia); what remains is built, and problems that only follow from something set aside
    (a name it would have defined) are not repeated.
    """
    d = copy.deepcopy(data)
    dropped: set[str] = set()
    for e in exc.errors():
        loc = tuple(e["loc"])
        if not loc:
            return _syntax_issues(data, doc)
        sect = loc[0]
        node = d.get(sect)
        if sect in _NEUTRAL and isinstance(node, dict) and len(loc) > 1 and loc[1] in _NEUTRAL[sect]:
            node[loc[1]] = _NEUTRAL[sect][loc[1]]
        elif sect in ("tables", "polynomials", "breakpoints", "variables", "outputs") and isinstance(node, dict) \
                and len(loc) > 1 and loc[1] in node:
            dropped.add(str(loc[1]))
            del node[loc[1]]
        elif sect in ("controls", "states", "engines", "checks") and isinstance(node, list) and len(loc) > 1 \
                and isinstance(loc[1], int) and loc[1] < len(node) and node[loc[1]] is not None:
            item = node[loc[1]]
            if isinstance(item, dict):
                dropped |= {str(item.get(k)) for k in ("name", "symbol", "state") if item.get(k)}
            node[loc[1]] = None
        else:
            return _syntax_issues(data, doc)
    for sect in ("controls", "states", "engines", "checks"):
        if isinstance(d.get(sect), list):
            d[sect] = [it for it in d[sect] if it is not None]
    try:
        ac = Aircraft.model_validate(d)
        Builder(ac, doc, path).run()
    except ValidationError:
        return _syntax_issues(data, doc)
    except ModelError as more:
        seen = {(i.line, i.col, i.message) for i in reported}
        keep = [i for i in more.issues if (i.line, i.col, i.message) not in seen
                and not any(f"'{n}'" in i.message for n in dropped)]
        return keep
    return []


def _syntax_issues(data: dict, doc: Located) -> list[Issue]:
    """Expression syntax errors, reported beside schema errors (names need a valid model)."""
    found: list[tuple[tuple, str]] = []
    for sect in ("variables", "coefficients", "outputs"):
        block = data.get(sect)
        for n, v in block.items() if isinstance(block, dict) else ():
            if isinstance(v, dict):
                v, loc = v.get("expr"), (sect, n, "expr")
            else:
                loc = (sect, n)
            if isinstance(v, str):
                found.append((loc, v))
    states = data.get("states")
    for k, st in enumerate(states if isinstance(states, list) else []):
        for key in ("derivative", "trim"):
            if isinstance(st, dict) and isinstance(st.get(key), str):
                found.append((("states", k, key), st[key]))
    out = []
    for loc, text in found:
        try:
            parse(text)
        except ExprError as exc:
            lead = len(text) - len(text.lstrip())
            line, col = doc.value_where(loc, lead + exc.col)
            out.append(Issue(str(exc), doc.file, line, col, loc, exc.code))
    return out


def validate_engine_file(path: Path) -> list[Issue]:
    """Every problem of an engine file: schema, sources, and (through a neutral host aircraft
    that includes it) its tables and expressions, located in the engine file itself."""
    doc = load_yaml(path)
    try:
        spec = Engine.model_validate(doc.data)
    except ValidationError as exc:
        return _pydantic_issues(exc, doc)
    issues: list[Issue] = []
    _check_sources(spec, doc, issues)
    _check_polynomials(spec, doc, issues)
    if issues:
        return issues
    host = Aircraft.model_validate({
        "format_version": 1, "meta": {"name": "engine host", "references": [{"id": "host", "citation": "acdef"}]},
        "geometry": {"S": 1, "b": 1, "cbar": 1, "source": "host"},
        "mass": {"weight": 1, "Ix": 1, "Iy": 1, "Iz": 1, "xcg": 0, "xcg_ref": 0, "source": "host"},
        "controls": [{"name": "throttle", "symbol": "dth", "units": "nd", "min": 0, "max": 1, "source": "host"}],
        "coefficients": {c: "0" for c in ("CX", "CY", "CZ", "Cl", "Cm", "Cn")},
        "engines": [{"name": "engine", "file": str(Path(path).resolve()), "throttle": "throttle", "state": "power",
                     "source": "host"}],
        "trim": {"vt": 100}})
    try:
        Builder(host, Located({}, {}, "<engine host>"), Path(path).resolve().parent / "host.yaml").run()
    except ModelError as exc:
        return exc.issues
    return []


__all__ = ["load", "Built", "Builder", "StateInfo", "bundled_names", "bundled_dir", "resolve_path"]
