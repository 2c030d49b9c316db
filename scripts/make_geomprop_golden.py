#!/usr/bin/env python3
"""Generates the golden data of the defaultgeomprop rule: for every stdlib nodedef with an input
that declares `defaultgeomprop`, a small document with one node whose geometric inputs are
absent and one whose geometric inputs carry literal values, both baked by the reference oracle
(MaterialX GLSL on Mesa llvmpipe).

The rule measured on the reference (MaterialX 1.39.5, ShaderGraph::createNode): an input whose
nodedef declares `defaultgeomprop` and that is not connected (no `nodename`/`output`, no
`interfacename`) takes the geometric property, whatever literal `value` the instance gives. So
the two bakes of each document are expected to be equal.

Usage, from the repository root (needs ../shared/oracle and the oracle's venv, see
../shared/oracle/README.md; plain python3 runs it, the venv's python reads the EXRs):

    python3 scripts/make_geomprop_golden.py      # regenerate documents, textures, goldens, index
    options: --defs ../shared/reference/stdlib/stdlib_defs.mtlx  --python /opt/mxref/bin/python
             --oracle ../shared/oracle/mxref.py  --jobs 1

The nodedef list is parsed at run time from the reference stdlib_defs.mtlx (--defs, relative
to the repository root); that file is only read, never copied: what is committed is what this
script writes.

What it writes (everything is regenerated; stale files are removed):
- tests/data/geomprop/<NODEDEF>.mtlx: a nodegraph `geomprop` with two nodes of that nodedef
  (chosen with `nodedef=`): `n_absent`, with every defaultgeomprop input absent, and
  `n_literal`, with every defaultgeomprop input given a literal (texcoord "0.3, 0.7", position
  "0.25, -0.5, 0.125", normal/tangent/bitangent "0, 0, 0"); outputs `absent` and `literal`
  (flake2d/flake3d: their `flakenormal` output). The other inputs keep their defaults except
  where a default makes the output constant or trivial (OVERRIDES below): ramps and splits get
  distinct values, noises an amplitude or frequency, shapes a tiling, reflect/refract/normalmap
  a varying `in`, bump/heighttonormal a height u*u + v*v (dotproduct of a texcoord node with
  itself), texture nodes a 16 x 16 PNG written by this script.
- tests/data/geomprop/geomprop_gradient.png, geomprop_normal.png: those textures (16 x 16 RGBA
  8-bit, smooth gradients; every texel value is exact in 8 bits).
- tests/data/geomprop/golden/<NODEDEF>__absent.exr, __literal.exr: the reference bakes
  (float32 RGBA, ZIP, rows top to bottom, bake convention of ../shared/oracle/README.md) at
  8 x 8, and at 16 x 16 (the textures' size, so filtering does not blur) for texture nodes
  (64 x 64 for the hex-tiled ones, see HEX_SIZE).
  Only the 14 x 14 interior of those is texel-exact: on the outer ring of pixels the
  reference samples a blend with mip level 1 (with periodic addressing, of the opposite
  edge too), whatever the filtertype (closest included); compare the interior only.
- tests/data/geomprop/index.tsv: nodedef, bake size, the inputs given literals, status
  (ok / failed: reason), max |absent - literal| over all pixels and channels (NaN equal to
  NaN only), and a note (rule holds / differs; whether the absent output is constant).

At the end it prints which nodedefs the reference bakes with literal == absent (the rule holds)
and which not.
"""

import argparse
import json
import os
import shutil
import struct
import subprocess
import sys
import tempfile
import time
import xml.etree.ElementTree as ET
import zlib

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT = os.path.join(ROOT, "tests", "data", "geomprop")
GOLDEN = os.path.join(OUT, "golden")
GRAPH = "geomprop"
SIZE = 8
TEX_SIZE = 16
# The hex-tiled nodes are baked at 64 x 64 (the texture magnified, level 0): in 2 x 2 quads
# that straddle a tile seam the reference samples a coarse mip level (tests compare outside
# the 4 x 4 blocks holding such quads, common::golden::hex_seam_blocks), and at 16 x 16
# every block holds one.
HEX_SIZE = 64
HEX_CATEGORIES = {"hextiledimage", "hextilednormalmap"}
GRADIENT = "geomprop_gradient.png"
NORMAL_TEX = "geomprop_normal.png"

LANES = {"float": 1, "vector2": 2, "vector3": 3, "vector4": 4, "color3": 3, "color4": 4}

# Literal per geometric property (by the defaultgeomprop name).
LITERALS = {
    "UV0": "0.3, 0.7",
    "Pobject": "0.25, -0.5, 0.125",
    "Pworld": "0.25, -0.5, 0.125",
    "Nobject": "0, 0, 0",
    "Nworld": "0, 0, 0",
    "Tobject": "0, 0, 0",
    "Tworld": "0, 0, 0",
    "Bobject": "0, 0, 0",
    "Bworld": "0, 0, 0",
}

# The output baked for nodedefs with several outputs.
PICK_OUTPUT = {"flake2d": "flakenormal", "flake3d": "flakenormal"}

# Categories baked at the texture's size, and the texture each `filename` input gets.
TEXTURE_CATEGORIES = {
    "image": GRADIENT,
    "tiledimage": GRADIENT,
    "hextiledimage": GRADIENT,
    "triplanarprojection": GRADIENT,
    "hextilednormalmap": NORMAL_TEX,
}


def lanes(ty, values):
    """The value string of type `ty` with lanes taken from `values` (cycled)."""
    n = LANES[ty]
    return ", ".join(values[k % len(values)] for k in range(n))


# Input overrides: category -> {input: per-type values (list of lane strings) or a fixed
# string, or ("node", helper) for a connection to a helper node (HELPERS below)}.
LO = ["0.125", "0.875", "0.25", "1"]
HI = ["0.875", "0.125", "1", "0.5"]
MID1 = ["0.5", "0.25", "0.75", "1"]
MID2 = ["0.25", "1", "0.5", "0.75"]
OVERRIDES = {
    "ramplr": {"valuel": LO, "valuer": HI},
    "ramptb": {"valuet": LO, "valueb": HI},
    "splitlr": {"valuel": LO, "valuer": HI},
    "splittb": {"valuet": LO, "valueb": HI},
    "ramp4": {"valuetl": LO, "valuetr": HI, "valuebl": MID1, "valuebr": MID2},
    "noise2d": {"amplitude": ["2"]},
    "noise3d": {"amplitude": ["2"]},
    "fractal2d": {"amplitude": ["2"]},
    "fractal3d": {"amplitude": ["2"]},
    "unifiednoise2d": {"freq": ["4"]},
    "unifiednoise3d": {"freq": ["4"]},
    "flake2d": {"size": "0.125"},
    "flake3d": {"size": "0.25"},
    "grid": {"uvtiling": ["3"], "thickness": "0.25"},
    "crosshatch": {"uvtiling": ["3"], "thickness": "0.25"},
    "tiledcircles": {"uvtiling": ["2"]},
    "tiledcloverleafs": {"uvtiling": ["2"]},
    "tiledhexagons": {"uvtiling": ["2"]},
    "normalmap": {"in": ("node", "h_nmap")},
    "hextilednormalmap": {},
    "reflect": {"in": ("node", "h_dir")},
    "refract": {"in": ("node", "h_dir"), "ior": "1.5"},
    "bump": {"height": ("node", "h_height")},
    "heighttonormal": {"in": ("node", "h_height")},
}

# Helper nodes (lines of the nodegraph) a connection override needs, in emission order.
HELPERS = {
    # (u, v, 0.8): a non-flat tangent-space normal (2 in - 1 = (2u - 1, 2v - 1, 0.6)).
    "h_nmap": [
        '<texcoord name="h_uvw" type="vector3" nodedef="ND_texcoord_vector3" />',
        '<add name="h_nmap" type="vector3" nodedef="ND_add_vector3">'
        '<input name="in1" type="vector3" nodename="h_uvw" />'
        '<input name="in2" type="vector3" value="0, 0, 0.8" /></add>',
    ],
    # (2u - 1, 2v - 1, -1): an incident direction that varies over the image.
    "h_dir": [
        '<texcoord name="h_uvw" type="vector3" nodedef="ND_texcoord_vector3" />',
        '<multiply name="h_dir2" type="vector3" nodedef="ND_multiply_vector3">'
        '<input name="in1" type="vector3" nodename="h_uvw" />'
        '<input name="in2" type="vector3" value="2, 2, 0" /></multiply>',
        '<add name="h_dir" type="vector3" nodedef="ND_add_vector3">'
        '<input name="in1" type="vector3" nodename="h_dir2" />'
        '<input name="in2" type="vector3" value="-1, -1, -1" /></add>',
    ],
    # u*u + v*v from a texcoord node of its own (not the tested input).
    "h_height": [
        '<texcoord name="h_uv" type="vector2" nodedef="ND_texcoord_vector2" />',
        '<dotproduct name="h_height" type="float" nodedef="ND_dotproduct_vector2">'
        '<input name="in1" type="vector2" nodename="h_uv" />'
        '<input name="in2" type="vector2" nodename="h_uv" /></dotproduct>',
    ],
}


def read_defs(path):
    """[(nodedef name, category, [input elements], [(output name, type)])] of the nodedefs with
    at least one defaultgeomprop input, in file order."""
    root = ET.parse(path).getroot()
    defs = []
    for nd in root.iter("nodedef"):
        inputs = nd.findall("input")
        if not any("defaultgeomprop" in i.attrib for i in inputs):
            continue
        outs = [(o.get("name"), o.get("type")) for o in nd.findall("output")]
        defs.append((nd.get("name"), nd.get("node"), inputs, outs))
    return defs


def build(name, cat, inputs, outs):
    """Returns (document text, [geomprop input names], bake size)."""
    over = OVERRIDES.get(cat, {})
    helpers = []
    common = []  # input lines shared by both nodes
    geom = []
    for i in inputs:
        iname, ity = i.get("name"), i.get("type")
        if "defaultgeomprop" in i.attrib:
            geom.append((iname, ity, i.get("defaultgeomprop")))
            continue
        if ity == "filename" and cat in TEXTURE_CATEGORIES:
            common.append(f'<input name="{iname}" type="filename" '
                          f'value="{TEXTURE_CATEGORIES[cat]}" />')
            continue
        if iname not in over:
            continue
        v = over[iname]
        if isinstance(v, tuple):
            for line in HELPERS[v[1]]:
                if line not in helpers:
                    helpers.append(line)
            common.append(f'<input name="{iname}" type="{ity}" nodename="{v[1]}" />')
        else:
            val = v if isinstance(v, str) else lanes(ity, v)
            common.append(f'<input name="{iname}" type="{ity}" value="{val}" />')
    literal = [f'<input name="{g}" type="{t}" value="{LITERALS[p]}" />' for g, t, p in geom]
    if len(outs) == 1:
        node_ty, out_name, out_ty = outs[0][1], None, outs[0][1]
    else:
        out_name = PICK_OUTPUT[cat]
        node_ty, out_ty = "multioutput", dict(outs)[out_name]
    lines = list(helpers)
    for tag, extra in (("absent", []), ("literal", literal)):
        lines.append(f'<{cat} name="n_{tag}" type="{node_ty}" nodedef="{name}">'
                     + "".join(common + extra) + f"</{cat}>")
    for tag in ("absent", "literal"):
        sel = f' output="{out_name}"' if out_name else ""
        lines.append(f'<output name="{tag}" type="{out_ty}" nodename="n_{tag}"{sel} />')
    size = HEX_SIZE if cat in HEX_CATEGORIES else TEX_SIZE if cat in TEXTURE_CATEGORIES else SIZE
    text = "\n".join([
        '<?xml version="1.0"?>',
        f"<!-- defaultgeomprop golden of {name}: generated by scripts/make_geomprop_golden.py."
        f" n_absent leaves {', '.join(g for g, _, _ in geom)} unconnected and absent, n_literal"
        f" gives them literals; the reference takes the geometric property in both"
        f" (baked at {size} x {size}). -->",
        '<materialx version="1.39">',
        f'  <nodegraph name="{GRAPH}">',
    ] + ["    " + l for l in lines] + ["  </nodegraph>", "</materialx>", ""])
    return text, [g for g, _, _ in geom], size


def png(path, size, texel):
    """Writes a size x size RGBA 8-bit PNG; texel(x, y) -> (r, g, b, a) bytes, y = 0 the top."""
    raw = b"".join(b"\x00" + b"".join(bytes(texel(x, y)) for x in range(size))
                   for y in range(size))

    def chunk(kind, data):
        c = kind + data
        return struct.pack(">I", len(data)) + c + struct.pack(">I", zlib.crc32(c) & 0xFFFFFFFF)

    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n")
        f.write(chunk(b"IHDR", struct.pack(">IIBBBBB", size, size, 8, 6, 0, 0, 0)))
        f.write(chunk(b"IDAT", zlib.compress(raw, 9)))
        f.write(chunk(b"IEND", b""))


def write_textures():
    # R along x, G along y (17 * 15 = 255), B falling along the diagonal.
    png(os.path.join(OUT, GRADIENT), TEX_SIZE,
        lambda x, y: (17 * x, 17 * y, 255 - 8 * (x + y), 255))
    # A tangent-space normal map around (0.5, 0.5, 0.9): a gentle slope in x and y.
    png(os.path.join(OUT, NORMAL_TEX), TEX_SIZE,
        lambda x, y: (96 + 4 * x, 96 + 4 * y, 230, 255))


def short_error(e):
    """The first line of an oracle error plus its first compiler message."""
    lines = [l.strip() for l in e.splitlines() if l.strip()]
    first = lines[0] if lines else e
    detail = next((l.split("error:", 1)[1].strip() for l in lines[1:] if "error:" in l), "")
    msg = f"{first} ({detail})" if detail else first
    return msg.replace("\t", " ")


def bake(jobs_list, python, oracle, jobs):
    """Bakes [(key, doc path, size, outdir)] with at most `jobs` concurrent oracle processes;
    returns {key: (returncode, outdir)}."""
    pending = list(jobs_list)
    running = []
    done = {}
    while pending or running:
        while pending and len(running) < jobs:
            key, path, size, outdir = pending.pop(0)
            cmd = ["xvfb-run", "-a", python, oracle, "bake", path, "--size", str(size),
                   "--outdir", outdir]
            log = open(outdir + ".log", "w")
            running.append((subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT),
                            key, outdir, log))
            if jobs > 1:
                time.sleep(2)  # xvfb-run -a picks a free display; do not race two starts
        for item in list(running):
            p, key, outdir, log = item
            if p.poll() is not None:
                log.close()
                running.remove(item)
                done[key] = (p.returncode, outdir)
                print(f"baked {key}", file=sys.stderr)
        time.sleep(0.1)
    return done


# Run by the oracle's python: reads pairs of EXRs (one pair a line, tab-separated) on stdin,
# prints max |a - b| (NaN equal only to NaN) and whether a is constant, one line per pair.
COMPARE = r"""
import sys, numpy as np, OpenEXR
def load(p):
    with OpenEXR.File(p) as f:
        ch = f.channels()
        return np.array(ch["RGBA"].pixels if "RGBA" in ch else
                        np.stack([ch[c].pixels for c in "RGBA"], -1), np.float64)
for line in sys.stdin:
    a, b = line.rstrip("\n").split("\t")
    x, y = load(a), load(b)
    same_nan = np.isnan(x) & np.isnan(y)
    d = np.where(same_nan, 0.0, np.abs(x - y))
    d = np.where(np.isnan(d), np.inf, d)
    const = bool(np.all((x == x[0, 0]) | (np.isnan(x) & np.isnan(x[0, 0]))))
    print(f"{d.max():.9g}\t{int(const)}")
"""


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--defs", default=os.path.join("..", "shared", "reference", "stdlib",
                                                    "stdlib_defs.mtlx"),
                    help="reference stdlib_defs.mtlx (relative paths: to the repository root)")
    ap.add_argument("--python", default="/opt/mxref/bin/python")
    ap.add_argument("--oracle", default=os.path.join(ROOT, "..", "shared", "oracle", "mxref.py"))
    ap.add_argument("--jobs", type=int, default=1)
    a = ap.parse_args()
    defs_path = a.defs if os.path.isabs(a.defs) else os.path.join(ROOT, a.defs)
    defs = read_defs(defs_path)

    os.makedirs(GOLDEN, exist_ok=True)
    for d, ends in ((OUT, (".mtlx", ".png", ".tsv")), (GOLDEN, (".exr",))):
        for f in os.listdir(d):
            if f.endswith(ends):
                os.remove(os.path.join(d, f))
    write_textures()
    tmp = tempfile.mkdtemp(prefix="mxgeomprop_")
    work = []
    meta = {}
    for (name, cat, inputs, outs) in defs:
        text, geom, size = build(name, cat, inputs, outs)
        path = os.path.join(OUT, name + ".mtlx")
        with open(path, "w") as f:
            f.write(text)
        meta[name] = (geom, size)
        work.append((name, path, size, os.path.join(tmp, name)))
    done = bake(work, a.python, a.oracle, a.jobs)

    rows = {}
    pairs = []
    for (name, _, _, _) in defs:
        code, outdir = done[name]
        idx = os.path.join(outdir, "index.json")
        reason = None
        if code != 0 or not os.path.exists(idx):
            with open(outdir + ".log") as f:
                tail = [l.strip() for l in f.read().splitlines() if l.strip()]
            reason = "oracle failed: " + (tail[-1] if tail else f"exit {code}")
        else:
            with open(idx) as f:
                index = json.load(f)
            errs = []
            for tag in ("absent", "literal"):
                v = index.get(f"{GRAPH}/{tag}", {"status": "error", "error": "not baked"})
                if v["status"] != "ok":
                    errs.append(f"{tag}: {short_error(v.get('error', 'no image'))}")
            if errs:
                reason = "reference bake failed: " + "; ".join(errs)
        if reason is None:
            for tag in ("absent", "literal"):
                shutil.copyfile(os.path.join(outdir, f"{GRAPH}__{tag}.exr"),
                                os.path.join(GOLDEN, f"{name}__{tag}.exr"))
            pairs.append(name)
        rows[name] = reason

    stats = {}
    if pairs:
        inp = "".join(f"{os.path.join(GOLDEN, n + '__absent.exr')}\t"
                      f"{os.path.join(GOLDEN, n + '__literal.exr')}\n" for n in pairs)
        out = subprocess.run([a.python, "-c", COMPARE], input=inp, capture_output=True,
                             text=True, check=True).stdout.split("\n")
        for n, line in zip(pairs, out):
            d, const = line.split("\t")
            stats[n] = (float(d), const == "1")
    shutil.rmtree(tmp)

    holds, differs, failed = [], [], []
    with open(os.path.join(OUT, "index.tsv"), "w") as f:
        f.write("# nodedef\tsize\tliterals\tstatus\tmax_abs_diff\tnote "
                "(generated by scripts/make_geomprop_golden.py)\n")
        for (name, cat, _, _) in defs:
            geom, size = meta[name]
            lits = ",".join(geom)
            if rows[name] is not None:
                failed.append(name)
                f.write(f"{name}\t{size}\t{lits}\tfailed: {rows[name]}\t-\t-\n")
                continue
            d, const = stats[name]
            note = "rule holds (literal == absent)" if d == 0 else "literal differs from absent"
            if const:
                note += "; absent output constant over the bake"
            (holds if d == 0 else differs).append(name)
            f.write(f"{name}\t{size}\t{lits}\tok\t{d:.9g}\t{note}\n")
    print(f"{len(defs)} nodedefs with a defaultgeomprop input; {len(defs) - len(failed)} baked, "
          f"{len(failed)} failed", file=sys.stderr)
    print(f"rule holds (literal == absent): {len(holds)}", file=sys.stderr)
    print(f"literal differs from absent: {len(differs)}"
          + (": " + " ".join(differs) if differs else ""), file=sys.stderr)
    if failed:
        print("failed: " + " ".join(failed), file=sys.stderr)
    consts = [n for n in stats if stats[n][1]]
    if consts:
        print("absent output constant over the bake: " + " ".join(consts), file=sys.stderr)


if __name__ == "__main__":
    main()
