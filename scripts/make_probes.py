#!/usr/bin/env python3
"""Generates the interpreter's golden probes: one small document per stdlib nodedef, baked by
the reference oracle (MaterialX GLSL on Mesa llvmpipe) at 16 x 16.

Usage, from the repository root (needs ../shared/oracle and the oracle's venv, see
../shared/oracle/README.md):

    python3 scripts/make_probes.py            # regenerate every probe, bake, write the index
    python3 scripts/make_probes.py --no-bake  # regenerate the documents and the index only,
                                              # keeping the goldens already in tests/probes/golden
    options: --python /opt/mxref/bin/python  --oracle ../shared/oracle/mxref.py  --jobs 2

What it writes (everything is regenerated; stale files are removed):
- tests/probes/<NODEDEF>.mtlx: a nodegraph `probe` with one node of that nodedef (chosen with
  `nodedef=`) and one nodegraph output per node output (`out`; multi-output nodes: `outx`...;
  matrix outputs: one vector per row, `out_r0`..., read with `extract`).
- tests/probes/golden/<NODEDEF>__<output>.exr: the reference bake of each probe output
  (float32 RGBA, ZIP, rows top to bottom, bake convention of ../shared/oracle/README.md).
- tests/probes/index.tsv: every nodedef of `mxjit library` with status probed / not-probed,
  the probe's outputs and the reason (or a note for probed ones).
tests/probes/tolerances.tsv (tolerance per node category) is written by hand, not by this script.

How inputs are driven: every float-based input (float, vectorN, colorN) varies over the image.
Lane k of the j-th driven input is `t * a + b` with t = u when j + k is even, else v (so two
inputs of a binary node span a 2-D grid of value pairs), from `texcoord` through
`extract`, `multiply` and `add` (float) and `combineN`. The range [lo, hi] of each input is
chosen per node below so the op sees in-domain values and, where the reference GLSL is defined,
a few out-of-domain ones; ranges where GLSL is undefined (division by zero, ln of negatives,
pow of negatives, asin outside [-1, 1], clamp with low > high, ...) are avoided because the
project defines those cases itself (docs/semantics). Lanes differ: lane k uses one of four
affine variants of the range (forward, reversed, and both narrowed by 1/8 at each end). All
coefficients are dyadic with few bits, so every driven value is exact in f32 (and equal in f64),
and have at most 6 significant digits, which the reference's GLSL generator keeps unchanged
(it writes document values with 6 significant digits: 0.9991455078125 bakes as 0.999146).
Matrix inputs are `creatematrix` of driven, diagonally dominant rows. Integer, boolean, string
and enum inputs keep their defaults or a fixed representative value (REPRESENTATIVE below).
Geometric defaults (@UV0, @Pobject, @Nworld...) stay unconnected except where a node needs a
wider coordinate range (noise: texcoord/position over [-4, 4]). Shader-typed inputs are driven
surface_unlit nodes.

The oracle bakes the same nodegraphs (renamed P_<NODEDEF>, many per document). Where the
reference cannot bake a nodedef itself, the oracle's copy replaces the probe node by the
reference's own formula written with nodes it can bake (EQUIVALENT below: min/maxcomponent,
which the reference 1.39.5 lacks, and mix/dot of surface shaders, whose reference GLSL does not
compile in a bake); index.tsv says so for each.
"""

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PROBES = os.path.join(ROOT, "tests", "probes")
GOLDEN = os.path.join(PROBES, "golden")
SIZE = 16

FLOATS = {"float": 1, "vector2": 2, "vector3": 3, "vector4": 4, "color3": 3, "color4": 4}
MATRICES = {"matrix33": 3, "matrix44": 4}
SHADERS = {"surfaceshader", "displacementshader", "volumeshader", "lightshader", "material"}
BAKEABLE = set(FLOATS) | {"boolean", "integer", "surfaceshader", "material"}

# Outputs of the multi-output nodedefs (src/library/stdlib/families.rs).
MULTI_OUTPUTS = {
    "ND_separate2_vector2": [("outx", "float"), ("outy", "float")],
    "ND_separate3_color3": [("outr", "float"), ("outg", "float"), ("outb", "float")],
    "ND_separate3_vector3": [("outx", "float"), ("outy", "float"), ("outz", "float")],
    "ND_separate4_color4": [("outr", "float"), ("outg", "float"), ("outb", "float"),
                            ("outa", "float")],
    "ND_separate4_vector4": [("outx", "float"), ("outy", "float"), ("outz", "float"),
                             ("outw", "float")],
    "ND_flake2d": [("id", "integer"), ("rand", "float"), ("presence", "float"),
                   ("flakenormal", "vector3")],
    "ND_flake3d": [("id", "integer"), ("rand", "float"), ("presence", "float"),
                   ("flakenormal", "vector3")],
}

# Node categories that are not probed, with the reason.
SKIP_CATEGORIES = {
    "image": "texture node: not implemented by the interpreter yet (later issue)",
    "tiledimage": "texture node: not implemented by the interpreter yet (later issue)",
    "latlongimage": "texture node: not implemented by the interpreter yet (later issue)",
    "hextiledimage": "texture node: not implemented by the interpreter yet (later issue)",
    "triplanarprojection": "texture node: not implemented by the interpreter yet (later issue)",
    "hextilednormalmap": "texture node: not implemented by the interpreter yet (later issue)",
    "blur": "convolution node: not implemented by the interpreter yet (later issue)",
    "heighttonormal": "convolution node: not implemented by the interpreter yet (later issue)",
    "bump": "convolution node (screen-space derivatives of its height): not implemented by "
            "the interpreter yet (later issue)",
    "geompropvalue": "the reference bake quad has no geometric properties (the reference "
                     "fails to bind i_geomprop_*)",
    "geompropvalueuniform": "string/filename output has no pixel value; the reference quad has "
                            "no geometric properties",
    "geomcolor": "the reference bake quad has no vertex colors (the reference fails to bind "
                 "i_color_0)",
}
SKIP_NODEDEFS = {
    "ND_volumematerial": "volume material: no implementation in the reference GLSL and no "
                         "pixel value",
    "ND_mix_displacementshader": "displacementshader: no reference GLSL implementation and no "
                                 "pixel value",
    "ND_mix_volumeshader": "volumeshader: no reference GLSL implementation and no pixel value",
    "ND_dot_displacementshader": "displacementshader output has no pixel value in the "
                                 "reference bake",
    "ND_dot_volumeshader": "volumeshader output has no pixel value in the reference bake",
    "ND_dot_lightshader": "lightshader output has no pixel value in the reference bake",
}

# Nodedefs that the reference 1.39.5 (the oracle) does not have: the golden is the bake of the
# expression of their reference nodegraph (MaterialX main), written with nodes 1.39.5 has.
EQUIVALENT_COMPONENT = {
    f"ND_{op}component_{t}": (op, t)
    for op in ("min", "max")
    for t in ("color3", "color4", "vector2", "vector3", "vector4")
}
# Shader nodes whose reference bake fails to compile (the GLSL generator emits lighting code,
# `u_numActiveLightSources' undeclared, for a shader-typed node between surface_unlit and the
# output): the golden is the bake of the same closure arithmetic written with color nodes.
EQUIVALENT_SHADER = {
    "ND_mix_surfaceshader": "mx_mix_surfaceshader.glsl: color = mix(bg.color, fg.color, mix) "
                            "of the two surface_unlit colors (emission * emission_color * "
                            "opacity)",
    "ND_dot_surfaceshader": "sourcecode {{in}}: the input shader's color",
}
EQUIVALENT = set(EQUIVALENT_COMPONENT) | set(EQUIVALENT_SHADER)

# Input ranges: (category, input) -> spec, then input -> spec, then DEFAULT_RANGE.
# A spec is (lo, hi) for every lane, a list of (lo, hi) per lane, ("const", "value") for a
# fixed value, "geom" to keep a geometric default unconnected, or ("vary", lo, hi) to drive an
# input whose default is geometric.
DEFAULT_RANGE = (-2.0, 2.0)
NOISE_COORD = ("vary", -4.0, 4.0)
RANGES = {
    # procedural
    ("splitlr", "center"): (0.25, 0.75),
    ("splittb", "center"): (0.25, 0.75),
    ("ramp_gradient", "x"): (-0.25, 1.25),
    ("ramp_gradient", "interval1"): ("const", "0.25"),
    ("ramp_gradient", "interval2"): ("const", "0.75"),
    ("randomfloat", "in"): (-4.0, 4.0),
    ("randomfloat", "min"): (-1.0, 0.0),
    ("randomfloat", "max"): (1.0, 2.0),
    ("randomcolor", "in"): (-4.0, 4.0),
    ("randomcolor", "huelow"): (0.0, 0.25),
    ("randomcolor", "huehigh"): (0.5, 1.0),
    ("randomcolor", "saturationlow"): (0.5, 0.75),
    ("randomcolor", "saturationhigh"): (0.75, 1.0),
    ("randomcolor", "brightnesslow"): (0.25, 0.5),
    ("randomcolor", "brightnesshigh"): (0.75, 1.0),
    # noise
    ("noise2d", "texcoord"): NOISE_COORD,
    ("noise3d", "position"): NOISE_COORD,
    ("fractal2d", "texcoord"): NOISE_COORD,
    ("fractal3d", "position"): NOISE_COORD,
    ("cellnoise2d", "texcoord"): NOISE_COORD,
    ("cellnoise3d", "position"): NOISE_COORD,
    ("worleynoise2d", "texcoord"): NOISE_COORD,
    ("worleynoise3d", "position"): NOISE_COORD,
    ("unifiednoise2d", "texcoord"): ("vary", -2.0, 2.0),
    ("unifiednoise3d", "position"): ("vary", -2.0, 2.0),
    ("noise2d", "amplitude"): (-1.0, 2.0),
    ("noise3d", "amplitude"): (-1.0, 2.0),
    ("fractal2d", "amplitude"): (-1.0, 2.0),
    ("fractal3d", "amplitude"): (-1.0, 2.0),
    ("noise2d", "pivot"): (-0.5, 0.5),
    ("noise3d", "pivot"): (-0.5, 0.5),
    "lacunarity": (1.5, 2.5),
    "diminish": (0.25, 0.75),
    "jitter": (0.25, 1.0),
    # unifiednoise rotates its cells by (jitter - 1) * 90000 degrees: far from 1 the angle is
    # thousands of radians and the result is ill-conditioned (an f32 ulp of the angle moves
    # the point by more than the noise tolerance), so jitter stays within 1/64 of 1 (the
    # closest range whose constants keep 6 significant digits: see snap()).
    ("unifiednoise2d", "jitter"): (0.984375, 1.0),
    ("unifiednoise3d", "jitter"): (0.984375, 1.0),
    ("unifiednoise2d", "freq"): (1.0, 4.0),
    ("unifiednoise3d", "freq"): (1.0, 4.0),
    ("unifiednoise2d", "offset"): (-1.0, 1.0),
    ("unifiednoise3d", "offset"): (-1.0, 1.0),
    "outmin": (-0.5, 0.0),
    "outmax": (0.5, 1.5),
    ("flake2d", "size"): (0.03125, 0.125),
    ("flake3d", "size"): (0.03125, 0.125),
    ("flake2d", "roughness"): (0.0, 0.5),
    ("flake3d", "roughness"): (0.0, 0.5),
    ("flake2d", "coverage"): (0.0, 1.0),
    ("flake3d", "coverage"): (0.0, 1.0),
    # shape
    ("checkerboard", "color1"): (0.0, 1.0),
    ("checkerboard", "color2"): (0.0, 1.0),
    ("checkerboard", "uvtiling"): (2.0, 6.0),
    "uvtiling": (1.0, 4.0),
    "uvoffset": (-0.5, 0.5),
    "thickness": (0.03125, 0.25),
    ("tiledcircles", "size"): (0.25, 0.875),
    ("tiledcloverleafs", "size"): (0.25, 0.875),
    ("tiledhexagons", "size"): (0.25, 0.875),
    ("line", "center"): (-0.25, 0.25),
    ("line", "radius"): (0.03125, 0.25),
    ("line", "point1"): (0.0, 0.5),
    ("line", "point2"): (0.5, 1.0),
    ("circle", "center"): (0.25, 0.75),
    ("cloverleaf", "center"): (0.25, 0.75),
    ("hexagon", "center"): (0.25, 0.75),
    ("circle", "radius"): (0.125, 0.625),
    ("cloverleaf", "radius"): (0.125, 0.625),
    ("hexagon", "radius"): (0.125, 0.625),
    # math
    ("divide", "in2"): (-2.5, 2.5),
    ("modulo", "in1"): (-3.0, 3.0),
    ("modulo", "in2"): (-2.5, 2.5),
    ("fract", "in"): (-3.0, 3.0),
    ("invert", "amount"): (-1.0, 2.0),
    ("floor", "in"): (-3.0, 3.0),
    ("ceil", "in"): (-3.0, 3.0),
    ("round", "in"): (-3.0, 3.0),
    ("power", "in1"): (0.125, 3.0),
    ("power", "in2"): (-2.0, 3.0),
    ("safepower", "in1"): (-2.5, 2.5),
    ("safepower", "in2"): (-2.0, 3.0),
    ("sin", "in"): (-7.0, 7.0),
    ("cos", "in"): (-7.0, 7.0),
    ("tan", "in"): (-1.5, 1.5),
    ("asin", "in"): (-1.0, 1.0),
    ("acos", "in"): (-1.0, 1.0),
    ("sqrt", "in"): (0.0, 4.0),
    ("ln", "in"): (0.0, 5.0),
    ("exp", "in"): (-4.0, 4.0),
    ("clamp", "low"): (-1.0, 0.25),
    ("clamp", "high"): (0.5, 1.5),
    ("trianglewave", "in"): (-3.0, 3.0),
    ("normalmap", "in"): (0.0, 1.0),
    ("normalmap", "scale"): (0.5, 2.0),
    ("rotate2d", "amount"): (-180.0, 180.0),
    ("rotate3d", "amount"): (-180.0, 180.0),
    ("refract", "ior"): (0.5, 2.0),
    ("place2d", "texcoord"): (-1.0, 2.0),
    ("place2d", "pivot"): (-0.5, 0.5),
    ("place2d", "scale"): (0.5, 2.0),
    ("place2d", "rotate"): (-180.0, 180.0),
    ("place2d", "offset"): (-0.5, 0.5),
    # adjustment
    ("contrast", "in"): (-0.5, 1.5),
    ("contrast", "amount"): (0.0, 2.0),
    ("contrast", "pivot"): (0.25, 0.75),
    ("remap", "in"): (-1.0, 2.0),
    ("remap", "inlow"): (-1.0, 0.25),
    ("remap", "inhigh"): (0.75, 2.0),
    ("remap", "outlow"): (-1.0, 1.0),
    ("remap", "outhigh"): (0.0, 3.0),
    ("range", "in"): (-1.0, 2.0),
    ("range", "inlow"): (-1.0, 0.25),
    ("range", "inhigh"): (0.75, 2.0),
    ("range", "gamma"): (0.5, 2.5),
    ("range", "outlow"): (-1.0, 1.0),
    ("range", "outhigh"): (0.0, 3.0),
    ("smoothstep", "in"): (-0.5, 1.5),
    ("smoothstep", "low"): (-0.5, 0.25),
    ("smoothstep", "high"): (0.5, 1.5),
    ("luminance", "in"): (0.0, 1.5),
    "lumacoeffs": (0.0, 1.0),
    ("rgbtohsv", "in"): (-0.25, 1.25),
    ("hsvtorgb", "in"): [(-1.0, 2.0), (0.0, 1.0), (0.0, 1.5), (0.0, 1.0)],
    ("hsvadjust", "in"): (0.0, 1.0),
    ("hsvadjust", "amount"): [(-0.5, 0.5), (0.0, 2.0), (0.0, 2.0)],
    ("saturate", "in"): (0.0, 1.0),
    ("saturate", "amount"): (0.0, 2.0),
    ("colorcorrect", "in"): (0.0, 1.25),
    ("colorcorrect", "hue"): (-0.5, 0.5),
    ("colorcorrect", "saturation"): (0.0, 2.0),
    ("colorcorrect", "gamma"): (0.5, 2.0),
    ("colorcorrect", "lift"): (-0.25, 0.25),
    ("colorcorrect", "gain"): (0.5, 1.5),
    ("colorcorrect", "contrast"): (0.5, 1.5),
    ("colorcorrect", "contrastpivot"): (0.25, 0.75),
    ("colorcorrect", "exposure"): (-1.0, 1.0),
    # compositing
    ("premult", "in"): (0.0, 1.0),
    ("unpremult", "in"): [(0.0, 1.0), (0.0, 1.0), (0.0, 1.0), (0.125, 1.0)],
    "fg": (-0.25, 1.25),
    "bg": (-0.25, 1.25),
    "mix": (0.0, 1.0),
    ("burn", "fg"): (-0.5, 1.5),
    ("dodge", "fg"): (-0.5, 1.5),
    ("disjointover", "fg"): (0.0, 1.0),
    ("disjointover", "bg"): (0.0, 1.0),
    ("in", "fg"): (0.0, 1.0),
    ("in", "bg"): (0.0, 1.0),
    ("mask", "fg"): (0.0, 1.0),
    ("mask", "bg"): (0.0, 1.0),
    ("matte", "fg"): (0.0, 1.0),
    ("matte", "bg"): (0.0, 1.0),
    ("out", "fg"): (0.0, 1.0),
    ("out", "bg"): (0.0, 1.0),
    ("over", "fg"): (0.0, 1.0),
    ("over", "bg"): (0.0, 1.0),
    ("inside", "in"): (-1.0, 2.0),
    ("inside", "mask"): (0.0, 1.0),
    ("outside", "in"): (-1.0, 2.0),
    ("outside", "mask"): (0.0, 1.0),
    ("mix", "fg"): (-1.0, 2.0),
    ("mix", "bg"): (-1.0, 2.0),
    ("mix", "mix"): (-0.25, 1.25),
    # conditional
    "value1": (-1.0, 1.0),
    "value2": (-1.0, 1.0),
    ("switch", "which"): (-1.0, 11.0),
    # shader
    ("surface_unlit", "emission"): (0.0, 2.0),
    ("surface_unlit", "emission_color"): (0.0, 1.0),
    ("surface_unlit", "transmission"): (0.0, 1.0),
    ("surface_unlit", "transmission_color"): (0.0, 1.0),
    ("surface_unlit", "opacity"): (0.0, 1.0),
}

# Fixed representative values of integer, boolean and string inputs that are not left at their
# defaults: (category, input) or input -> value string.
REPRESENTATIVE = {
    ("add", "in1"): "7", ("add", "in2"): "-3",
    ("subtract", "in1"): "7", ("subtract", "in2"): "-3",
    ("switch", "which"): "3",
    ("extract", "index"): "1",
    ("convert", "in"): {"integer": "3", "boolean": "true"},
    ("dot", "in"): {"boolean": "true"},
    ("and", "in1"): "true", ("or", "in1"): "true", ("xor", "in1"): "true",
    ("not", "in"): "true",
    ("randomfloat", "in"): {"integer": "5"},
    ("randomcolor", "in"): {"integer": "5"},
    ("ramp", "num_intervals"): "6",
}
# ramp: ordered intervals (fixed: the control points are not driven).
RAMP_INTERVALS = ["0", "0.1875", "0.375", "0.625", "0.8125", "1", "1", "1", "1", "1"]


def sig_digits(x):
    """Significant decimal digits of the shortest representation of x."""
    m = repr(abs(float(x))).split("e")[0].replace(".", "").lstrip("0").rstrip("0")
    return len(m)


def snap(x):
    """The dyadic value nearest x, with the finest step 2^-k (k <= 12) whose decimal form
    has at most 6 significant digits. The reference's GLSL generator writes document values
    with 6 significant digits (a value of 0.9991455078125 bakes as 0.999146), so every probe
    constant must survive that rounding unchanged."""
    for k in range(12, -1, -1):
        y = round(x * 2 ** k) / 2 ** k
        if sig_digits(y) <= 6:
            return y
    return float(round(x))


def lane_variants(lo, hi, k):
    """Lane k's affine map t -> t*a + b of the range [lo, hi] (t in (0, 1))."""
    w = hi - lo
    a, b = [(w, lo), (-w, hi), (w * 0.75, lo + w * 0.125), (-w * 0.75, hi - w * 0.125)][k % 4]
    return snap(a), snap(b)


def fmt(x):
    assert sig_digits(x) <= 6, f"{x} has more than 6 significant digits"
    s = repr(float(x))
    return s[:-2] if s.endswith(".0") else s


def read_library():
    out = subprocess.run(["cargo", "run", "-q", "--", "library"], cwd=ROOT, check=True,
                         capture_output=True, text=True).stdout
    defs = []
    for line in out.splitlines():
        if not line.strip():
            continue
        parts = line.split("\t")
        name, node, ty = parts[0], parts[1], parts[2]
        inputs = []
        for tok in (parts[3].split(" ") if len(parts) > 3 and parts[3] else []):
            n, rest = tok.split(":", 1)
            t, d = rest.split("=", 1)
            inputs.append((n, t, d))
        defs.append({"name": name, "node": node, "type": ty, "inputs": inputs})
    return defs


def range_for(cat, name):
    if (cat, name) in RANGES:
        return RANGES[(cat, name)]
    if name in RANGES:
        return RANGES[name]
    return DEFAULT_RANGE


class Graph:
    """The XML body of one probe nodegraph."""

    def __init__(self):
        self.lines = []
        self.have_uv = False
        self.driven = 0
        self.unlits = {}  # surface_unlit helper name -> {input: source node}

    def add(self, s):
        self.lines.append("    " + s)

    def coords(self):
        if not self.have_uv:
            self.add('<texcoord name="p_uv" type="vector2" />')
            for i, c in enumerate("uv"):
                self.add(f'<extract name="p_{c}" type="float" nodedef="ND_extract_vector2">'
                         f'<input name="in" type="vector2" nodename="p_uv" />'
                         f'<input name="index" type="integer" value="{i}" /></extract>')
            self.have_uv = True

    def drive(self, prefix, ty, spec):
        """Emits nodes giving a driven value of float-based type `ty`; returns the node name."""
        self.coords()
        n = FLOATS[ty]
        j = self.driven
        self.driven += 1
        lanes = []
        for k in range(n):
            lo, hi = spec[k] if isinstance(spec, list) else spec
            a, b = lane_variants(lo, hi, k)
            t = "p_u" if (j + k) % 2 == 0 else "p_v"
            m, s = f"{prefix}_m{k}", f"{prefix}_a{k}"
            self.add(f'<multiply name="{m}" type="float" nodedef="ND_multiply_float">'
                     f'<input name="in1" type="float" nodename="{t}" />'
                     f'<input name="in2" type="float" value="{fmt(a)}" /></multiply>')
            self.add(f'<add name="{s}" type="float" nodedef="ND_add_float">'
                     f'<input name="in1" type="float" nodename="{m}" />'
                     f'<input name="in2" type="float" value="{fmt(b)}" /></add>')
            lanes.append(s)
        if n == 1:
            return lanes[0]
        comb = {"vector2": ("combine2", "ND_combine2_vector2"),
                "vector3": ("combine3", "ND_combine3_vector3"),
                "color3": ("combine3", "ND_combine3_color3"),
                "vector4": ("combine4", "ND_combine4_vector4"),
                "color4": ("combine4", "ND_combine4_color4")}[ty]
        ins = "".join(f'<input name="in{k + 1}" type="float" nodename="{l}" />'
                      for k, l in enumerate(lanes))
        name = f"{prefix}_vec"
        self.add(f'<{comb[0]} name="{name}" type="{ty}" nodedef="{comb[1]}">{ins}</{comb[0]}>')
        return name

    def drive_matrix(self, prefix, ty):
        """A driven, diagonally dominant matrix made with creatematrix from driven rows."""
        n = MATRICES[ty]
        vt = f"vector{n}"
        rows = []
        for i in range(n):
            spec = [(1.5, 2.5) if k == i else (-0.5, 0.5) for k in range(n)]
            rows.append(self.drive(f"{prefix}_r{i}", vt, spec))
        nd = "ND_creatematrix_vector3_matrix33" if n == 3 else "ND_creatematrix_vector4_matrix44"
        ins = "".join(f'<input name="in{i + 1}" type="{vt}" nodename="{r}" />'
                      for i, r in enumerate(rows))
        if n % 2 == 0:
            self.driven += 1  # the next driven input starts on the other coordinate
        name = f"{prefix}_mat"
        self.add(f'<creatematrix name="{name}" type="{ty}" nodedef="{nd}">{ins}</creatematrix>')
        return name

    def unlit(self, prefix):
        """A driven surface_unlit node (for shader-typed inputs)."""
        ins = []
        srcs = {}
        for (n, t, spec) in [("emission", "float", (0.0, 2.0)),
                             ("emission_color", "color3", (0.0, 1.0)),
                             ("opacity", "float", (0.0, 1.0))]:
            srcs[n] = self.drive(f"{prefix}_{n}", t, spec)
            ins.append(f'<input name="{n}" type="{t}" nodename="{srcs[n]}" />')
        name = f"{prefix}_unlit"
        self.unlits[name] = srcs
        self.add(f'<surface_unlit name="{name}" type="surfaceshader" '
                 f'nodedef="ND_surface_unlit">{"".join(ins)}</surface_unlit>')
        return name


def build_probe(nd):
    """Returns (body lines, outputs [(name, type)], note) of the probe of nodedef `nd`, with
    the node itself named `node`; or raises Skip."""
    cat, name = nd["node"], nd["name"]
    g = Graph()
    g.srcs = {}  # probe node input -> the node driving it
    inputs_xml = []
    notes = []
    for (iname, ity, idefault) in nd["inputs"]:
        spec = range_for(cat, iname)
        rep = REPRESENTATIVE.get((cat, iname), REPRESENTATIVE.get(iname))
        if isinstance(rep, dict):
            rep = rep.get(ity)
        if cat == "ramp" and iname.startswith("interval"):
            k = int(iname[len("interval"):])
            inputs_xml.append(f'<input name="{iname}" type="float" value="{RAMP_INTERVALS[k - 1]}" />')
            continue
        if idefault.startswith("@"):
            if isinstance(spec, tuple) and spec and spec[0] == "vary":
                src = g.drive(f"p_{iname}", ity, (spec[1], spec[2]))
                inputs_xml.append(f'<input name="{iname}" type="{ity}" nodename="{src}" />')
            continue  # geometric default
        if ity in FLOATS:
            if isinstance(spec, tuple) and spec and spec[0] == "const":
                inputs_xml.append(f'<input name="{iname}" type="{ity}" value="{spec[1]}" />')
                continue
            if isinstance(spec, tuple) and spec and spec[0] == "vary":
                spec = (spec[1], spec[2])
            src = g.drive(f"p_{iname}", ity, spec)
            g.srcs[iname] = src
            inputs_xml.append(f'<input name="{iname}" type="{ity}" nodename="{src}" />')
        elif ity in MATRICES:
            src = g.drive_matrix(f"p_{iname}", ity)
            inputs_xml.append(f'<input name="{iname}" type="{ity}" nodename="{src}" />')
        elif ity == "surfaceshader":
            if cat == "surfacematerial" and iname != "surfaceshader":
                continue
            src = g.unlit(f"p_{iname}")
            g.srcs[iname] = src
            inputs_xml.append(f'<input name="{iname}" type="{ity}" nodename="{src}" />')
        elif ity in ("integer", "boolean", "string", "filename"):
            if rep is not None:
                inputs_xml.append(f'<input name="{iname}" type="{ity}" value="{rep}" />')
        else:
            pass  # displacementshader / volumeshader inputs stay unconnected
    ty = nd["type"]
    if name in MULTI_OUTPUTS:
        node_ty = "multioutput"
        outs = [(o, t, f'nodename="node" output="{o}"') for o, t in MULTI_OUTPUTS[name]]
    else:
        node_ty = ty
        outs = [("out", ty, 'nodename="node"')]
    body_node = (f'<{cat} name="node" type="{node_ty}" nodedef="{name}">'
                 + "".join(inputs_xml) + f"</{cat}>")
    outputs = []
    out_lines = []
    for (o, t, src) in outs:
        if t in MATRICES:
            n = MATRICES[t]
            for r in range(n):
                en = f"p_row{r}"
                out_lines.append(
                    f'<extract name="{en}" type="vector{n}" nodedef="ND_extract_{t}">'
                    f'<input name="in" type="{t}" nodename="node" />'
                    f'<input name="index" type="integer" value="{r}" /></extract>')
                out_lines.append(f'<output name="out_r{r}" type="vector{n}" nodename="{en}" />')
                outputs.append((f"out_r{r}", f"vector{n}"))
            notes.append("matrix output probed through its rows (extract)")
        else:
            out_lines.append(f'<output name="{o}" type="{t}" {src} />')
            outputs.append((o, t))
    if ty in ("surfaceshader", "material"):
        notes.append("shader output: the reference bakes (color, 1)")
    return g, body_node, out_lines, outputs, notes


def equivalent_node(nd, g):
    """The oracle-side replacement of the probe node (named `node`) for a nodedef the reference
    cannot bake itself, written with the reference's own formula and nodes it has."""
    name = nd["name"]
    lines = []
    if name in EQUIVALENT_COMPONENT:  # the expression of the reference (main) nodegraph
        op, t = EQUIVALENT_COMPONENT[name]
        src = g.srcs["in"]
        n = FLOATS[t]
        for i in range(n):
            lines.append(f'<extract name="p_c{i}" type="float" nodedef="ND_extract_{t}">'
                         f'<input name="in" type="{t}" nodename="{src}" />'
                         f'<input name="index" type="integer" value="{i}" /></extract>')

        def f(name, a, b):
            lines.append(f'<{op} name="{name}" type="float" nodedef="ND_{op}_float">'
                         f'<input name="in1" type="float" nodename="{a}" />'
                         f'<input name="in2" type="float" nodename="{b}" /></{op}>')

        if n == 2:
            f("node", "p_c0", "p_c1")
        elif n == 3:
            f("p_c01", "p_c0", "p_c1")
            f("node", "p_c01", "p_c2")
        else:
            f("p_c01", "p_c0", "p_c1")
            f("p_c23", "p_c2", "p_c3")
            f("node", "p_c01", "p_c23")
        return lines

    def unlit_color(shader, prefix):
        # mx_surface_unlit.glsl: color = emission * emission_color * opacity
        s = g.unlits[shader]
        lines.append(f'<multiply name="{prefix}0" type="color3" nodedef="ND_multiply_color3FA">'
                     f'<input name="in1" type="color3" nodename="{s["emission_color"]}" />'
                     f'<input name="in2" type="float" nodename="{s["emission"]}" /></multiply>')
        lines.append(f'<multiply name="{prefix}" type="color3" nodedef="ND_multiply_color3FA">'
                     f'<input name="in1" type="color3" nodename="{prefix}0" />'
                     f'<input name="in2" type="float" nodename="{s["opacity"]}" /></multiply>')
        return prefix

    def emit(color):
        # An unlit shader whose color is exactly `color` (emission 1, opacity 1).
        lines.append(f'<surface_unlit name="node" type="surfaceshader" nodedef="ND_surface_unlit">'
                     f'<input name="emission_color" type="color3" nodename="{color}" />'
                     f'</surface_unlit>')

    if name == "ND_dot_surfaceshader":  # sourcecode "{{in}}": the shader itself
        emit(unlit_color(g.srcs["in"], "p_inc"))
    elif name == "ND_mix_surfaceshader":  # mx_mix_surfaceshader.glsl: mix(bg.color, fg.color, w)
        fg = unlit_color(g.srcs["fg"], "p_fgc")
        bg = unlit_color(g.srcs["bg"], "p_bgc")
        lines.append(f'<mix name="p_mixc" type="color3" nodedef="ND_mix_color3">'
                     f'<input name="fg" type="color3" nodename="{fg}" />'
                     f'<input name="bg" type="color3" nodename="{bg}" />'
                     f'<input name="mix" type="float" nodename="{g.srcs["mix"]}" /></mix>')
        emit("p_mixc")
    return lines


def short_error(e):
    """The first line of an oracle error plus its first compiler message."""
    lines = [l.strip() for l in e.splitlines() if l.strip()]
    first = lines[0] if lines else e
    detail = next((l.split("error:", 1)[1].strip() for l in lines[1:] if "error:" in l), "")
    return f"{first} ({detail})" if detail else first


def nodegraph(ngname, lines):
    return [f'  <nodegraph name="{ngname}">'] + lines + ["  </nodegraph>"]


def document(blocks, comment=None):
    head = ['<?xml version="1.0"?>']
    if comment:
        head.append(f"<!-- {comment} -->")
    head.append('<materialx version="1.39">')
    return "\n".join(head + blocks + ["</materialx>", ""])


def bake(docs, python, oracle, jobs):
    """Bakes oracle documents [(path, outdir)] with at most `jobs` concurrent processes;
    returns {outdir: index.json contents}."""
    pending = list(docs)
    running = []
    results = {}
    while pending or running:
        while pending and len(running) < jobs:
            path, outdir = pending.pop(0)
            cmd = ["xvfb-run", "-a", python, oracle, "bake", path, "--size", str(SIZE),
                   "--outdir", outdir]
            log = open(outdir + ".log", "w")
            running.append((subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT),
                            outdir, log))
            time.sleep(2)  # xvfb-run -a picks a free display; do not race two starts
        for item in list(running):
            p, outdir, log = item
            if p.poll() is not None:
                log.close()
                running.remove(item)
                idx = os.path.join(outdir, "index.json")
                if p.returncode != 0 or not os.path.exists(idx):
                    sys.exit(f"oracle failed on {outdir}: see {outdir}.log")
                with open(idx) as f:
                    results[outdir] = json.load(f)
                print(f"baked {os.path.basename(outdir)}", file=sys.stderr)
        time.sleep(0.2)
    return results


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--python", default="/opt/mxref/bin/python")
    ap.add_argument("--oracle", default=os.path.join(ROOT, "..", "shared", "oracle", "mxref.py"))
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--no-bake", action="store_true")
    ap.add_argument("--chunk", type=int, default=60, help="probes per oracle document")
    a = ap.parse_args()

    defs = read_library()
    os.makedirs(GOLDEN, exist_ok=True)
    for f in os.listdir(PROBES):
        if f.endswith(".mtlx"):
            os.remove(os.path.join(PROBES, f))
    rows = []  # (nodedef, node, status, outputs, reason)
    probes = []  # (nd, body lines, outputs, oracle lines, notes)
    for nd in defs:
        name, cat, ty = nd["name"], nd["node"], nd["type"]
        reason = SKIP_NODEDEFS.get(name) or SKIP_CATEGORIES.get(cat)
        if reason is None and ty in ("string", "filename"):
            reason = f"{ty} output has no pixel value"
        if reason is not None:
            rows.append([name, cat, "not-probed", "", reason])
            continue
        g, body_node, out_lines, outputs, notes = build_probe(nd)
        for (_, t) in outputs:
            assert t in BAKEABLE, (name, t)
        lines = g.lines + ["    " + body_node] + ["    " + l for l in out_lines]
        if name in EQUIVALENT:
            oracle = g.lines + ["    " + l for l in equivalent_node(nd, g)] + \
                ["    " + l for l in out_lines]
            if name in EQUIVALENT_COMPONENT:
                notes.append("the reference 1.39.5 lacks this nodedef: the golden is the bake "
                             "of its reference nodegraph's expression (extract + " +
                             EQUIVALENT_COMPONENT[name][0] + ")")
            else:
                notes.append("the reference GLSL of this node inside a bakeable output does "
                             "not compile (u_numActiveLightSources undeclared): the golden is "
                             "the bake of the same closure arithmetic with color nodes (" +
                             EQUIVALENT_SHADER[name] + "), output through surface_unlit")
        else:
            oracle = lines
        with open(os.path.join(PROBES, name + ".mtlx"), "w") as f:
            f.write(document(nodegraph("probe", lines),
                             f"probe of {name}: generated by scripts/make_probes.py"))
        probes.append((nd, outputs, oracle, notes))

    baked = {}
    if not a.no_bake:
        for f in os.listdir(GOLDEN):
            os.remove(os.path.join(GOLDEN, f))
        tmp = tempfile.mkdtemp(prefix="mxprobes_")
        docs = []
        for c in range(0, len(probes), a.chunk):
            blocks = []
            for (nd, outputs, oracle, notes) in probes[c:c + a.chunk]:
                blocks += nodegraph("P_" + nd["name"], oracle)
            path = os.path.join(tmp, f"chunk{c // a.chunk:03}.mtlx")
            with open(path, "w") as f:
                f.write(document(blocks))
            docs.append((path, path[:-5]))
        results = bake(docs, a.python, a.oracle, a.jobs)
        for outdir, index in results.items():
            for key, v in index.items():
                ng, out = key.split("/", 1)
                baked[(ng[2:], out)] = (v, os.path.join(outdir, f"{ng}__{out}.exr"))
    for (nd, outputs, oracle, notes) in probes:
        name = nd["name"]
        missing = []
        for (o, _) in outputs:
            gold = os.path.join(GOLDEN, f"{name}__{o}.exr")
            if a.no_bake:
                if not os.path.exists(gold):
                    missing.append(f"{o}: no golden (run without --no-bake)")
                continue
            v, path = baked.get((name, o), ({"status": "error", "error": "not baked"}, None))
            if v["status"] != "ok" or not os.path.exists(path):
                missing.append(f"{o}: {short_error(v.get('error', 'no image'))}")
            else:
                shutil.copyfile(path, gold)
        if missing:
            for (o, _) in outputs:
                p = os.path.join(GOLDEN, f"{name}__{o}.exr")
                if os.path.exists(p) and not a.no_bake:
                    os.remove(p)
            rows.append([name, nd["node"], "not-probed", ",".join(o for o, _ in outputs),
                         "reference bake failed: " + "; ".join(missing)])
        else:
            rows.append([name, nd["node"], "probed", ",".join(o for o, _ in outputs),
                         "; ".join(notes)])
    if not a.no_bake:
        shutil.rmtree(tmp)
    order = {nd["name"]: i for i, nd in enumerate(defs)}
    rows.sort(key=lambda r: order[r[0]])
    with open(os.path.join(PROBES, "index.tsv"), "w") as f:
        f.write("# nodedef\tnode\tstatus\toutputs\treason (generated by scripts/make_probes.py)\n")
        for r in rows:
            f.write("\t".join(r) + "\n")
    n = sum(1 for r in rows if r[2] == "probed")
    print(f"{n} probed / {len(rows)} nodedefs", file=sys.stderr)


if __name__ == "__main__":
    main()
