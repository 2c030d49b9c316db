#!/usr/bin/env python3
"""Generates runtime/tests/data/cm_golden.tsv: the reference's colour-space transforms (cmlib)
of a few test colours, for every cmlib colour-space name and a list of candidate aliases.

Usage, from the repository root (needs ../shared/oracle and the oracle's venv with MaterialX,
numpy and OpenEXR, see ../shared/oracle/README.md; xvfb-run):

    python3 scripts/make_cm_golden.py [--python /opt/mxref/bin/python]
                                      [--oracle ../shared/oracle/mxref.py]

What it does:
- writes a document (in a temporary folder) with colorspace="lin_rec709" and, for every name in
  NAMES and every colour in VALUES, a top-level `<constant type="color3">` whose `value` input
  carries `colorspace="<name>"`, and an `<output>` for it;
- bakes it with the oracle at 1 x 1, with one addition: the oracle's GLSL generator as shipped
  has no colour management system, so it never inserts a colour transform (a value input or an
  image file input with a colorspace bakes unchanged). scripts/mxref_cms.py runs the unmodified
  oracle script with MaterialX's own DefaultColorManagementSystem (loaded with the same
  libraries, including cmlib) set on every generator it creates, which is what MaterialXView and
  the render tests do. With it, value inputs get the cmlib transform node inserted after them;
- for one colour of every name, generates the pixel shader the same way and records which cmlib
  transform function (`NG_<space>_to_lin_rec709_color3`) the generator inserted, or `-`;
- reads the 1 x 1 EXRs and writes one row per (name, colour): name, the input colour (the
  value string of the document), the reference's result (float32, printed with 9 significant
  digits, so it round-trips), and the transform inserted;
- checks (and prints) how the reference evaluates srgb_texture's `mix(lin, pw, isAbove)`: on
  inputs x paired with rec709_display(v), v the power segment's base (see mix_pairs), it must
  give pw exactly, i.e. the mix with a 0/1 weight is compiled to a select, as cm.rs assumes.
  These bakes are not written to the table.

The reference's GLSL generator prints every float (uniform values and nodegraph constants alike)
with 6 digits after the decimal point: the value 0.0764675 reaches the shader as 0.076468 and
1e-7 as 0.000000, and the cmlib matrices are used rounded to 6 decimals (1.705050992658 becomes
1.705051). So every test colour here has at most 6 decimals (checked below), and mxjit's cm.rs
uses the matrices as the reference renders them.
"""

import argparse
import json
import os
import random
import struct
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT = os.path.join(ROOT, "runtime", "tests", "data", "cm_golden.tsv")
# Runs the oracle with the DefaultColorManagementSystem (see its docstring).
SHIM = os.path.join(ROOT, "scripts", "mxref_cms.py")

# The cmlib source spaces (cmlib_defs.mtlx: <space>_to_lin_rec709) and the working space.
CANONICAL = [
    "lin_rec709", "g18_rec709", "g22_rec709", "rec709_display", "acescg", "g22_ap1",
    "srgb_texture", "lin_adobergb", "adobergb", "lin_displayp3", "srgb_displayp3",
]
# Candidate aliases: names from the specification's list that have no cmlib nodedef of their
# own, the names the testsuite uses, OCIO-style and case variants, and plain unknown names.
CANDIDATES = [
    "gamma18", "gamma22", "gamma24", "lin_ap1", "lin_srgb", "g18_ap1", "g24_rec709",
    "srgb", "linear", "raw", "none", "ACEScg", "SRGB_TEXTURE", "Lin_Rec709", "lin_p3",
    "rec709", "scene_linear", "no_such_space",
]
NAMES = CANONICAL + CANDIDATES

# Test colours: at most 6 decimals each (see above).
VALUES = [
    "0, 0, 0",
    "0.000001, 0.000002, 0.000005",
    "0.003, 0.003131, 0.004",
    "0.04, 0.04045, 0.0405",
    "0.18, 0.18, 0.18",
    "0.5, 0.5, 0.5",
    "1, 1, 1",
    "2, 2, 2",
    "10, 10, 10",
    "-0.5, -0.04, -1",
    "-0.2, 0.3, 1.5",
    "0.9, -0.02, 0.25",
    "1, 0, 0",
    "0, 1, 0",
    "0, 0, 1",
    "1000, 0.75, 0.123456",
    "1e30, -1e30, 3e38",
    # Overflow to +inf in the gamma / sRGB step before a matrix: shows whether the matrix's zero
    # coefficients still multiply (0 * inf = NaN) or are folded away.
    "1e30, 0.5, 0.25",
    "0.5, 0.25, 1e30",
    # The linear segment of srgb_texture at inputs where x / 12.92 and x * (1 / 12.92) differ in
    # float32: shows that the reference divides.
    "0.003334, 0.004569, 0.024609",
    "-0.230173, 0.016833, -0.011782",
]
# And a few pseudo-random colors (fixed seed): they pin the matrices' summation order, which the
# f32 results must reproduce bit for bit.
_rng = random.Random(1839)
VALUES += [", ".join("%.6f" % _rng.uniform(-0.5, 4.0) for _ in range(3)) for _ in range(8)]


def f32(x):
    """x rounded to float32 (correctly rounded; for one +, -, *, / of float32 operands done in
    double, the result rounded again, the double rounding is innocuous)."""
    return struct.unpack("<f", struct.pack("<f", x))[0]


def mix_pairs(n):
    """Inputs x above the sRGB threshold paired with v = max(x + 0.055, 0) / 1.055 (in f32),
    where v is a 6-decimal value too, so the reference computes pow(v, 2.4) both inside
    srgb_texture(x) and as rec709_display(v); chosen where lin + 1 * (pw - lin), the usual
    lowering of mix(lin, pw, 1), is not pw (with pow computed here)."""
    pairs, i = [], 0
    while len(pairs) < n and i < 10**6:
        i += 1
        x = f32(float("%.6f" % (0.05 + (i * 0.6180339887 % 1.0) * 2.9)))
        v = f32(f32(x + f32(0.055)) / f32(1.055))
        if f32(float("%.6f" % v)) != v:
            continue
        y, lin = f32(v ** f32(2.4)), f32(x / f32(12.92))
        if f32(lin + f32(y - lin)) != y:
            pairs.append(("%.6f" % x, "%.6f" % v))
    return pairs

READER = r'''
import json, os, re, sys
import numpy as np
import OpenEXR
import MaterialX as mx
import MaterialX.PyMaterialXGenShader as gs
import MaterialX.PyMaterialXGenGlsl as gg
doc_path, out_dir, probe_list = sys.argv[1], sys.argv[2], sys.argv[3].split(",")
index = json.load(open(os.path.join(out_dir, "index.json")))
lib = mx.createDocument()
search = mx.FileSearchPath(os.path.dirname(mx.__file__))
mx.loadLibraries(mx.getDefaultDataLibraryFolders(), search, lib)
doc = mx.createDocument()
mx.readFromXmlFile(doc, doc_path)
doc.setDataLibrary(lib)
result = {"version": mx.getVersionString(), "pixels": {}, "inserted": {}, "status": index}
for key, st in index.items():
    if st["status"] != "ok":
        continue
    with OpenEXR.File(os.path.join(out_dir, key + ".exr")) as f:
        px = np.asarray(f.channels()["RGBA"].pixels, dtype=np.float32).reshape(-1, 4)[0]
    result["pixels"][key] = ["%.9g" % float(v) for v in px[:3]]
for key in probe_list:
    gen = gg.GlslShaderGenerator.create()
    cms = gs.DefaultColorManagementSystem.create(gen.getTarget())
    cms.loadLibrary(lib)
    gen.setColorManagementSystem(cms)
    ctx = gs.GenContext(gen)
    ctx.registerSourceCodeSearchPath(search)
    ctx.getOptions().targetColorSpaceOverride = "lin_rec709"
    src = gen.generate("ref", doc.getDescendant(key), ctx).getSourceCode(gs.PIXEL_STAGE)
    # The call in main() (a nodegraph transform may call others, e.g. g22_ap1 calls acescg).
    found = sorted(set(re.findall(r"NG_(\w+_to_lin_rec709)_color3\(\w+_cm_in\b", src)))
    result["inserted"][key] = found
# The reference prints floats with 6 decimals: check every test value survives that.
for v in sys.argv[4].split(";"):
    for c in v.split(","):
        x = np.float32(float(c))
        if np.float32(float("%.6f" % float(x))) != x:
            result.setdefault("not_on_grid", []).append(c.strip())
print(json.dumps(result))
'''


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--python", default="/opt/mxref/bin/python")
    ap.add_argument("--oracle", default=os.path.join(ROOT, "..", "shared", "oracle", "mxref.py"))
    a = ap.parse_args()
    if not os.path.exists(a.oracle):
        sys.exit(f"oracle not found: {a.oracle}")
    tmp = tempfile.mkdtemp(prefix="cm_golden_")
    doc = os.path.join(tmp, "cm.mtlx")
    lines = ['<?xml version="1.0"?>', '<materialx version="1.39" colorspace="lin_rec709">']
    for n, name in enumerate(NAMES):
        for k, value in enumerate(VALUES):
            lines.append(f'  <constant name="c_{n}_{k}" type="color3">')
            lines.append(f'    <input name="value" type="color3" value="{value}" '
                         f'colorspace="{name}" />')
            lines.append('  </constant>')
            lines.append(f'  <output name="o_{n}_{k}" type="color3" nodename="c_{n}_{k}" />')
    pairs = mix_pairs(40)
    for i, (x, v) in enumerate(pairs):
        for tag, cs, val in (("s", "srgb_texture", x), ("g", "rec709_display", v)):
            lines.append(f'  <constant name="m{tag}_{i}" type="color3">')
            lines.append(f'    <input name="value" type="color3" value="{val}, {val}, {val}" '
                         f'colorspace="{cs}" />')
            lines.append('  </constant>')
            lines.append(f'  <output name="om{tag}_{i}" type="color3" nodename="m{tag}_{i}" />')
    lines.append('</materialx>')
    with open(doc, "w") as f:
        f.write("\n".join(lines) + "\n")
    reader = os.path.join(tmp, "reader.py")
    with open(reader, "w") as f:
        f.write(READER)
    bake = os.path.join(tmp, "bake")
    log = os.path.join(tmp, "bake.log")
    with open(log, "w") as f:
        done = subprocess.run(["xvfb-run", "-a", a.python, SHIM, os.path.abspath(a.oracle), "bake",
                               doc, "--size", "1", "--outdir", bake], stdout=f,
                              stderr=subprocess.STDOUT)
    if done.returncode != 0:
        sys.exit(f"the oracle failed, see {log}")
    warned = set()
    with open(log) as f:
        for line in f:
            if line.startswith("Unsupported color space transform from "):
                warned.add(line.split()[5])
    probes = ",".join(f"o_{n}_6" for n in range(len(NAMES)))
    out = subprocess.run([a.python, reader, doc, bake, probes, ";".join(VALUES)], check=True,
                         stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True).stdout
    res = json.loads(out)
    if res.get("not_on_grid"):
        sys.exit(f"test values the reference would round to 6 decimals: {res['not_on_grid']}")
    rows = []
    summary = []
    for n, name in enumerate(NAMES):
        ins = res["inserted"].get(f"o_{n}_6")
        if ins is None:
            sys.exit(f"no shader for {name}: {res['status'].get(f'o_{n}_6')}")
        if len(ins) > 1:
            sys.exit(f"{name}: several transforms inserted: {ins}")
        transform = ins[0] if ins else "-"
        note = " (generator: 'Unsupported color space transform')" if name in warned else ""
        summary.append(f"{name:>16} -> {transform}{note}")
        for k, value in enumerate(VALUES):
            key = f"o_{n}_{k}"
            px = res["pixels"].get(key)
            if px is None:
                sys.exit(f"{name} {value}: not baked: {res['status'].get(key)}")
            comps = [c.strip() for c in value.split(",")]
            rows.append("\t".join([name] + comps + px + [transform]))
    os.makedirs(os.path.dirname(OUT), exist_ok=True)
    with open(OUT, "w") as f:
        f.write("# Generated by scripts/make_cm_golden.py; do not edit. Reference: MaterialX "
                f"{res['version']} GLSL (oracle, llvmpipe, 1 x 1 bake)\n")
        f.write("# with the DefaultColorManagementSystem, document colorspace lin_rec709; one "
                "constant color3 per row whose value input has colorspace=<name>.\n")
        f.write("# transform: the cmlib function the generator inserted (- = none).\n")
        f.write("name\tin_r\tin_g\tin_b\tref_r\tref_g\tref_b\ttransform\n")
        for r in rows:
            f.write(r + "\n")
    # How the reference evaluates srgb_texture's mix(lin, pw, isAbove) with isAbove = 1.
    select = fast = 0
    for i, (x, _) in enumerate(pairs):
        got = f32(float(res["pixels"][f"oms_{i}"][0]))
        pw = f32(float(res["pixels"][f"omg_{i}"][0]))
        lin = f32(f32(float(x)) / f32(12.92))
        select += got == pw
        fast += got == f32(lin + f32(pw - lin))
    summary.append(f"srgb_texture above the threshold, {len(pairs)} inputs: the reference gives "
                   f"pw exactly (a select) {select} times, lin + (pw - lin) {fast} times")
    if select != len(pairs):
        sys.exit("\n".join(summary) + "\nsrgb_texture's mix is not a select: update cm.rs")
    print("\n".join(summary))
    print(f"wrote {len(rows)} rows to {os.path.relpath(OUT, ROOT)}")


main()
