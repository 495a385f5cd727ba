"""DAVE-ML (AIAA S-119 ``DAVEfunc``) -> acdef aircraft (and engine) YAML.

``import_daveml([aero.dml, prop.dml, inertia.dml])`` reads one or more DAVEfunc files and
binds them into one acdef aircraft:

* ``variableDef``: a ``calculation`` becomes an acdef variable (MathML translated by
  :mod:`acdef.interop.daveml.mathml`), an ``initialValue`` with nothing else a constant, ``minValue`` /
  ``maxValue`` a ``clip()`` of the value, ``units``/``description``/``sign``/``symbol``/``alias``/
  ``axisSystem`` and the ``isState``-style flags go into ``units``/``description``.
* ``breakpointDef`` -> a ``breakpoints`` set; ``griddedTableDef`` (shared by reference),
  ``griddedTable`` and ``independentVarPts``/``dependentVarPts`` (inline) -> a ``table`` with inline
  data (first axis outermost, as DAVE-ML's "last breakpoint changes fastest").
* ``function`` -> a variable ``table(args)``.  Per ``independentVarRef``: ``min``/``max`` clip
  the argument; ``extrapolate`` ``neither`` (the default) -> axis ``clamp``, ``both`` -> ``linear``,
  ``min``/``max`` (one end only) -> ``linear`` with the other end clamped by a ``min()``/``max()``
  of the argument at the last/first breakpoint (exactly one-sided clamping, since multilinear
  interpolation treats each axis on its own).  ``interpolate`` ``linear`` (default); ``floor``,
  ``ceiling`` and ``discrete`` snap the argument to a breakpoint with ``piecewise()`` (floor: the
  largest breakpoint <= x, ceiling: the smallest >= x, discrete: the nearest, mid-points going up;
  the DAVE-ML reference text defines floor/ceiling both ways, these are the mathematical ones);
  ``quadraticSpline``/``cubicSpline`` are reported as not supported.
* ``ungriddedTableDef``/``ungriddedTable`` -> Delaunay triangulation of the points (SciPy, as the
  reference tools) and barycentric interpolation inside the convex hull, written as one
  ``piecewise()`` of the simplices' affine functions; outside the hull, the value of the nearest
  data point.  1-D point lists are sorted into a gridded table.
* ``reference``, ``provenance``/``documentRef`` -> ``meta.references`` and ``source`` ids.
* ``checkData``/``staticShot`` -> ``checks`` (inputs and outputs matched by ``signalName`` = the
  variable's ``name``, or by ``varID``; ``tol`` -> tolerance).  ``internalValues`` are checked too.

Binding a DAVEfunc into an aircraft (the mapping table)
-------------------------------------------------------
An acdef aircraft has states, controls, geometry, mass, coefficients and engines; a DAVEfunc has
inputs and outputs.  Variables are matched by their ``name`` (the AIAA S-119 standard names used by
NASA's DAVE-ML files; :data:`INPUTS`, :data:`OUTPUTS`) and converted by their ``units``:

=============================================  =============================================
DAVE-ML input (``name``, units)                  acdef
=============================================  =============================================
trueAirspeed (ft_s, f_s, m_s, kts)               ``vt``
angleOfAttack, angleOfSideslip (deg, rad)        ``alpha_deg``/``alpha``, ``beta_deg``/``beta``
bodyAngularRate_Roll/Pitch/Yaw (rad_s, deg_s)    ``p``, ``q``, ``r``
eulerAngle_Roll/Pitch/Yaw (rad, deg)             ``phi``, ``theta``, ``psi``
altitudeMSL, heightOfCgWrtRwy (ft, f, m)         ``h`` (flat Earth: runway at h = 0)
flatEarthPosition_X/_Y (ft, m)                   ``xe``, ``ye``
mach, dynamicPressure, airDensity                ``mach``, ``qbar``, ``rho`` (acdef's atmosphere)
vrsPositionOfCM / vrsPositionOfCm_X (pct, frac)  ``xcg`` (mass.xcg = its initialValue)
powerLeverAngle (pct), in a file with thrust     the engine's power-level state ``power``
elevator/aileron/rudderDeflection               controls elevator/de, aileron/da, rudder/dr
any other input                                  a control (name = DAVE-ML name, symbol = varID)
=============================================  =============================================

==================================================  ===========================================
DAVE-ML output (``name``)                             acdef
==================================================  ===========================================
aeroBodyForceCoefficient_X/_Y/_Z                      coefficients CX, CY, CZ
aeroBodyMomentCoefficient_Roll/_Pitch/_Yaw            coefficients Cl, Cm, Cn
totalCoefficientOfLift/_Drag (HL-20 file)             coefficients CL, CD
aeroAxialForceCoefficient, aeroNormalForceCoeff.      coefficients CA, CN
referenceWingArea/Span/Chord                          geometry S, b, cbar
totalMass (slug) or totalWeight (lbf)                 mass.weight (= mass * 32.174)
bodyMomentOfInertia_Roll/Pitch/Yaw, ..._ZX            mass Ix, Iy, Iz, Ixz
vrsPositionOfMrc_X (fracMAC)                          mass.xcg_ref
bodyPositionOfCmWrtMrc_X (ft, +forward)               mass.xcg_ref = xcg + value / cbar
bodyEngineAngularMomentum_X (slugft2_s)               mass.h_eng
thrustBodyForce_X (lbf)                               an engine's thrust (engine file)
thrust Y/Z forces and moments, products XY/YZ,        must be 0 (acdef: thrust on +x through the
c.g. Y/Z offsets                                      c.g., x-z plane of symmetry)
==================================================  ===========================================

Mass, geometry and trim data that no file gives are filled with placeholders, flagged in
``meta.notes`` and cited to a reference ``acdef_import_placeholder``; an ``overlay`` YAML
(deep-merged; lists of mappings merge by ``name``/``id``; key ``engine`` merges into the engine
file) supplies them.  A propulsion DAVEfunc is static: its thrust goes into an engine file whose
``command``/``power_dot`` are placeholders (``command = throttle`` in percent, a first-order lag)
unless the overlay gives them.

Files written by :mod:`acdef.interop.daveml.exporter` carry an ``acdef-binding: {json}`` line in
descriptions; it takes precedence over the table above and makes the round trip exact.
"""

from __future__ import annotations

import copy
import json
import keyword
import math
import re
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from acdef.compile.expr import FUNCS
from acdef.errors import Issue, ModelError
from acdef.interop.daveml import mathml as M
from acdef.interop.daveml.mathml import MathMLError, XNode, fmt

G0 = 32.174  # acdef.compile.eom.G0, ft/s^2
MARK = "acdef-binding:"
PLACEHOLDER_REF = "acdef_import_placeholder"

# -- the mapping table -------------------------------------------------------------------------

_SPEED = {"ft_s": 1.0, "f_s": 1.0, "ft/s": 1.0, "fps": 1.0, "ft/sec": 1.0, "m_s": 0.3048, "m/s": 0.3048,
          "kt": 1 / 1.6878098571011957, "kts": 1 / 1.6878098571011957, "knots": 1 / 1.6878098571011957}
_ANGLE = {"rad": 1.0, "deg": M.DEG}
_RATE = {"rad_s": 1.0, "rad/s": 1.0, "deg_s": M.DEG, "deg/s": M.DEG}
_LENGTH = {"ft": 1.0, "f": 1.0, "m": 0.3048}
_AREA = {"ft2": 1.0, "f2": 1.0, "ft^2": 1.0, "sqft": 1.0, "m2": 0.3048**2}
_ND = {"nd": 1.0, "": 1.0}
_CG = {"pct": 100.0, "%": 100.0, "percent": 100.0, "fracmac": 1.0, "nd": 1.0, "": 1.0}
_QBAR = {"lbf_ft2": 1.0, "psf": 1.0, "lbf/ft2": 1.0, "lb_ft2": 1.0}
_RHO = {"slug_ft3": 1.0, "slugs_ft3": 1.0, "slug/ft3": 1.0}
_MASS = {"slug": 1.0, "slugs": 1.0}
_WEIGHT = {"lbf": 1.0, "lb": 1.0}
_INERTIA = {"slugft2": 1.0, "slug_ft2": 1.0, "slugft^2": 1.0, "slug-ft2": 1.0}
_HENG = {"slugft2_s": 1.0, "slug_ft2_s": 1.0}
_FORCE = {"lbf": 1.0, "lb": 1.0}

#: DAVE-ML input name -> (acdef quantity, units table: DAVE-ML value = acdef value * factor)
INPUTS: dict[str, tuple[str, dict[str, float]]] = {
    "trueAirspeed": ("vt", _SPEED),
    "angleOfAttack": ("alpha", _ANGLE), "angleOfSideslip": ("beta", _ANGLE),
    "bodyAngularRate_Roll": ("p", _RATE), "bodyAngularRate_Pitch": ("q", _RATE), "bodyAngularRate_Yaw": ("r", _RATE),
    "eulerAngle_Roll": ("phi", _ANGLE), "eulerAngle_Pitch": ("theta", _ANGLE), "eulerAngle_Yaw": ("psi", _ANGLE),
    "altitudeMSL": ("h", _LENGTH), "heightOfCgWrtRwy": ("h", _LENGTH),
    "flatEarthPosition_X": ("xe", _LENGTH), "flatEarthPosition_Y": ("ye", _LENGTH),
    "mach": ("mach", _ND), "dynamicPressure": ("qbar", _QBAR), "airDensity": ("rho", _RHO),
    "vrsPositionOfCM": ("xcg", _CG), "vrsPositionOfCm_X": ("xcg", _CG), "vrsPositionOfMrc_X": ("xcg_ref", _CG),
}
#: standard control surfaces: DAVE-ML input name -> (control name, symbol)
CONTROLS = {"elevatorDeflection": ("elevator", "de"), "aileronDeflection": ("aileron", "da"),
            "rudderDeflection": ("rudder", "dr")}
POWER_INPUT = "powerLeverAngle"

_ZERO_THRUST = "acdef engines thrust along +x body through the c.g."
_ZERO_MASS = "acdef's mass model has only Ixz (an x-z plane of symmetry) and the c.g. on the body x axis"
#: DAVE-ML output name -> (kind, acdef field, units table or reason)
OUTPUTS: dict[str, tuple[str, str, Any]] = {
    "aeroBodyForceCoefficient_X": ("coef", "CX", _ND), "aeroBodyForceCoefficient_Y": ("coef", "CY", _ND),
    "aeroBodyForceCoefficient_Z": ("coef", "CZ", _ND), "aeroBodyMomentCoefficient_Roll": ("coef", "Cl", _ND),
    "aeroBodyMomentCoefficient_Pitch": ("coef", "Cm", _ND), "aeroBodyMomentCoefficient_Yaw": ("coef", "Cn", _ND),
    "totalCoefficientOfLift": ("coef", "CL", _ND), "totalCoefficientOfDrag": ("coef", "CD", _ND),
    "aeroAxialForceCoefficient": ("coef", "CA", _ND), "aeroNormalForceCoefficient": ("coef", "CN", _ND),
    "referenceWingArea": ("geometry", "S", _AREA), "referenceWingSpan": ("geometry", "b", _LENGTH),
    "referenceWingChord": ("geometry", "cbar", _LENGTH),
    "totalMass": ("mass", "mass", _MASS), "totalWeight": ("mass", "weight", _WEIGHT),
    "bodyMomentOfInertia_Roll": ("mass", "Ix", _INERTIA), "bodyMomentOfInertia_Pitch": ("mass", "Iy", _INERTIA),
    "bodyMomentOfInertia_Yaw": ("mass", "Iz", _INERTIA), "bodyProductOfInertia_ZX": ("mass", "Ixz", _INERTIA),
    "bodyProductOfInertia_XZ": ("mass", "Ixz", _INERTIA),
    "bodyProductOfInertia_XY": ("zero", "", _ZERO_MASS), "bodyProductOfInertia_YX": ("zero", "", _ZERO_MASS),
    "bodyProductOfInertia_YZ": ("zero", "", _ZERO_MASS), "bodyProductOfInertia_ZY": ("zero", "", _ZERO_MASS),
    "vrsPositionOfMrc_X": ("mass", "xcg_ref", _CG), "vrsPositionOfCM": ("mass", "xcg", _CG),
    "vrsPositionOfCm_X": ("mass", "xcg", _CG),
    "bodyPositionOfCmWrtMrc_X": ("cgoffset", "xcg_ref", _LENGTH),
    "bodyPositionOfCmWrtMrc_Y": ("zero", "", _ZERO_MASS), "bodyPositionOfCmWrtMrc_Z": ("zero", "", _ZERO_MASS),
    "bodyEngineAngularMomentum_X": ("mass", "h_eng", _HENG),
    "thrustBodyForce_X": ("thrust", "", _FORCE),
    "thrustBodyForce_Y": ("zero", "", _ZERO_THRUST), "thrustBodyForce_Z": ("zero", "", _ZERO_THRUST),
    "thrustBodyMoment_Roll": ("zero", "", _ZERO_THRUST), "thrustBodyMoment_Pitch": ("zero", "", _ZERO_THRUST),
    "thrustBodyMoment_Yaw": ("zero", "", _ZERO_THRUST),
}

COEFF_KEYS = ("CX", "CY", "CZ", "Cl", "Cm", "Cn", "CL", "CD", "CA", "CN")
_BUILTINS = ("vt", "alpha", "beta", "phi", "theta", "psi", "p", "q", "r", "xe", "ye", "h", "qbar", "mach", "rho",
             "alpha_deg", "beta_deg", "b2v", "cq2v", "phat", "qhat", "rhat", "u", "v", "w", "theta_used", "g", "pi",
             "S", "b", "cbar", "weight", "mass", "Ix", "Iy", "Iz", "Ixz", "xcg", "xcg_ref", "h_eng", "thrust")
RESERVED = set(keyword.kwlist) | set(FUNCS) | set(_BUILTINS) | {
    "throttle", "power", "command", "nan", "inf", "True", "False", "None"}

_DEFAULT_MASS = {"weight": 20000.0, "Ix": 10000.0, "Iy": 50000.0, "Iz": 60000.0, "Ixz": 0.0}
_DEFAULT_GEOMETRY = {"S": 300.0, "b": 30.0, "cbar": 10.0}


# -- parsed DAVEfunc -------------------------------------------------------------------------

@dataclass
class DRef:
    refID: str
    author: str
    title: str
    accession: str
    date: str
    href: str
    description: str
    node: XNode


@dataclass
class DVar:
    varID: str
    name: str
    units: str
    node: XNode
    description: str = ""
    initial: float | None = None
    vmin: float | None = None
    vmax: float | None = None
    is_input: bool = False
    is_output: bool = False
    flags: list[str] = field(default_factory=list)
    calc: XNode | None = None  # the <math> element
    marker: dict = field(default_factory=dict)
    refs: list[str] = field(default_factory=list)
    extra: str = ""  # attributes kept as text (sign, symbol, ...)


@dataclass
class DGrid:
    key: str  # gtID, or a generated key for inline tables
    name: str
    axes: list[tuple[str | None, np.ndarray]]  # (bpID or None, values)
    data: np.ndarray
    node: XNode
    description: str = ""
    refs: list[str] = field(default_factory=list)
    units: str = ""


@dataclass
class DUngrid:
    key: str
    name: str
    points: np.ndarray  # (N, d + 1)
    node: XNode
    description: str = ""
    refs: list[str] = field(default_factory=list)


@dataclass
class DIndep:
    varID: str
    vmin: float | None
    vmax: float | None
    extrapolate: str
    interpolate: str
    node: XNode


@dataclass
class DFunc:
    name: str
    indeps: list[DIndep]
    dep: str
    table: DGrid | DUngrid
    node: XNode
    description: str = ""
    refs: list[str] = field(default_factory=list)


@dataclass
class DSignal:
    key: str  # signalName or varID
    by_id: bool
    value: float
    tol: float | None
    node: XNode


@dataclass
class DShot:
    name: str
    refID: str | None
    inputs: list[DSignal]
    internal: list[DSignal]
    outputs: list[DSignal]
    node: XNode
    description: str = ""


@dataclass
class DaveFile:
    path: Path
    tag: str
    root: XNode
    header_name: str = ""
    version: str = ""
    date: str = ""
    authors: list[str] = field(default_factory=list)
    description: str = ""
    mods: list[str] = field(default_factory=list)
    marker: dict = field(default_factory=dict)
    refs: dict[str, DRef] = field(default_factory=dict)
    vars: dict[str, DVar] = field(default_factory=dict)
    bps: dict[str, tuple[np.ndarray, str, XNode]] = field(default_factory=dict)
    gts: dict[str, DGrid] = field(default_factory=dict)
    uts: dict[str, DUngrid] = field(default_factory=dict)
    funcs: list[DFunc] = field(default_factory=list)
    shots: list[DShot] = field(default_factory=list)
    provs: dict[str, list[str]] = field(default_factory=dict)
    check_refs: list[str] = field(default_factory=list)


def _words(s: str) -> str:
    return " ".join(s.split())


def _numbers(text: str) -> list[float]:
    return [float(t) for t in re.split(r"[,\s]+", text.strip()) if t]


def split_marker(desc: str) -> tuple[str, dict]:
    """Split a description into its text and the ``acdef-binding: {json}`` line, if any."""
    i = desc.find(MARK)
    if i < 0:
        return desc, {}
    text, rest = desc[:i], desc[i + len(MARK):]
    try:
        return text.strip(), json.loads(rest.strip())
    except json.JSONDecodeError:
        return desc, {}


class _Parser:
    """DAVEfunc XML -> :class:`DaveFile`, collecting located issues."""

    def __init__(self, path: Path, tag: str, issues: list[Issue], skip: set[str]):
        self.path, self.tag, self.issues, self.skip = path, tag, issues, skip
        self.skipped: list[str] = []

    def err(self, node: XNode | None, msg: str, code: str = "daveml") -> None:
        line, col = (node.line, node.col) if node is not None else (0, 0)
        self.issues.append(Issue(msg, str(self.path), line, col, (), code))

    def unsupported(self, node: XNode, why: str) -> None:
        if node.tag in self.skip:
            self.skipped.append(f"{self.path.name}:{node.line}: <{node.tag}> dropped (--skip {node.tag})")
            return
        self.err(node, f"element <{node.tag}> is not supported because {why}", "unsupported")

    def expect(self, node: XNode, allowed: Iterable[str], why: dict[str, str] | None = None) -> None:
        allowed = set(allowed)
        for c in node.children:
            if c.tag in allowed:
                continue
            if why and c.tag in why:
                self.unsupported(c, why[c.tag])
            else:
                self.unsupported(c, f"it is not part of a DAVE-ML 2.0 <{node.tag}>")

    def num(self, node: XNode, attr: str) -> float | None:
        v = node.attrib.get(attr)
        if v is None or v.strip() == "":
            return None
        try:
            return float(v)
        except ValueError:
            self.err(node, f"<{node.tag} {attr}=\"{v}\">: not a number")
            return None

    def parse(self) -> DaveFile | None:
        try:
            root = M.parse_xml(self.path)
        except OSError as exc:
            self.err(None, f"cannot read file: {exc.strerror}", "io")
            return None
        except M.XMLSyntaxError as exc:
            self.issues.append(Issue(str(exc), str(self.path), exc.line, exc.col, (), "xml_syntax"))
            return None
        if root.tag != "DAVEfunc":
            self.err(root, f"root element is <{root.tag}>, not <DAVEfunc> (only DAVEfunc models can be imported)",
                     "not_davefunc")
            return None
        f = DaveFile(self.path, self.tag, root)
        unc = "acdef models are deterministic (no uncertainty model)"
        self.expect(root, ("fileHeader", "variableDef", "breakpointDef", "griddedTableDef", "ungriddedTableDef",
                           "function", "checkData"))
        for n in root.iter():  # provenances anywhere may be referenced by provID
            if n.tag == "provenance" and n.attrib.get("provID"):
                f.provs[n.attrib["provID"]] = [d.attrib.get("refID") or d.attrib.get("docID", "")
                                               for d in n.findall("documentRef")]
        hdr = root.find("fileHeader")
        if hdr is None:
            self.err(root, "missing <fileHeader>")
        else:
            self.header(f, hdr)
        for v in root.findall("variableDef"):
            dv = self.variable(f, v, unc)
            if dv is None:
                continue
            if dv.varID in f.vars:
                self.err(v, f"varID '{dv.varID}' is defined twice (first at line {f.vars[dv.varID].node.line})")
                continue
            f.vars[dv.varID] = dv
        for b in root.findall("breakpointDef"):
            self.expect(b, ("description", "bpVals"))
            bid = b.attrib.get("bpID", "")
            vals = b.find("bpVals")
            if vals is None or not bid:
                self.err(b, "<breakpointDef> needs a bpID and <bpVals>")
                continue
            try:
                arr = np.asarray(_numbers(vals.itertext()), dtype=float)
            except ValueError:
                self.err(vals, f"breakpointDef '{bid}': <bpVals> holds something that is not a number")
                continue
            self.check_bps(b, bid, arr)
            f.bps[bid] = (arr, b.attrib.get("units", ""), b)
        for g in root.findall("griddedTableDef"):
            gt = self.gridded(f, g, g.attrib.get("gtID", ""), unc)
            if gt is not None:
                f.gts[gt.key] = gt
        for u in root.findall("ungriddedTableDef"):
            ut = self.ungridded(f, u, u.attrib.get("utID", ""), unc)
            if ut is not None:
                f.uts[ut.key] = ut
        for k, fn in enumerate(root.findall("function")):
            df = self.function(f, fn, k, unc)
            if df is not None:
                f.funcs.append(df)
        cd = root.find("checkData")
        if cd is not None:
            self.expect(cd, ("provenance", "provenanceRef", "staticShot"))
            f.check_refs = self.prov_refs(f, cd)
            for s in cd.findall("staticShot"):
                shot = self.shot(f, s)
                if shot is not None:
                    f.shots.append(shot)
        return f

    def check_bps(self, node: XNode, what: str, arr: np.ndarray) -> None:
        if len(arr) < 1:
            self.err(node, f"{what}: no breakpoints")
        elif not np.all(np.diff(arr) > 0):
            j = int(np.argmin(np.diff(arr) > 0))
            self.err(node, f"{what}: breakpoints must be strictly increasing ({arr[j]:g} then {arr[j + 1]:g})")

    def header(self, f: DaveFile, h: XNode) -> None:
        self.expect(h, ("author", "creationDate", "fileCreationDate", "fileVersion", "description", "reference",
                        "modificationRecord", "provenance"))
        f.header_name = _words(h.attrib.get("name", ""))
        f.authors = [self.author(a) for a in h.findall("author")]
        for tag in ("creationDate", "fileCreationDate"):
            d = h.find(tag)
            if d is not None:
                f.date = d.attrib.get("date", "")
        v = h.find("fileVersion")
        f.version = _words(v.itertext()) if v is not None else ""
        d = h.find("description")
        if d is not None:
            f.description, f.marker = split_marker(d.itertext())
            f.description = _words(f.description)
        for r in h.findall("reference"):
            self.expect(r, ("description",))
            rid = r.attrib.get("refID", "")
            dd = r.find("description")
            f.refs[rid] = DRef(rid, _words(r.attrib.get("author", "")), _words(r.attrib.get("title", "")),
                               _words(r.attrib.get("accession", "")), r.attrib.get("date", ""),
                               r.attrib.get("href", ""), _words(dd.itertext()) if dd is not None else "", r)
        for m in h.findall("modificationRecord"):
            dd = m.find("description")
            who = ", ".join(self.author(a) for a in m.findall("author"))
            f.mods.append(f"{m.attrib.get('modID', '')} ({m.attrib.get('date', '')}, {who}): "
                          + (_words(dd.itertext()) if dd is not None else ""))

    @staticmethod
    def author(a: XNode) -> str:
        s = a.attrib.get("name", "")
        if a.attrib.get("org"):
            s += f" ({a.attrib['org']})"
        return s

    def prov_refs(self, f: DaveFile, node: XNode) -> list[str]:
        p = node.find("provenance")
        if p is not None:
            return [d.attrib.get("refID") or d.attrib.get("docID", "") for d in p.findall("documentRef")]
        pr = node.find("provenanceRef")
        if pr is not None:
            pid = pr.attrib.get("provID", "")
            if pid not in f.provs:
                self.err(pr, f"provenanceRef '{pid}' names no <provenance provID=...>")
                return []
            return f.provs[pid]
        return []

    def variable(self, f: DaveFile, v: XNode, unc: str) -> DVar | None:
        self.expect(v, ("description", "provenance", "provenanceRef", "calculation", "isInput", "isControl",
                        "isDisturbance", "isState", "isStateDeriv", "isOutput", "isStdAIAA"),
                    {"uncertainty": unc})
        vid = v.attrib.get("varID", "")
        if not vid:
            self.err(v, "<variableDef> without a varID")
            return None
        d = v.find("description")
        desc, marker = split_marker(d.itertext() if d is not None else "")
        dv = DVar(vid, _words(v.attrib.get("name", vid)), v.attrib.get("units", "").strip(), v,
                  _words(desc), marker=marker)
        dv.initial = self.num(v, "initialValue")
        dv.vmin, dv.vmax = self.num(v, "minValue"), self.num(v, "maxValue")
        dv.is_input = any(v.find(t) is not None for t in ("isInput", "isControl", "isDisturbance"))
        dv.is_output = v.find("isOutput") is not None
        dv.flags = [t for t in ("isControl", "isDisturbance", "isState", "isStateDeriv", "isStdAIAA")
                    if v.find(t) is not None]
        extra = [f"{a} {v.attrib[a]!r}" for a in ("sign", "symbol", "alias", "axisSystem") if v.attrib.get(a)]
        dv.extra = "; ".join(extra)
        dv.refs = self.prov_refs(f, v)
        c = v.find("calculation")
        if c is not None:
            m = c.find("math")
            if m is None or len(c.children) != 1:
                self.err(c, "<calculation> must hold exactly one <math> element")
            else:
                dv.calc = m
        return dv

    def gridded(self, f: DaveFile, g: XNode, key: str, unc: str) -> DGrid | None:
        self.expect(g, ("description", "provenance", "provenanceRef", "breakpointRefs", "dataTable"),
                    {"uncertainty": unc, "confidenceBound": unc})
        if not key:
            self.err(g, f"<{g.tag}> without a gtID")
            return None
        br, dt = g.find("breakpointRefs"), g.find("dataTable")
        if br is None or dt is None:
            self.err(g, f"<{g.tag}> needs <breakpointRefs> and <dataTable>")
            return None
        axes = []
        for r in br.findall("bpRef"):
            bid = r.attrib.get("bpID", "")
            if bid not in f.bps:
                self.err(r, f"bpRef '{bid}' names no <breakpointDef>")
                return None
            axes.append((bid, f.bps[bid][0]))
        try:
            data = np.asarray(_numbers(dt.itertext()), dtype=float)
        except ValueError:
            self.err(dt, f"table '{key}': <dataTable> holds something that is not a number")
            return None
        want = int(np.prod([len(a) for _, a in axes]))
        if data.size != want:
            dims = " x ".join(str(len(a)) for _, a in axes)
            self.err(dt, f"table '{key}' has {data.size} values but its breakpoints ({dims}) need {want}")
            return None
        d = g.find("description")
        return DGrid(key, g.attrib.get("name", key), axes, data, g, _words(d.itertext()) if d is not None else "",
                     self.prov_refs(f, g), g.attrib.get("units", ""))

    def ungridded(self, f: DaveFile, u: XNode, key: str, unc: str) -> DUngrid | None:
        self.expect(u, ("description", "provenance", "provenanceRef", "dataPoint"),
                    {"uncertainty": unc, "confidenceBound": unc})
        if not key:
            self.err(u, f"<{u.tag}> without a utID")
            return None
        rows = []
        for p in u.findall("dataPoint"):
            try:
                rows.append(_numbers(p.itertext()))
            except ValueError:
                self.err(p, f"ungridded table '{key}': a <dataPoint> holds something that is not a number")
                return None
        if not rows or len({len(r) for r in rows}) != 1 or len(rows[0]) < 2:
            self.err(u, f"ungridded table '{key}': every <dataPoint> needs the same number (>= 2) of values")
            return None
        d = u.find("description")
        return DUngrid(key, u.attrib.get("name", key), np.asarray(rows, dtype=float), u,
                       _words(d.itertext()) if d is not None else "", self.prov_refs(f, u))

    def function(self, f: DaveFile, fn: XNode, k: int, unc: str) -> DFunc | None:
        self.expect(fn, ("description", "provenance", "provenanceRef", "independentVarPts", "dependentVarPts",
                         "independentVarRef", "dependentVarRef", "functionDefn"))
        name = fn.attrib.get("name", f"function{k + 1}")
        d = fn.find("description")
        desc = _words(d.itertext()) if d is not None else ""
        refs = self.prov_refs(f, fn)
        indeps: list[DIndep] = []
        pts = fn.findall("independentVarPts")
        if pts:  # simple gridded function: breakpoints and values inline
            dep = fn.find("dependentVarPts")
            if dep is None:
                self.err(fn, f"function '{name}': <independentVarPts> without <dependentVarPts>")
                return None
            axes = []
            for p in pts:
                try:
                    arr = np.asarray(_numbers(p.itertext()), dtype=float)
                except ValueError:
                    self.err(p, f"function '{name}': <independentVarPts> holds something that is not a number")
                    return None
                self.check_bps(p, f"function '{name}'", arr)
                axes.append((None, arr))
                indeps.append(self.indep(p))
            try:
                data = np.asarray(_numbers(dep.itertext()), dtype=float)
            except ValueError:
                self.err(dep, f"function '{name}': <dependentVarPts> holds something that is not a number")
                return None
            want = int(np.prod([len(a) for _, a in axes]))
            if data.size != want:
                self.err(dep, f"function '{name}' has {data.size} values but its breakpoints need {want}")
                return None
            tab: DGrid | DUngrid = DGrid(f"fn{k + 1}", name, axes, data, fn, "", refs)
            depvar = dep.attrib.get("varID", "")
        else:
            indeps = [self.indep(r) for r in fn.findall("independentVarRef")]
            dr, fd = fn.find("dependentVarRef"), fn.find("functionDefn")
            if not indeps or dr is None or fd is None:
                self.err(fn, f"function '{name}' needs <independentVarRef>s, a <dependentVarRef> and a"
                             " <functionDefn> (or <independentVarPts>/<dependentVarPts>)")
                return None
            depvar = dr.attrib.get("varID", "")
            if len(fd.children) != 1:
                self.err(fd, f"function '{name}': <functionDefn> must hold exactly one table")
                return None
            t = fd.children[0]
            tab = None
            if t.tag == "griddedTableRef":
                tab = f.gts.get(t.attrib.get("gtID", ""))
                if tab is None:
                    self.err(t, f"griddedTableRef '{t.attrib.get('gtID', '')}' names no <griddedTableDef>")
                    return None
            elif t.tag in ("griddedTableDef", "griddedTable"):
                key = t.attrib.get("gtID") or f"{fd.attrib.get('name') or name}"
                tab = self.gridded(f, t, key, unc)
                if tab is not None and not tab.refs:
                    tab.refs = refs
            elif t.tag == "ungriddedTableRef":
                tab = f.uts.get(t.attrib.get("utID", ""))
                if tab is None:
                    self.err(t, f"ungriddedTableRef '{t.attrib.get('utID', '')}' names no <ungriddedTableDef>")
                    return None
            elif t.tag in ("ungriddedTableDef", "ungriddedTable"):
                key = t.attrib.get("utID") or f"{fd.attrib.get('name') or name}"
                tab = self.ungridded(f, t, key, unc)
                if tab is not None and not tab.refs:
                    tab.refs = refs
            else:
                self.unsupported(t, "it is not a DAVE-ML 2.0 table")
            if tab is None:
                return None
            nd = len(tab.axes) if isinstance(tab, DGrid) else tab.points.shape[1] - 1
            if nd != len(indeps):
                self.err(fn, f"function '{name}' has {len(indeps)} independent variables but its table has"
                             f" {nd} dimensions")
                return None
        for i in indeps:
            if i.interpolate in ("quadraticSpline", "cubicSpline"):
                self.err(i.node, f"interpolate=\"{i.interpolate}\" (function '{name}') is not supported because acdef"
                                 " tables interpolate multilinearly only", "unsupported")
                return None
        return DFunc(name, indeps, depvar, tab, fn, desc, refs)

    def indep(self, r: XNode) -> DIndep:
        ex = r.attrib.get("extrapolate", "neither")
        it = r.attrib.get("interpolate", "linear")
        if ex not in ("neither", "min", "max", "both"):
            self.err(r, f"extrapolate=\"{ex}\" is not one of neither, min, max, both")
            ex = "neither"
        if it not in ("discrete", "floor", "ceiling", "linear", "quadraticSpline", "cubicSpline"):
            self.err(r, f"interpolate=\"{it}\" is not a DAVE-ML interpolation")
            it = "linear"
        return DIndep(r.attrib.get("varID", ""), self.num(r, "min"), self.num(r, "max"), ex, it, r)

    def shot(self, f: DaveFile, s: XNode) -> DShot | None:
        self.expect(s, ("description", "provenance", "provenanceRef", "checkInputs", "internalValues",
                        "checkOutputs"))
        d = s.find("description")

        def sigs(tag: str) -> list[DSignal]:
            blk = s.find(tag)
            out = []
            if blk is None:
                return out
            for g in blk.findall("signal"):
                nm, vid = g.find("signalName"), g.find("varID") or g.find("signalID")
                if vid is None:
                    vid = g.find("signalID")
                val, tol = g.find("signalValue"), g.find("tol")
                if (nm is None and vid is None) or val is None:
                    self.err(g, "<signal> needs a signalName (or varID) and a signalValue")
                    continue
                try:
                    value = float(val.itertext())
                    tv = float(tol.itertext()) if tol is not None else None
                except ValueError:
                    self.err(g, "<signal>: signalValue/tol is not a number")
                    continue
                key = (nm if nm is not None else vid).itertext().strip()
                out.append(DSignal(key, nm is None, value, tv, g))
            return out

        refs = self.prov_refs(f, s)
        rid = s.attrib.get("refID") or (refs[0] if refs else None)
        return DShot(s.attrib.get("name", "shot"), rid, sigs("checkInputs"), sigs("internalValues"),
                     sigs("checkOutputs"), s, _words(d.itertext()) if d is not None else "")


# -- binding ---------------------------------------------------------------------------------

def _sanitize(s: str) -> str:
    t = re.sub(r"[^A-Za-z0-9_]", "_", s.strip())
    if not t or not (t[0].isalpha() or t[0] == "_"):
        t = "v_" + t
    return t


def _factor(table: dict[str, float], units: str) -> float | None:
    u = units.strip()
    return table.get(u.lower().replace(" ", ""), table.get(u))


@dataclass
class Var:
    """One DAVE-ML variable as the binder sees it (``gid`` = 'file tag:varID')."""

    gid: str
    f: DaveFile
    d: DVar
    mark: dict = field(default_factory=dict)
    deps: set[str] = field(default_factory=set)
    role: str = "calc"
    # roles: input, builtin, coef, geometry, mass, cgoffset, zero, thrust, calc, table, const,
    #        command, power_dot, derivative, trim, output
    field: str = ""  # acdef quantity / coefficient / mass field / state name
    factor: float = 1.0  # DAVE-ML value = acdef value * factor
    name: str = ""  # acdef name when defined as a variable or constant
    func: DFunc | None = None
    control: dict | None = None
    engine: str = ""
    value: float | None = None


@dataclass
class DaveImport:
    """Result of an import: the aircraft (or ``None``) and engine documents, ready to dump."""

    aircraft: dict | None
    engines: dict[str, dict]
    notes: list[str]
    warnings: list[str]
    stats: dict
    placeholders: list[tuple[tuple, str]] = field(default_factory=list)
    failed_checks: list = field(default_factory=list)  # CheckResults that fail after import (write_import)


class Binder:
    """Binds parsed DAVEfunc files into acdef aircraft/engine documents (see the module docstring)."""

    def __init__(self, files: list[DaveFile], issues: list[Issue], internal: bool = True,
                 engine_path: dict[str, str] | str | None = None):
        self.files, self.issues, self.internal, self.engine_path = files, issues, internal, engine_path
        self.vars: dict[str, Var] = {}
        self.ids: dict[str, dict[str, str]] = {}  # tag -> varID -> gid
        self.notes: list[str] = []
        self.warnings: list[str] = []
        self.taken: set[str] = set()
        self.refs: dict[str, dict] = {}
        self.ref_ids: dict[tuple[str, str], str] = {}
        self.file_ref: dict[str, str] = {}
        self.tables: dict[tuple, str] = {}  # (tag, key, modes) -> acdef table name
        self.table_defs: dict[str, dict] = {}
        self.table_bps: dict[str, list[str]] = {}  # table -> breakpoint set names
        self.bpsets: dict[tuple[str, str], str] = {}
        self.bp_defs: dict[str, dict] = {}
        self.helpers: dict[str, dict] = {}  # extra variables (ungridded nearest-point)
        self.controls: list[Var] = []
        self.engines: dict[str, dict] = {}
        self.placeholders: list[tuple[tuple, str]] = []  # (what it is, text)
        self.marked = any(f.marker for f in files)

    # -- small helpers --
    def err(self, f: DaveFile, node: XNode | None, msg: str, code: str = "daveml") -> None:
        line, col = (node.line, node.col) if node is not None else (0, 0)
        self.issues.append(Issue(msg, str(f.path), line, col, (), code))

    def claim(self, *cands: str) -> str:
        cands = tuple(c for c in cands if c)
        for c in cands:
            if c.isidentifier() and c not in RESERVED and c not in self.taken:
                self.taken.add(c)
                return c
        base = cands[0] if cands and cands[0].isidentifier() else "v"
        k, c = 2, base + "_"
        while c in self.taken or c in RESERVED:
            c, k = f"{base}_{k}", k + 1
        self.taken.add(c)
        return c

    def lookup(self, f: DaveFile, vid: str) -> Var | None:
        gid = self.ids.get(f.tag, {}).get(vid)
        return self.vars.get(gid) if gid else None

    # -- references and sources --
    def references(self) -> None:
        multi = len(self.files) > 1
        for f in self.files:
            if f.marker.get("references"):  # written by acdef: its own reference list, ids kept
                for r in f.marker["references"]:
                    if r["id"] not in self.refs:
                        self.refs[r["id"]] = {k: r[k] for k in ("id", "citation", "url") if k in r}
                    self.ref_ids[(f.tag, r.get("xml", r["id"]))] = r["id"]
                for rid in f.refs:
                    self.ref_ids.setdefault((f.tag, rid), rid)
                self.file_ref[f.tag] = f.marker["references"][0]["id"]
                continue
            fid = self._new_ref(_sanitize(f.tag))
            parts = [f'"{f.header_name or f.path.name}", DAVE-ML (AIAA S-119 DAVEfunc) model']
            if f.authors:
                parts.append("; ".join(f.authors))
            if f.version:
                parts.append(f'fileVersion "{f.version}"')
            if f.date:
                parts.append(f"created {f.date}")
            parts.append(f"file {f.path.name}")
            self.refs[fid] = {"id": fid, "citation": ", ".join(parts) + "."}
            self.file_ref[f.tag] = fid
            for rid, r in f.refs.items():
                aid = self._new_ref(_sanitize(f"{f.tag}_{rid}" if multi else rid))
                self.ref_ids[(f.tag, rid)] = aid
                bits = [r.author, f'"{r.title}"' if r.title else "", r.accession, r.date]
                cit = ", ".join(b for b in bits if b) or rid
                if r.description:
                    cit += f". {r.description}"
                ref = {"id": aid, "citation": cit}
                if r.href:
                    ref["url"] = r.href
                self.refs[aid] = ref

    def _new_ref(self, rid: str) -> str:
        c, k = rid, 2
        while c in self.refs:
            c, k = f"{rid}_{k}", k + 1
        self.refs[c] = {"id": c, "citation": c}
        return c

    def source(self, f: DaveFile, refs: list[str], node: XNode | None = None) -> str:
        for r in refs:
            if (f.tag, r) in self.ref_ids:
                return self.ref_ids[(f.tag, r)]
            if r in self.refs and self.marked:
                return r
            if r:
                self.err(f, node, f"documentRef '{r}' names no <reference refID=...> in the file header")
        return self.file_ref[f.tag]

    def placeholder(self, what: str, key: tuple = ()) -> str:
        if PLACEHOLDER_REF not in self.refs:
            self.refs[PLACEHOLDER_REF] = {
                "id": PLACEHOLDER_REF,
                "citation": "Placeholder values inserted by acdef import-daveml because no imported DAVE-ML file"
                            " gives them; replace them (an --overlay file) before using the model."}
        self.placeholders.append((key or ("note", what), what))
        return PLACEHOLDER_REF

    # -- classification --
    def classify(self) -> None:
        for f in self.files:
            ids = self.ids.setdefault(f.tag, {})
            fn_out: dict[str, DFunc] = {}
            for fn in f.funcs:
                if fn.dep in fn_out:
                    self.err(f, fn.node, f"variable '{fn.dep}' is the output of two functions ('{fn_out[fn.dep].name}'"
                                         f" and '{fn.name}')")
                    continue
                fn_out[fn.dep] = fn
            has_thrust = any(OUTPUTS.get(x.name, ("",))[0] == "thrust" and not x.marker for x in f.vars.values())
            for vid, d in f.vars.items():
                v = Var(f"{f.tag}:{vid}", f, d, mark=d.marker)
                self.vars[v.gid] = v
                ids[vid] = v.gid
                v.func = fn_out.get(vid)
                if v.func is not None and d.calc is not None:
                    self.err(f, d.node, f"variable '{vid}' has a calculation and is also the output of function"
                                        f" '{v.func.name}'")
                if d.marker.get("role"):
                    self.classify_marked(v)
                    continue
                defined = d.calc is not None or v.func is not None
                if d.is_input and defined:
                    self.err(f, d.node, f"variable '{vid}' is marked as an input but also has a"
                                        f" {'calculation' if d.calc is not None else 'function'}")
                if d.is_input or (not defined and d.initial is None):
                    if not d.is_input:
                        self.notes.append(f"{f.path.name}: '{vid}' has no calculation, function or initialValue;"
                                          " taken as an input (DAVE-ML 1.x convention)")
                    self.classify_input(v, has_thrust)
                    continue
                ob = OUTPUTS.get(d.name)
                if ob is not None:
                    kind, fld, tab = ob
                    v.role, v.field = kind, fld
                    if kind != "zero":
                        fac = _factor(tab, d.units)
                        if fac is None:
                            self.err(f, d.node, f"variable '{vid}' ({d.name}) has units '{d.units}'; acdef takes"
                                                f" {', '.join(sorted(k for k in tab if k))}")
                            fac = 1.0
                        v.factor = fac
                    if kind == "thrust":
                        e = self.engine_for(f)
                        v.engine = e
                        self.engines[e]["thrust"] = v.gid
                    continue
                v.role = "table" if v.func is not None else ("calc" if d.calc is not None else "const")
            for fn in f.funcs:
                if self.lookup(f, fn.dep) is None:
                    self.err(f, fn.node, f"function '{fn.name}': dependentVarRef '{fn.dep}' names no <variableDef>")
                for i in fn.indeps:
                    if self.lookup(f, i.varID) is None:
                        self.err(f, i.node, f"function '{fn.name}': independent variable '{i.varID}' names no"
                                            " <variableDef>")

    def engine_for(self, f: DaveFile) -> str:
        for e, info in self.engines.items():
            if info["file"] is f:
                return e
        e = "main" if not self.engines else f"engine{len(self.engines) + 1}"
        st = "power" if not self.engines else f"power{len(self.engines) + 1}"
        self.engines[e] = {"file": f, "state": st, "throttle": None, "scale": 1.0, "source": self.file_ref[f.tag],
                           "marked": False}
        self.taken.add(st)
        return e

    def classify_marked(self, v: Var) -> None:
        mk, role = v.mark, v.mark["role"]
        if role == "state":
            v.role, v.field = "input", mk["name"]
        elif role == "engine-state":
            v.role, v.field, v.engine = "input", mk["name"], mk["engine"]
        elif role == "control":
            v.role, v.field = "input", mk["name"]
            v.control = {k: mk[k] for k in ("name", "symbol", "units", "min", "max", "trim_guess", "axis",
                                            "description", "source") if mk.get(k) is not None}
        elif role == "builtin":
            v.role, v.field = "builtin", mk["name"]
        elif role in ("geometry", "mass"):
            v.role, v.field = role, mk["field"]
        elif role == "coef":
            v.role, v.field = "coef", mk["name"]
        elif role == "engine-thrust":
            v.role, v.engine = "thrust", mk["engine"]
            self.engines[mk["engine"]] = self.engines.get(mk["engine"], {}) | {
                "file": v.f, "thrust": v.gid, "state": mk.get("state", "power"), "throttle": mk.get("throttle"),
                "scale": mk.get("scale", 1.0), "source": mk.get("source"), "marked": True, "meta": mk.get("meta"),
                "power_units": mk.get("power_units", "percent")}
        elif role in ("engine-command", "engine-power-dot"):
            v.role, v.engine = ("command" if role == "engine-command" else "power_dot"), mk["engine"]
            self.engines.setdefault(mk["engine"], {})[v.role] = v.gid
        elif role in ("derivative", "trim"):
            v.role, v.field = role, mk["state"]
        elif role == "constant":
            v.role, v.engine = "const", mk.get("engine", "")
        elif role in ("variable", "output"):
            v.role = "output" if role == "output" else ("table" if v.func is not None else "calc")
            v.engine = mk.get("engine", "")
        else:
            self.err(v.f, v.d.node, f"unknown {MARK} role '{role}'")

    def classify_input(self, v: Var, has_thrust: bool) -> None:
        d, f = v.d, v.f
        v.role = "input"
        b = INPUTS.get(d.name)
        if b is not None:
            q, tab = b
            fac = _factor(tab, d.units)
            if fac is None:
                self.err(f, d.node, f"input '{d.varID}' ({d.name}) has units '{d.units}'; acdef takes"
                                    f" {', '.join(sorted(k for k in tab if k))}")
                fac = 1.0
            v.field, v.factor = q, fac
            return
        if d.name == POWER_INPUT and has_thrust:
            if _factor({"pct": 1.0, "%": 1.0, "percent": 1.0}, d.units) is None:
                self.err(f, d.node, f"power input '{d.varID}' has units '{d.units}'; an acdef engine's power"
                                    " level is in percent (pct)")
            e = self.engine_for(f)
            v.engine, v.field = e, self.engines[e]["state"]
            self.engines[e]["power_gid"] = v.gid
            return
        v.field = "__control__"

    # -- names --
    def name_all(self) -> None:
        # coefficient names are names in acdef expressions: those this aircraft has are taken
        self.taken |= {v.field for v in self.vars.values() if v.role == "coef"}
        for v in self.vars.values():  # names an acdef-written file fixes
            if v.control is not None:
                self.taken.update({v.control["name"], v.control.get("symbol", v.control["name"])})
            if v.role == "input" and v.mark.get("role") in ("state", "engine-state"):
                self.taken.add(v.field)
            if v.role == "thrust" and v.mark:
                self.taken.add(self.engines[v.engine]["state"])
        for v in self.vars.values():
            if v.role == "input" and v.field == "__control__":
                d = v.d
                std = CONTROLS.get(d.name)
                if std:
                    name, sym = self.claim(std[0], _sanitize(d.name)), self.claim(std[1], _sanitize(d.varID))
                else:
                    name = self.claim(_sanitize(d.name), _sanitize(d.varID))
                    sym = self.claim(_sanitize(d.varID)) if _sanitize(d.varID) not in (name,) else name
                v.control = {"name": name, "symbol": sym, "units": d.units or "nd"}
                v.field = name
            if v.control is not None:
                self.controls.append(v)
        for v in self.vars.values():
            mk = v.mark
            pref = mk.get("name") if mk.get("role") in ("variable", "output", "constant") else None
            if v.role == "input":
                if v.d.vmin is None and v.d.vmax is None and self.input_expr(v).isidentifier():
                    continue  # referenced directly as the acdef quantity
                v.name = self.claim(_sanitize(v.d.varID), _sanitize(v.d.name))
            elif v.role in ("builtin", "coef") or v.role in ("geometry", "mass") and mk:
                continue
            else:
                v.name = self.claim(pref, _sanitize(v.d.varID), _sanitize(v.d.name))

    # -- expressions --
    def ref(self, v: Var, scope: str) -> str:
        """How an expression in ``scope`` ('' = aircraft, else an engine name) refers to ``v``."""
        r = v.role
        if r == "input":
            return v.name or self.input_expr(v)
        if r in ("builtin", "coef"):
            return v.field
        if r in ("geometry", "mass") and (v.mark or self.pure_const(v)):
            return v.field
        if r == "thrust":
            return v.name if scope == v.engine else f"thrust_{v.engine}"
        if r == "command" and scope == v.engine:
            return "command"
        return v.name

    @staticmethod
    def pure_const(v: Var) -> bool:
        return (v.d.calc is None and v.func is None and v.d.initial is not None and v.factor == 1.0
                and v.d.vmin is None and v.d.vmax is None)

    def input_expr(self, v: Var) -> str:
        if v.control is not None:
            return v.control.get("symbol") or v.control["name"]
        q, fac = v.field, v.factor
        if fac == 1.0:
            return q
        if fac == M.DEG and q in ("alpha", "beta"):
            return f"{q}_deg"
        if fac == M.DEG:
            return f"deg({q})"
        return f"{q} * {fmt(fac)}"

    def definition(self, v: Var, scope: str) -> tuple[str, set[str]]:
        """The defining expression of ``v`` in ``scope`` and what it uses (gids, 'T:table', 'X:helper')."""
        deps: set[str] = set()
        d, f = v.d, v.f

        def name(vid: str, node: XNode) -> str:
            w = self.lookup(f, vid)
            if w is None:
                raise MathMLError(f"<ci>{vid}</ci> names no <variableDef> in this file", node)
            deps.add(w.gid)
            return self.ref(w, scope)

        try:
            if v.role == "input":
                text = self.input_expr(v)
            elif d.calc is not None:
                text = M.ExprWriter(name).math(d.calc)
            elif v.func is not None:
                text = self.table_call(v, scope, deps)
            elif v.role in ("geometry", "mass") and self.pure_const(v) and not v.mark:
                text = v.field  # the check output reads the acdef geometry/mass
            elif d.initial is not None:
                text = fmt(d.initial)
            else:
                self.err(f, d.node, f"variable '{d.varID}' has no value (no calculation, function or initialValue)")
                return "0.0", deps
        except MathMLError as exc:
            msg = str(exc)
            self.err(f, exc.node or d.node, msg, "unsupported" if "not supported" in msg else "mathml")
            return "0.0", deps
        return self.limit(text, d), deps

    @staticmethod
    def limit(text: str, d: DVar) -> str:
        if d.vmin is not None and d.vmax is not None:
            return f"clip({text}, {fmt(d.vmin)}, {fmt(d.vmax)})"
        if d.vmin is not None:
            return f"max({text}, {fmt(d.vmin)})"
        if d.vmax is not None:
            return f"min({text}, {fmt(d.vmax)})"
        return text

    # -- tables --
    def table_call(self, v: Var, scope: str, deps: set[str]) -> str:
        fn, f = v.func, v.f
        args = []
        for i in fn.indeps:
            iv = self.lookup(f, i.varID)
            if iv is None:
                return "0.0"
            deps.add(iv.gid)
            args.append(self.ref(iv, scope))
        if isinstance(fn.table, DUngrid):
            return self.ungridded_call(v, fn, args, deps)
        return self.gridded_call(f, fn, fn.table, args, deps)

    def gridded_call(self, f: DaveFile, fn: DFunc, t: DGrid, args: list[str], deps: set[str]) -> str:
        modes, out = [], []
        for i, (bid, bp), a in zip(fn.indeps, t.axes, args):
            lo_ex, hi_ex = i.extrapolate in ("min", "both"), i.extrapolate in ("max", "both")
            lo, hi = i.vmin, i.vmax
            if lo is not None and hi is not None and lo > hi:
                self.err(f, i.node, f"independentVarRef '{i.varID}': min {lo:g} > max {hi:g}")
            if len(bp) < 2:
                self.err(f, i.node, f"function '{fn.name}': an acdef table axis needs at least 2 breakpoints")
            # a clip the clamped table makes anyway is left out
            need_lo = lo is not None and (lo_ex or lo > bp[0])
            need_hi = hi is not None and (hi_ex or hi < bp[-1])
            mode = "linear" if (lo_ex or hi_ex) else "clamp"
            if mode == "linear" and not lo_ex and not need_lo:  # one-sided: clamp the other end
                lo, need_lo = float(bp[0]), True
            if mode == "linear" and not hi_ex and not need_hi:
                hi, need_hi = float(bp[-1]), True
            if need_lo and need_hi:
                a = f"clip({a}, {fmt(lo)}, {fmt(hi)})"
            elif need_lo:
                a = f"max({a}, {fmt(lo)})"
            elif need_hi:
                a = f"min({a}, {fmt(hi)})"
            if i.interpolate in ("floor", "ceiling", "discrete"):
                a = self.snap(a, bp, i.interpolate)
            modes.append(mode)
            out.append(a)
        tname = self.table_name(f, t, tuple(modes), fn)
        deps.add("T:" + tname)
        return f"{tname}({', '.join(out)})"

    @staticmethod
    def snap(a: str, bp: np.ndarray, how: str) -> str:
        parts = []
        for k in range(len(bp) - 1):
            if how == "floor":
                parts += [f"{a} < {fmt(bp[k + 1])}", fmt(bp[k])]
            elif how == "ceiling":
                parts += [f"{a} <= {fmt(bp[k])}", fmt(bp[k])]
            else:
                parts += [f"{a} < {fmt(0.5 * (bp[k] + bp[k + 1]))}", fmt(bp[k])]
        parts.append(fmt(bp[-1]))
        return f"piecewise({', '.join(parts)})" if len(bp) > 1 else fmt(bp[0])

    def table_name(self, f: DaveFile, t: DGrid, modes: tuple, fn: DFunc | None) -> str:
        key = (f.tag, t.key, modes)
        if key in self.tables:
            return self.tables[key]
        tm = t.node.attrib.get("gtID", "") if t.node is not None else ""
        base = _sanitize(tm or t.key)
        variant = base + "_" + "_".join("lin" if m == "linear" else m for m in modes)
        name = self.claim(base, variant, _sanitize(t.name))
        self.tables[key] = name
        axes, bpn = [], []
        for k, (bid, bp) in enumerate(t.axes):
            ax: dict[str, Any] = {"name": fn.indeps[k].varID if fn is not None else (bid or f"x{k + 1}")}
            if bid is not None:
                ax["breakpoints"] = self.bp_name(f, bid, t)
                bpn.append(ax["breakpoints"])
            else:
                ax["breakpoints"] = [float(x) for x in bp]
            ax["extrapolate"] = modes[k]
            axes.append(ax)
        shape = tuple(len(bp) for _, bp in t.axes)
        desc = t.description
        if fn is not None:
            extra = f"DAVE-ML function '{fn.name}'" + (f": {fn.description}" if fn.description else "")
            desc = f"{desc} ({extra})" if desc and extra not in desc else (desc or extra)
        refs = t.refs or (fn.refs if fn is not None else [])
        if len(refs) > 1:
            desc += f" Documents: {', '.join(refs)}."
        tdef: dict[str, Any] = {"axes": axes, "data": np.asarray(t.data, dtype=float).reshape(shape).tolist()}
        if t.units:
            tdef["units"] = t.units
        if desc:
            tdef["description"] = desc
        tdef["source"] = self.source(f, refs, t.node)
        self.table_defs[name] = tdef
        self.table_bps[name] = bpn
        return name

    def bp_name(self, f: DaveFile, bid: str, t: DGrid) -> str:
        key = (f.tag, bid)
        if key not in self.bpsets:
            arr, units, node = f.bps[bid]
            name = self.claim(_sanitize(bid))
            self.bpsets[key] = name
            d: dict[str, Any] = {"values": [float(x) for x in arr]}
            if units:
                d["units"] = units
            d["source"] = self.source(f, t.refs, node)
            self.bp_defs[name] = d
        return self.bpsets[key]

    def ungridded_call(self, v: Var, fn: DFunc, args: list[str], deps: set[str]) -> str:
        t, f = fn.table, v.f
        pts = t.points
        dim = pts.shape[1] - 1
        clipped = []
        for i, a in zip(fn.indeps, args):
            if i.vmin is not None and i.vmax is not None:
                a = f"clip({a}, {fmt(i.vmin)}, {fmt(i.vmax)})"
            elif i.vmin is not None:
                a = f"max({a}, {fmt(i.vmin)})"
            elif i.vmax is not None:
                a = f"min({a}, {fmt(i.vmax)})"
            clipped.append(a)
        if dim == 1:  # a 1-D point list is a gridded table; outside: the end values (= nearest point)
            order = np.argsort(pts[:, 0], kind="stable")
            xs, ys = pts[order, 0], pts[order, 1]
            if len(np.unique(xs)) != len(xs) or len(xs) < 2:
                self.err(f, t.node, f"ungridded table '{t.key}': needs >= 2 distinct independent values")
                return "0.0"
            g = DGrid(t.key, t.name, [(None, xs)], ys, t.node, t.description, t.refs)
            one = DFunc(fn.name, [DIndep(fn.indeps[0].varID, None, None, "neither", "linear", fn.indeps[0].node)],
                        fn.dep, g, fn.node, fn.description, fn.refs)
            return self.gridded_call(f, one, g, clipped, deps)
        try:
            from scipy.spatial import (
                Delaunay,
                QhullError,  # type: ignore[attr-defined]
            )
        except ImportError:  # pragma: no cover - scipy is a dependency
            self.err(f, t.node, f"element <{t.node.tag}> is not supported because SciPy (Delaunay) is not installed",
                     "unsupported")
            return "0.0"
        X, Y = pts[:, :dim], pts[:, dim]
        try:
            tri = Delaunay(X)
        except (QhullError, ValueError) as exc:
            self.err(f, t.node, f"ungridded table '{t.key}': its points have no Delaunay triangulation"
                                f" ({str(exc).strip().splitlines()[0]})")
            return "0.0"
        for i in fn.indeps:
            if i.extrapolate != "neither" or i.interpolate != "linear":
                self.notes.append(f"{f.path.name}: function '{fn.name}' (ungridded): extrapolate/interpolate do not"
                                  " apply (barycentric inside the hull, nearest data point outside)")
                break
        xs = [a if a.isidentifier() else f"({a})" for a in clipped]
        parts = []
        for s, simplex in enumerate(tri.simplices):
            T, r = tri.transform[s, :dim], tri.transform[s, dim]
            lam = [(-float(T[k] @ r), [float(T[k, j]) for j in range(dim)]) for k in range(dim)]
            lam.append((1.0 - sum(c for c, _ in lam), [-sum(row[j] for _, row in lam) for j in range(dim)]))
            conds = [f"{self.affine(c, row, xs)} >= -1e-12" for c, row in lam]
            vals = Y[simplex]
            c0 = sum(vals[k] * lam[k][0] for k in range(dim + 1))
            row = [sum(vals[k] * lam[k][1][j] for k in range(dim + 1)) for j in range(dim)]
            parts += [" and ".join(conds), self.affine(c0, row, xs)]
        dname = self.claim(_sanitize(f"{t.key}_dmin"))
        nname = self.claim(_sanitize(f"{t.key}_nearest"))
        dists = [" + ".join(f"({x} - {fmt(p)}) ** 2" for x, p in zip(xs, X[i])) for i in range(len(X))]
        near = []
        for i in range(len(X) - 1):
            near += [f"{dists[i]} <= {dname}", fmt(Y[i])]
        near.append(fmt(Y[-1]))
        src = self.source(f, t.refs or fn.refs, t.node)
        self.helpers[dname] = {"expr": f"min({', '.join(dists)})",
                               "description": f"ungridded table '{t.key}': squared distance to the nearest data point",
                               "_source": src}
        self.helpers[nname] = {"expr": f"piecewise({', '.join(near)})",
                               "description": f"ungridded table '{t.key}' ({t.name}): value of the nearest data point"
                                              " (used outside the convex hull of the points)", "_source": src}
        deps.update({"X:" + dname, "X:" + nname})
        self.notes.append(f"{f.path.name}: function '{fn.name}' interpolates ungridded table '{t.key}' ({len(X)}"
                          f" points, {len(tri.simplices)} Delaunay simplices) as a piecewise-affine expression")
        return f"piecewise({', '.join(parts)}, {nname})"

    @staticmethod
    def affine(c0: float, row: list[float], xs: list[str]) -> str:
        out = fmt(c0)
        for c, x in zip(row, xs):
            if c != 0:
                out += f" + {fmt(c)} * {x}" if c > 0 else f" - {fmt(-c)} * {x}"
        return out

    # -- the documents --
    def closure(self, roots: Iterable[str], scope: str, defs: dict[tuple[str, str], tuple[str, set[str]]]
                ) -> list[str]:
        """Variables (gids) the roots need in ``scope`` ('' = aircraft, else an engine), in first-use order."""
        out, seen, stack = [], set(), [r for r in roots if r][::-1]
        while stack:
            g = stack.pop()
            if g in seen or g.startswith(("T:", "X:")):
                continue
            seen.add(g)
            v = self.vars[g]
            if v.role == "builtin" or (v.role == "thrust" and scope != v.engine) or (
                    v.role in ("geometry", "mass") and v.mark):
                continue
            key = (g, scope)
            if key not in defs:
                defs[key] = self.definition(v, scope)
            out.append(g)
            stack.extend(sorted(defs[key][1] - seen, reverse=True))
        return out

    def run(self) -> DaveImport:
        self.references()
        self.classify()
        if self.issues:
            raise ModelError(self.issues)
        self.name_all()
        defs: dict[tuple[str, str], tuple[str, set[str]]] = {}
        eng_sets: dict[str, list[str]] = {}
        for e, info in self.engines.items():
            roots = [info.get("thrust"), info.get("command"), info.get("power_dot")]
            roots = [r for r in roots if r] + [v.gid for v in self.vars.values() if v.engine == e
                                               and v.role in ("calc", "table", "const", "command", "power_dot")]
            eng_sets[e] = self.closure(roots, e, defs)
        engine_only = set().union(*eng_sets.values()) if eng_sets else set()
        marked_engine = {v.gid for v in self.vars.values() if v.engine and v.role in ("calc", "table", "const",
                                                                                     "command", "power_dot")}
        roots = [g for g, v in self.vars.items() if g not in engine_only and g not in marked_engine
                 and v.role != "thrust"]
        ac_set = self.closure(roots, "", defs)
        self.unused()
        self.scope_of = {g: "" for g in ac_set}
        for e, gs in eng_sets.items():
            for g in gs:
                self.scope_of.setdefault(g, e)
        if self.issues:
            raise ModelError(self.issues)
        aircraft = self.aircraft_doc(ac_set, defs)
        engines = {e: self.engine_doc(e, eng_sets[e], defs) for e in self.engines}
        if aircraft is None and not engines:
            f = self.files[0]
            self.err(f, f.root, "the DAVE-ML file(s) give neither aerodynamic coefficients (aeroBodyForceCoefficient_X"
                                " ..., totalCoefficientOfLift ...) nor thrust (thrustBodyForce_X): nothing to build an"
                                " acdef aircraft or engine from", "no_model")
        if self.issues:
            raise ModelError(self.issues)
        stats = {"variables": len(self.vars), "tables": len(self.table_defs),
                 "functions": sum(len(f.funcs) for f in self.files),
                 "checks": len(aircraft.get("checks", [])) if aircraft else 0}
        return DaveImport(aircraft, engines, self.notes, self.warnings, stats, self.placeholders)

    def unused(self) -> None:
        """griddedTableDefs and breakpointDefs no function uses become tables/sets of their own."""
        self.unused_tables: list[str] = []
        self.unused_bps: list[str] = []
        for f in self.files:
            used_g = {id(fn.table) for fn in f.funcs}
            for t in f.gts.values():
                if id(t) not in used_g:
                    n = self.table_name(f, t, ("clamp",) * len(t.axes), None)
                    self.unused_tables.append(n)
                    self.notes.append(f"{f.path.name}: griddedTableDef '{t.key}' is used by no function; kept as"
                                      f" table {n} (extrapolate clamp, the DAVE-ML default)")
            for t in f.uts.values():
                if id(t) not in used_g:
                    self.warnings.append(f"{f.path.name}:{t.node.line}: ungriddedTableDef '{t.key}' is used by no"
                                         " function: an acdef expression needs the function's inputs, so it is not"
                                         " imported")
            used_b = {b for t in list(f.gts.values()) + [fn.table for fn in f.funcs if isinstance(fn.table, DGrid)]
                      for b, _ in t.axes if b}
            for bid, (arr, units, node) in f.bps.items():
                if bid not in used_b:
                    if len(arr) < 2:
                        self.warnings.append(f"{f.path.name}:{node.line}: breakpointDef '{bid}' (unused) has fewer"
                                             " than 2 values; not imported")
                        continue
                    dummy = DGrid(bid, bid, [], np.zeros(0), node)
                    self.unused_bps.append(self.bp_name(f, bid, dummy))

    def _vars_doc(self, gids: list[str], scope: str, defs) -> tuple[dict, list, dict, dict]:
        """variables, constant blocks, tables, breakpoints and helper variables used by ``gids``."""
        variables: dict[str, Any] = {}
        blocks: dict[tuple, dict] = {}
        tables: set[str] = set()
        helpers: set[str] = set()
        order = list(gids)
        for g in order:
            v = self.vars[g]
            text, deps = defs[(g, scope)]
            tables.update(d[2:] for d in deps if d.startswith("T:"))
            helpers.update(d[2:] for d in deps if d.startswith("X:"))
            if v.role == "coef" or not v.name:
                continue
            d = v.d
            if v.role == "const" and not d.is_output and not (v.mark.get("role") == "output"):
                src = v.mark.get("source") or self.source(v.f, d.refs, d.node)
                bkey = (src, v.mark.get("block", -1))
                blk = blocks.setdefault(bkey, {"source": src, "values": {}, "units": {}})
                if v.mark.get("block_description"):
                    blk["description"] = v.mark["block_description"]
                blk["values"][v.name] = float(d.initial) if d.initial is not None else 0.0
                if d.units and d.units != "nd":
                    blk["units"][v.name] = d.units
                continue
            desc = self.describe(v)
            entry: dict[str, Any] = {"expr": text}
            if d.units and d.units not in ("nd",) or (d.units == "nd" and v.mark.get("units") == "nd"):
                entry["units"] = d.units
            if desc:
                entry["description"] = desc
            variables[v.name] = entry if (len(entry) > 1) else text
        for h in sorted(helpers):
            hv = {k: x for k, x in self.helpers[h].items() if not k.startswith("_")}
            variables[h] = hv
        cblocks = []
        for blk in blocks.values():
            if not blk["units"]:
                del blk["units"]
            cblocks.append(blk)
        tdefs = {t: self.table_defs[t] for t in sorted(tables, key=list(self.table_defs).index)}
        bps: dict[str, dict] = {}
        for t in tdefs:
            for b in self.table_bps[t]:
                bps[b] = self.bp_defs[b]
        return variables, cblocks, tdefs, bps

    def describe(self, v: Var) -> str:
        d = v.d
        parts = []
        if v.mark:
            return d.description
        if d.name and d.name != d.varID:
            parts.append(f"{d.name}.")
        if d.description:
            parts.append(d.description)
        if v.func is not None:
            parts.append(f"(DAVE-ML function '{v.func.name}')")
        if d.extra:
            parts.append(f"[{d.extra}]")
        if d.flags and d.flags != ["isStdAIAA"]:
            parts.append("[" + ", ".join(d.flags) + "]")
        if d.is_output:
            parts.append("[DAVE-ML output]")
        parts.append(f"[{v.f.path.name}: {d.varID}]")
        return " ".join(parts)

    def aircraft_doc(self, gids: list[str], defs) -> dict | None:
        coefs = {v.field: v for v in self.vars.values() if v.role == "coef"}
        if not coefs:
            return None
        variables, blocks, tables, bps = self._vars_doc(gids, "", defs)
        coefficients = {}
        for k in COEFF_KEYS:
            if k in coefs:
                v = coefs[k]
                coefficients[k] = self.definition(v, "")[0]
        pairs = [("CX", "CZ"), ("CL", "CD"), ("CA", "CN")]
        have = [p for p in pairs if all(k in coefficients for k in p)]
        for k in ("CY", "Cl", "Cm", "Cn"):
            if k not in coefficients:
                coefficients[k] = "0.0"
                self.warnings.append(f"no DAVE-ML output gives {k}: set to 0 (placeholder)")
                self.placeholder(f"coefficient {k} = 0", ("coefficients", k))
        if len(have) != 1:
            part = [p for p in pairs if any(k in coefficients for k in p)]
            use = part[0] if part else ("CX", "CZ")
            for k in use:
                if k not in coefficients:
                    coefficients[k] = "0.0"
                    self.warnings.append(f"no DAVE-ML output gives {k}: set to 0 (placeholder)")
                    self.placeholder(f"coefficient {k} = 0", ("coefficients", k))
            for p in pairs:
                if p != use:
                    for k in p:
                        if k in coefficients:
                            self.err(self.files[0], coefs[k].d.node if k in coefs else None,
                                     f"coefficient {k} is given together with {'/'.join(use)}: an acdef aircraft"
                                     " takes one force pair (CX+CZ, CL+CD or CA+CN)")
        coefficients = {k: coefficients[k] for k in ("CX", "CZ", "CL", "CD", "CA", "CN", "CY", "Cl", "Cm", "Cn")
                        if k in coefficients}
        geometry, mass = self.mass_geometry()
        controls = self.controls_doc()
        ac: dict[str, Any] = {"format_version": 1, "kind": "aircraft"}
        ac["meta"] = self.meta_doc()
        ac["geometry"] = geometry
        ac["mass"] = mass
        ac["controls"] = controls
        states = self.states_doc(defs)
        if states:
            ac["states"] = states
        engines = []
        for e, info in self.engines.items():
            if "thrust" not in info:
                continue
            if isinstance(self.engine_path, dict):
                path = self.engine_path.get(e, f"{e}.yaml")
            elif self.engine_path:
                path = self.engine_path if len(self.engines) == 1 else f"{Path(self.engine_path).stem}-{e}.yaml"
            else:
                path = f"{e}.yaml"
            engines.append({"name": e, "file": str(path), "scale": float(info.get("scale", 1.0)),
                            "throttle": info["throttle_control"], "state": info["state"],
                            "source": info.get("source") or self.file_ref[info["file"].tag]})
        if engines:
            ac["engines"] = engines
        if blocks:
            ac["constants"] = blocks
        for name in self.unused_tables:  # tables no function uses are kept, not dropped
            tables[name] = self.table_defs[name]
            for bn in self.table_bps[name]:
                bps[bn] = self.bp_defs[bn]
        for bn in self.unused_bps:
            bps[bn] = self.bp_defs[bn]
        if bps:
            ac["breakpoints"] = bps
        if tables:
            ac["tables"] = tables
        outputs = {}
        for g in gids:
            v = self.vars[g]
            if v.role == "output" and v.name in variables:
                x = variables.pop(v.name)
                outputs[v.name] = x["expr"] if isinstance(x, dict) else x
        if variables:
            ac["variables"] = variables
        ac["coefficients"] = coefficients
        if outputs:
            ac["outputs"] = outputs
        checks = self.checks_doc()
        if checks:
            ac["checks"] = checks
        ac["trim"] = self.trim_doc(checks)
        ac["meta"]["references"] = [r for r in self.refs.values() if r.get("citation")]
        return ac

    def meta_doc(self) -> dict:
        hdr = next((f.marker for f in self.files if f.marker), {})
        if hdr:
            m = {"name": hdr.get("name") or self.files[0].header_name, "description": hdr.get("description", "")}
            if hdr.get("notes"):
                m["notes"] = hdr["notes"]
            return m
        names = [f.header_name or f.path.stem for f in self.files]
        desc = " ".join(f"{f.header_name or f.path.name}: {f.description}" for f in self.files if f.description)
        notes = ["Imported from DAVE-ML by acdef import-daveml (" + ", ".join(f.path.name for f in self.files) + ")."]
        notes += self.notes
        for f in self.files:
            if f.mods:
                notes.append(f"{f.path.name} modification records: " + " | ".join(f.mods))
        return {"name": " + ".join(names), "description": desc, "notes": " ".join(notes)}

    def const_of(self, v: Var) -> float | None:
        """The value of a mass/geometry variable at the inputs' initial values."""
        ev = DirectEvaluator(v.f)
        try:
            val = ev.value(v.d.varID)
        except (KeyError, MathMLError, ValueError, ZeroDivisionError) as exc:
            self.err(v.f, v.d.node, f"variable '{v.d.varID}' ({v.d.name}) feeds the acdef "
                                    f"{'geometry' if v.role == 'geometry' else 'mass properties'}, which are constants,"
                                    f" but it cannot be evaluated at the inputs' initial values ({exc})")
            return None
        return val

    def mass_geometry(self) -> tuple[dict, dict]:
        geo: dict[str, Any] = {}
        mass: dict[str, Any] = {}
        src_g = src_m = None
        cgoff = None
        for v in self.vars.values():
            if v.role not in ("geometry", "mass", "cgoffset", "zero") and not (
                    v.role == "input" and v.field in ("xcg", "xcg_ref")):
                continue
            if v.role == "input":
                if v.d.initial is None:
                    self.err(v.f, v.d.node, f"input '{v.d.varID}' ({v.d.name}) gives the acdef {v.field}, a constant"
                                            " of the model: it needs an initialValue")
                    continue
                val = v.d.initial / v.factor
                src = v.mark.get("source") or self.file_ref[v.f.tag]
                mass[v.field] = val
                src_m = src_m or src
                continue
            val = self.const_of(v)
            if val is None:
                continue
            if v.role == "zero":
                if val != 0:
                    self.err(v.f, v.d.node, f"variable '{v.d.varID}' ({v.d.name}) = {val:g} is not supported because"
                                            f" {OUTPUTS[v.d.name][2]}", "unsupported")
                continue
            if v.role == "cgoffset":
                cgoff = (val / v.factor, v)
                continue
            val = val / v.factor
            target = geo if v.role == "geometry" else mass
            if v.field in target and not math.isclose(target[v.field], val, rel_tol=1e-12, abs_tol=0):
                self.err(v.f, v.d.node, f"{v.d.name} = {val:g} disagrees with another file's {target[v.field]:g}")
            target[v.field] = val
            src = v.mark.get("source") or self.source(v.f, v.d.refs, v.d.node)
            if v.role == "geometry":
                src_g = src_g or src
            else:
                src_m = src_m or src
        if "mass" in mass:
            m = mass.pop("mass")
            mass.setdefault("weight", m * G0)
        for k in ("S", "b", "cbar"):
            if k not in geo:
                geo[k] = _DEFAULT_GEOMETRY[k]
                self.placeholder(f"geometry.{k} = {geo[k]:g}", ("geometry", k))
        for k, dv in _DEFAULT_MASS.items():
            if k not in mass:
                mass[k] = dv
                if k != "Ixz":
                    self.placeholder(f"mass.{k} = {dv:g}", ("mass", k))
        if "xcg_ref" not in mass and cgoff is not None:
            if "xcg" not in mass:
                self.err(cgoff[1].f, cgoff[1].d.node, f"{cgoff[1].d.name} gives the c.g. relative to the reference"
                                                      " point, but no file gives the c.g. position (vrsPositionOfCM)")
            else:
                mass["xcg_ref"] = mass["xcg"] + cgoff[0] / geo["cbar"]
        if "xcg" not in mass and "xcg_ref" not in mass:
            mass["xcg"] = mass["xcg_ref"] = 0.25
            self.placeholder("mass.xcg = mass.xcg_ref = 0.25", ("mass", "xcg"))
        mass.setdefault("xcg", mass.get("xcg_ref"))
        mass.setdefault("xcg_ref", mass["xcg"])
        geo["source"] = src_g or PLACEHOLDER_REF
        mass["source"] = src_m or PLACEHOLDER_REF
        order = ("weight", "Ix", "Iy", "Iz", "Ixz", "xcg", "xcg_ref", "h_eng", "source")
        return ({k: geo[k] for k in ("S", "b", "cbar", "source")},
                {k: mass[k] for k in order if k in mass})

    def controls_doc(self) -> list[dict]:
        out = []
        uses: dict[str, list[tuple[float, float]]] = {}
        for f in self.files:
            for fn in f.funcs:
                for i, ax in zip(fn.indeps, getattr(fn.table, "axes", [])):
                    v = self.lookup(f, i.varID)
                    if v is not None and v.control is not None:
                        bp = ax[1]
                        lo = i.vmin if i.vmin is not None else float(bp[0])
                        hi = i.vmax if i.vmax is not None else float(bp[-1])
                        uses.setdefault(v.gid, []).append((lo, hi))
        for v in self.controls:
            c = dict(v.control)
            if v.mark:
                c.setdefault("min", -30.0)
                c.setdefault("max", 30.0)
                out.append({k: c[k] for k in ("name", "symbol", "units", "min", "max", "trim_guess", "axis",
                                              "description", "source") if k in c})
                continue
            d = v.d
            if d.vmin is not None or d.vmax is not None:
                c["min"] = d.vmin if d.vmin is not None else -1e6
                c["max"] = d.vmax if d.vmax is not None else 1e6
                how = "the DAVE-ML minValue/maxValue"
            elif v.gid in uses:
                c["min"] = min(lo for lo, _ in uses[v.gid])
                c["max"] = max(hi for _, hi in uses[v.gid])
                how = "the range of the tables it feeds (placeholder: the DAVE-ML file gives no limits)"
                self.placeholder(f"control {c['name']} limits [{c['min']:g}, {c['max']:g}] from its tables",
                                 ("controls", c["name"]))
            else:
                lim = 30.0 if d.units == "deg" else 1.0
                c["min"], c["max"] = -lim, lim
                how = "a placeholder (the DAVE-ML file gives no limits)"
                self.placeholder(f"control {c['name']} limits [{-lim:g}, {lim:g}]", ("controls", c["name"]))
            c["trim_guess"] = min(max(d.initial if d.initial is not None else 0.0, c["min"]), c["max"])
            c["description"] = (f"{d.name} ({d.varID}). {d.description} " if d.description else f"{d.name}"
                                f" ({d.varID}). ") + f"Limits: {how}."
            c["source"] = self.file_ref[v.f.tag]
            out.append(c)
        for e, info in self.engines.items():
            if "thrust" not in info:
                continue
            th = info.get("throttle")
            if th and any(c["name"] == th or c.get("symbol") == th for c in out):
                info["throttle_control"] = next(c["name"] for c in out if c["name"] == th or c.get("symbol") == th)
                continue
            want = "throttle" if e == "main" else f"throttle_{e}"
            if want not in self.taken:  # 'throttle' is reserved for this use: the engine's own throttle
                self.taken.add(want)
                name = want
            else:
                name = self.claim(want)
            info["throttle_control"] = name
            out.append({"name": name, "symbol": self.claim(f"dth_{e}" if e != "main" else "dth"), "units": "percent",
                        "min": 0.0, "max": 100.0, "trim_guess": 50.0,
                        "description": f"Throttle of engine {e}: commanded power level in percent (placeholder"
                                       " gearing command = throttle; the DAVE-ML propulsion model is static).",
                        "source": self.placeholder(f"engine {e} throttle control (0..100 %) and gearing",
                                                   ("controls", name))})
        if not out:
            out.append({"name": "unused", "symbol": "unused", "units": "nd", "min": -1.0, "max": 1.0,
                        "description": "placeholder: the DAVE-ML file(s) have no control inputs and an acdef aircraft"
                                       " needs one", "source": self.placeholder("control 'unused'",
                                                                                ("controls", "unused"))})
        return out

    def states_doc(self, defs) -> list[dict]:
        out = []
        for v in self.vars.values():
            if v.role == "input" and v.mark.get("role") == "state" and v.mark.get("declared"):
                st = {"name": v.field, "units": v.d.units if v.d.units != "nd" else v.mark.get("units", "nd"),
                      "derivative": "0.0"}
                for w in self.vars.values():
                    if w.role == "derivative" and w.field == v.field:
                        st["derivative"] = w.name
                    if w.role == "trim" and w.field == v.field:
                        st["trim"] = w.name
                st["initial"] = float(v.mark.get("initial", 0.0))
                if v.d.description:
                    st["description"] = v.d.description
                out.append(st)
        return out

    def trim_doc(self, checks: list[dict]) -> dict:
        hdr = next((f.marker for f in self.files if f.marker), {})
        if hdr.get("trim"):
            return hdr["trim"]
        vt = next((c["inputs"]["vt"] for c in checks if "vt" in c["inputs"]), 300.0)
        how = " (the first check case's airspeed)" if any("vt" in c["inputs"] for c in checks) else ""
        self.placeholder(f"trim condition vt = {vt:g} ft/s{how}, h = 0", ("trim",))
        return {"vt": float(vt), "h": 0.0}

    def engine_doc(self, e: str, gids: list[str], defs) -> dict:
        info = self.engines[e]
        f = info["file"]
        variables, blocks, tables, bps = self._vars_doc(gids, e, defs)
        thrust = self.vars[info["thrust"]]
        meta = info.get("meta") or {}
        refs_used = {b["source"] for b in blocks} | {t["source"] for t in tables.values()} | {
            b["source"] for b in bps.values()}
        doc: dict[str, Any] = {"format_version": 1, "kind": "engine"}
        doc["meta"] = {"name": meta.get("name") or f"{f.header_name or f.path.stem} (engine {e})",
                       "description": meta.get("description") or (
                           f"Thrust from DAVE-ML {f.path.name}: {thrust.d.name} ({thrust.d.varID}).")}
        if meta.get("notes"):
            doc["meta"]["notes"] = meta["notes"]
        doc["meta"]["references"] = []
        if blocks:
            doc["constants"] = blocks
        if bps:
            doc["breakpoints"] = bps
        if tables:
            doc["tables"] = tables
        if variables:
            doc["variables"] = variables
        cmd = info.get("command")
        pdot = info.get("power_dot")
        doc["command"] = self.vars[cmd].name if cmd else info.get("throttle_control", "throttle")
        if pdot:
            doc["power_dot"] = self.vars[pdot].name
        else:
            src = self.placeholder(f"engine {e} dynamics: command = throttle (percent), power_dot ="
                                   " lag_rate * (command - power), lag_rate = 1 1/s", ("engine", e))
            doc.setdefault("constants", []).append({"source": src, "values": {"lag_rate": 1.0}, "units": {
                "lag_rate": "1/s"}, "description": "Placeholder first-order power lag (the DAVE-ML model is static)."})
            self.taken.add("lag_rate")
            doc["power_dot"] = "lag_rate * (command - power)"
        doc["thrust"] = thrust.name
        doc["power_units"] = info.get("power_units", "percent")
        refs_used |= {c["source"] for c in doc.get("constants", [])}
        refs_used.add(self.file_ref[f.tag])
        own = [{k: r[k] for k in ("id", "citation", "url") if k in r} for r in meta.get("references") or []]
        have = {r["id"] for r in own}
        if own:  # an acdef-written engine: its own reference list (and nothing else it does not cite)
            refs_used = {r for r in refs_used if r not in have and r != self.file_ref[f.tag]}
        doc["meta"]["references"] = own + [r for k, r in self.refs.items() if k in refs_used and r.get("citation")]
        return doc

    # -- checks --
    def checks_doc(self) -> list[dict]:
        out = []
        for f in self.files:
            names: dict[str, list[str]] = {}
            for vid, d in f.vars.items():
                names.setdefault(d.name, []).append(vid)
            for shot in f.shots:
                c = self.check(f, shot, names)
                if c is not None:
                    out.append(c)
        return out

    def signal_var(self, f: DaveFile, s: DSignal, names: dict[str, list[str]]) -> Var | None:
        vid = s.key if s.by_id or s.key not in names else None
        if vid is None:
            cands = names[s.key]
            if len(cands) > 1:
                self.err(f, s.node, f"signalName '{s.key}' is the name of several variables ({', '.join(cands)})")
                return None
            vid = cands[0]
        v = self.lookup(f, vid)
        if v is None:
            self.err(f, s.node, f"check signal '{s.key}' names no variable of {f.path.name}")
        return v

    def output_name(self, v: Var) -> str | None:
        if v.role == "coef":
            return v.field
        if v.role == "builtin":
            return v.field
        if v.role == "thrust":
            return f"thrust_{v.engine}"
        if v.role == "input" or not v.name:
            return None
        scope = self.scope_of.get(v.gid, "")
        if v.role == "const" and not v.d.is_output:
            return "" if scope else v.name  # constants are not outputs (engine ones: not even named)
        return f"{scope}.{v.name}" if scope else v.name

    def check(self, f: DaveFile, shot: DShot, names) -> dict | None:
        inputs: dict[str, float] = {}
        for s in shot.inputs:
            v = self.signal_var(f, s, names)
            if v is None:
                continue
            if v.role != "input":
                if v.role in ("geometry", "mass") and v.mark:
                    inputs[v.field] = s.value / v.factor
                    continue
                if v.role == "builtin" and v.d.is_input:
                    inputs[v.field] = s.value
                    continue
                self.err(f, s.node, f"check input '{s.key}' is not an input of {f.path.name}")
                continue
            if v.control is not None:
                inputs[v.control["name"]] = s.value
            elif v.field in ("alpha", "beta") and v.factor == M.DEG:
                inputs[v.field + "_deg"] = s.value
            elif v.factor == M.DEG:
                inputs[v.field] = math.radians(s.value)
            else:
                inputs[v.field] = s.value / v.factor
        expected: dict[str, float] = {}
        tol: dict[str, float] = {}
        for s in shot.outputs:
            v = self.signal_var(f, s, names)
            if v is None:
                continue
            n = self.output_name(v)
            if not n:
                self.err(f, s.node, f"check output '{s.key}' is an input or an engine constant of {f.path.name},"
                                    " not an output acdef can check")
                continue
            expected[n] = s.value
            tol[n] = s.tol if s.tol is not None else 1e-6
        if self.internal:
            worst = max(tol.values()) if tol else 1e-6
            for s in shot.internal:
                v = self.signal_var(f, s, names)
                if v is None or v.role in ("input",):
                    continue
                n = self.output_name(v)
                if not n or n in expected or n in inputs or (v.role == "const" and not v.d.is_output):
                    continue
                expected[n] = s.value
                tol[n] = s.tol if s.tol is not None else worst
        if not expected:
            self.warnings.append(f"{f.path.name}: staticShot '{shot.name}' has no outputs acdef can check; left out")
            return None
        tols = set(tol.values())
        src = self.source(f, [shot.refID] if shot.refID else f.check_refs, shot.node)
        chk: dict[str, Any] = {"name": shot.name, "source": src, "inputs": inputs, "expected": expected,
                               "tolerance": tols.pop() if len(tols) == 1 else tol}
        return chk


# -- direct evaluation of a parsed DAVEfunc (the second evaluation path) ------------------------

class DirectEvaluator:
    """Evaluate one DAVEfunc file directly: MathML with :func:`mathml.evaluate`, gridded tables with
    SciPy's ``RegularGridInterpolator`` (after DAVE-ML's clipping and clamping), ungridded tables with
    ``LinearNDInterpolator`` (nearest point outside the hull).  Independent of the acdef translation."""

    def __init__(self, f: DaveFile):
        self.f = f
        self.fn = {fn.dep: fn for fn in f.funcs}
        self._interp: dict[str, Any] = {}
        self.inputs: dict[str, float] = {}
        self.memo: dict[str, float] = {}
        self.names = {d.name: vid for vid, d in f.vars.items()}

    def evaluate(self, inputs: dict[str, float], want: Iterable[str] | None = None) -> dict[str, float]:
        """Values of ``want`` (default: every variable); inputs by varID or name."""
        self.inputs = {self.names.get(k, k) if k not in self.f.vars else k: float(v) for k, v in inputs.items()}
        self.memo = {}
        return {k: self.value(self.names.get(k, k) if k not in self.f.vars else k)
                for k in (want if want is not None else self.f.vars)}

    def value(self, vid: str) -> float:
        if vid in self.memo:
            return self.memo[vid]
        d = self.f.vars[vid]
        if vid in self.inputs:
            x = self.inputs[vid]
        elif d.calc is not None:
            x = M.evaluate(d.calc, self.value)
        elif vid in self.fn:
            x = self.table(self.fn[vid])
        elif d.initial is not None:
            x = d.initial
        else:
            raise KeyError(f"input '{vid}' has no value")
        if d.vmin is not None:
            x = max(x, d.vmin)
        if d.vmax is not None:
            x = min(x, d.vmax)
        self.memo[vid] = x
        return x

    def table(self, fn: DFunc) -> float:
        from scipy.interpolate import LinearNDInterpolator, NearestNDInterpolator, RegularGridInterpolator

        xs = []
        for i in fn.indeps:
            x = self.value(i.varID)
            if i.vmin is not None:
                x = max(x, i.vmin)
            if i.vmax is not None:
                x = min(x, i.vmax)
            xs.append(x)
        t = fn.table
        key = id(t)
        if isinstance(t, DUngrid):
            if key not in self._interp:
                P, Y = t.points[:, :-1], t.points[:, -1]
                if P.shape[1] == 1:
                    o = np.argsort(P[:, 0])
                    self._interp[key] = ("1d", P[o, 0], Y[o])
                else:
                    self._interp[key] = ("nd", LinearNDInterpolator(P, Y), NearestNDInterpolator(P, Y))
            kind, a, b = self._interp[key]
            if kind == "1d":
                return float(np.interp(xs[0], a, b))
            v = float(a(np.array([xs]))[0])
            return v if v == v else float(b(np.array([xs]))[0])
        out = []
        for x, i, (_, bp) in zip(xs, fn.indeps, t.axes):
            if i.extrapolate not in ("min", "both"):
                x = max(x, bp[0])
            if i.extrapolate not in ("max", "both"):
                x = min(x, bp[-1])
            if i.interpolate == "floor":
                x = bp[max(0, np.searchsorted(bp, x, side="right") - 1)]
            elif i.interpolate == "ceiling":
                x = bp[min(len(bp) - 1, np.searchsorted(bp, x, side="left"))]
            elif i.interpolate == "discrete":
                x = bp[int(np.searchsorted(0.5 * (bp[:-1] + bp[1:]), x, side="right"))]  # mid-points go up
            out.append(x)
        if key not in self._interp:
            shape = tuple(len(bp) for _, bp in t.axes)
            self._interp[key] = RegularGridInterpolator([bp for _, bp in t.axes], t.data.reshape(shape),
                                                        method="linear", bounds_error=False, fill_value=None)
        return float(self._interp[key](np.array([out]))[0])


# -- overlay, YAML, entry points ---------------------------------------------------------------

def merge(base: Any, over: Any) -> Any:
    """Deep merge: mappings recursively (``null`` deletes a key), lists of mappings by ``name``/``id``
    (new items appended), other values replaced."""
    if isinstance(base, dict) and isinstance(over, dict):
        out = dict(base)
        for k, v in over.items():
            if v is None:
                out.pop(k, None)
            elif k in out:
                out[k] = merge(out[k], v)
            else:
                out[k] = copy.deepcopy(v)
        return out
    if isinstance(base, list) and isinstance(over, list) and all(isinstance(x, dict) for x in base + over):
        out = [dict(x) for x in base]
        for item in over:
            key = "name" if "name" in item else ("id" if "id" in item else None)
            hit = next((i for i, x in enumerate(out) if key and x.get(key) == item[key]), None) if key else None
            if hit is None:
                out.append(copy.deepcopy(item))
            else:
                out[hit] = merge(out[hit], item)
        return out
    return copy.deepcopy(over)


def import_daveml(paths: list[str | Path], overlay: dict | None = None, skip: Iterable[str] = (),
                  engine_path: dict[str, str] | str | None = None, internal: bool = True) -> DaveImport:
    """Parse and bind DAVEfunc files; raise :class:`ModelError` listing every located problem.

    ``engine_path`` is the ``file`` the aircraft's engine include should name (relative to the
    aircraft file), one string for a single engine or a dict per engine name.
    """
    issues: list[Issue] = []
    files: list[DaveFile] = []
    tags: set[str] = set()
    skipped: list[str] = []
    for p in paths:
        p = Path(p)
        tag = _sanitize(p.stem)
        k, t = 2, tag
        while t in tags:
            t, k = f"{tag}_{k}", k + 1
        tags.add(t)
        parser = _Parser(p, t, issues, set(skip))
        f = parser.parse()
        skipped += parser.skipped
        if f is not None:
            files.append(f)
    seen_paths: dict[Path, Path] = {}
    outputs: dict[str, tuple[DaveFile, DVar]] = {}
    for f in files:
        real = f.path.resolve()
        if real in seen_paths:
            issues.append(Issue(f"this file is given twice (also as {seen_paths[real]})", str(f.path), 1, 1, (),
                                "duplicate_file"))
            continue
        seen_paths[real] = f.path
        for v in f.vars.values():
            if v.is_output and v.name in outputs:
                g, w = outputs[v.name]
                issues.append(Issue(f"output '{v.name}' is also defined in {g.path}:{w.node.line}; two files"
                                    " cannot both give it", str(f.path), v.node.line, v.node.col, (),
                                    "duplicate_output"))
            elif v.is_output:
                outputs[v.name] = (f, v)
    if issues:
        raise ModelError(issues)
    b = Binder(files, issues, internal, engine_path)
    b.notes += skipped
    b.warnings += skipped
    res = b.run()
    if overlay:
        eng_over = overlay.get("engine")
        ac_over = {k: v for k, v in overlay.items() if k != "engine"}
        if res.aircraft is not None and ac_over:
            res.aircraft = merge(res.aircraft, ac_over)
        elif ac_over and res.aircraft is None:
            res.engines = {e: merge(d, ac_over) for e, d in res.engines.items()}
        if eng_over:
            res.engines = {e: merge(d, eng_over) for e, d in res.engines.items()}
    _finish(res, overlay or {})
    return res


def _overridden(key: tuple, overlay: dict) -> bool:
    kind = key[0]
    if kind in ("mass", "geometry", "coefficients"):
        return key[1] in (overlay.get(kind) or {})
    if kind == "controls":
        return any(isinstance(c, dict) and c.get("name") == key[1] and ("min" in c or "max" in c)
                   for c in overlay.get("controls") or [])
    if kind == "trim":
        return "trim" in overlay
    if kind == "engine":
        e = overlay.get("engine") or {}
        return "command" in e and "power_dot" in e
    return False


def _sources(doc: Any) -> set[str]:
    out: set[str] = set()
    if isinstance(doc, dict):
        for k, v in doc.items():
            if k == "source" and isinstance(v, str):
                out.add(v)
            else:
                out |= _sources(v)
    elif isinstance(doc, list):
        for v in doc:
            out |= _sources(v)
    return out


def _finish(res: DaveImport, overlay: dict) -> None:
    """Drop placeholders the overlay replaced; note the rest; keep only references in use."""
    left = [(k, t) for k, t in res.placeholders if not _overridden(k, overlay)]
    res.placeholders = left
    for e, doc in res.engines.items():
        if _overridden(("engine", e), overlay) and "lag_rate" not in str(doc.get("power_dot", "")):
            doc["constants"] = [b for b in doc.get("constants", []) if set(b.get("values", {})) != {"lag_rate"}
                                or b.get("source") != PLACEHOLDER_REF]
            if not doc["constants"]:
                del doc["constants"]
    docs = ([res.aircraft] if res.aircraft is not None else []) + list(res.engines.values())
    for doc in docs:
        meta = doc["meta"]
        if left and doc is res.aircraft or (left and res.aircraft is None):
            meta["notes"] = (meta.get("notes", "") + " PLACEHOLDERS (no imported DAVE-ML file gives these; reference"
                             f" {PLACEHOLDER_REF}): " + "; ".join(t for _, t in left) + ".").strip()
        used = _sources(doc)
        meta["references"] = [r for r in meta.get("references", []) if r.get("id") != PLACEHOLDER_REF
                              or PLACEHOLDER_REF in used]


class _Dumper(__import__("yaml").SafeDumper):
    pass


def _str(dumper, s: str):
    style = ">" if len(s) > 100 and "\n" not in s else None
    if "\n" in s:
        style = "|"
    return dumper.represent_scalar("tag:yaml.org,2002:str", s, style=style)


def _list(dumper, data: list):
    flow = all(not isinstance(x, (dict,)) for x in data) and (
        all(isinstance(x, (int, float)) for x in data) or all(isinstance(x, list) for x in data) and len(data) < 4)
    return dumper.represent_sequence("tag:yaml.org,2002:seq", data, flow_style=flow or None)


def _dict(dumper, data: dict):
    small = len(data) <= 6 and all(isinstance(v, (int, float, str)) and len(str(v)) < 40 for v in data.values())
    return dumper.represent_mapping("tag:yaml.org,2002:map", data.items(), flow_style=True if small and data and
                                    all(isinstance(v, (int, float)) for v in data.values()) else None)


_Dumper.add_representer(str, _str)
_Dumper.add_representer(list, _list)
_Dumper.add_representer(dict, _dict)


def dump_yaml(doc: dict, header: str = "") -> str:
    import yaml

    body = yaml.dump(doc, Dumper=_Dumper, sort_keys=False, width=110, allow_unicode=True)
    lines = "".join(f"# {ln}".rstrip() + "\n" for ln in header.splitlines()) if header else ""
    return lines + body


def write_import(res: DaveImport, out: str | Path, engine_out: dict[str, str | Path] | None = None,
                 header: str = "", validate: bool = True) -> list[Path]:
    """Write the aircraft (or engine) YAML and engine files atomically; with ``validate``, build the
    written model first (in a temporary folder) and raise :class:`ModelError` if it does not load."""
    import os
    import tempfile

    from acdef.format.schema import FILES, SCHEMA_DIR
    from acdef.io.atomic import atomic_write

    def text(doc: dict, path: Path) -> str:
        rel = os.path.relpath(SCHEMA_DIR / FILES[doc["kind"]], path.resolve().parent)
        return dump_yaml(doc, f"yaml-language-server: $schema={rel}\n" + header)

    out = Path(out)
    docs: list[tuple[Path, str]] = []
    if res.aircraft is not None:
        docs.append((out, text(res.aircraft, out)))
        for eng in res.aircraft.get("engines", []):
            doc = res.engines.get(eng["name"])
            if doc is not None:
                target = Path((engine_out or {}).get(eng["name"]) or (out.parent / eng["file"]))
                docs.append((target, text(doc, target)))
    else:
        if len(res.engines) != 1:
            raise ModelError([Issue("several engines and no aircraft: import each propulsion file on its own",
                                    str(out), 0, 0, (), "no_model")])
        docs.append((out, text(next(iter(res.engines.values())), out)))
    if validate:
        from acdef.compile import build

        with tempfile.TemporaryDirectory() as tmp:
            # the same layout as the targets, below a folder deep enough for any '../' in the paths
            rels = [Path(os.path.relpath(p.resolve(), out.resolve().parent)) for p, _ in docs]
            depth = max(sum(part == ".." for part in r.parts) for r in rels)
            base = Path(tmp).joinpath(*(["d"] * depth))
            for rel, (_, body) in zip(rels, docs):
                target = Path(os.path.normpath(base / rel))
                target.parent.mkdir(parents=True, exist_ok=True)
                target.write_text(body, encoding="utf-8")
            probe = base / out.name
            if res.aircraft is not None:
                b = build.load(probe)
                from acdef.dynamics.checkcases import run_checks

                results, issues = run_checks(b)
                if issues:
                    raise ModelError(issues)
                res.failed_checks = [r for r in results if not r.passed]
            else:
                issues = build.validate_engine_file(probe)
                if issues:
                    raise ModelError(issues)
    written = []
    for p, text in docs:
        p.parent.mkdir(parents=True, exist_ok=True)
        atomic_write(p, text.encode("utf-8"))
        written.append(p)
    return written
