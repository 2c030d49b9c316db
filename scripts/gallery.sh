#!/usr/bin/env bash
# Bakes the base colour of every example material (examples/materials/NAME.mtlx, output
# NG_NAME/base_color) with mxjit at 256 x 256 to docs/gallery/NAME.png (8-bit, sRGB encoded),
# and, for the materials in ORACLE below, with the reference oracle (../shared/oracle) to
# docs/gallery/NAME.ref.png, then prints ../shared/oracle/compare.py's figures of mxjit
# against the oracle for those (every output of their nodegraph, not only the base colour).
#
# Usage, from anywhere:   scripts/gallery.sh [NAME...]        (default: every material)
# Environment:
#   MXJIT         the mxjit command (default: cargo run -q --; e.g. MXJIT=target/release/mxjit)
#   MXREF_PYTHON  the oracle's Python, with OpenEXR, numpy and pillow (default /opt/mxref/bin/python)
#   SIZE          bake size (default 256)
#   NO_ORACLE=1   skip the oracle bakes and the comparison
#
# mxjit writes the PNGs itself (`--format png`: colour outputs sRGB encoded, clamped to
# [0, 1], rounded to 8 bits); the oracle's bakes are EXR, encoded the same way with
# MXREF_PYTHON. Textures resolve against examples/materials (the documents' folder).
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
cd "$ROOT"
SIZE="${SIZE:-256}"
PY="${MXREF_PYTHON:-/opt/mxref/bin/python}"
ORACLE_PY="$ROOT/../shared/oracle/mxref.py"
COMPARE_PY="$ROOT/../shared/oracle/compare.py"
# The materials the oracle bakes like mxjit: procedural, no colour-managed textures (the oracle
# has no colour management).
ORACLE=(marble brick checker)
OUT="$ROOT/docs/gallery"
WORK="$(mktemp -d)"
trap 'rm -rf "$WORK"' EXIT
mkdir -p "$OUT"

if [ -n "${MXJIT:-}" ]; then
    read -r -a MX <<<"$MXJIT"
else
    cargo build -q --bin mxjit
    MX=("$ROOT/target/debug/mxjit")
fi

# exr_to_png IN.exr OUT.png: sRGB-encode RGB (colour outputs), alpha linear, 8-bit RGBA PNG
# (the layout of `mxjit bake --format png`).
exr_to_png() {
    "$PY" - "$1" "$2" <<'EOF'
import sys
import numpy as np
import OpenEXR
from PIL import Image
with OpenEXR.File(sys.argv[1]) as f:
    ch = f.channels()
    if "RGBA" in ch:
        px = np.asarray(ch["RGBA"].pixels, dtype=np.float64)
    else:
        px = np.stack([np.asarray(ch[c].pixels, dtype=np.float64) for c in "RGBA"], axis=-1)
px = np.nan_to_num(np.clip(px, 0.0, 1.0), nan=0.0)
rgb = px[..., :3]
px[..., :3] = np.where(rgb <= 0.0031308, 12.92 * rgb, 1.055 * np.power(rgb, 1.0 / 2.4) - 0.055)
Image.fromarray(np.round(px * 255.0).astype(np.uint8), "RGBA").save(sys.argv[2], optimize=True)
EOF
}

if [ "$#" -gt 0 ]; then
    NAMES=("$@")
else
    NAMES=()
    for f in examples/materials/*.mtlx; do NAMES+=("$(basename "$f" .mtlx)"); done
fi

have_oracle=0
if [ -z "${NO_ORACLE:-}" ] && [ -f "$ORACLE_PY" ] && [ -x "$PY" ] && command -v xvfb-run >/dev/null 2>&1; then
    have_oracle=1
elif [ -z "${NO_ORACLE:-}" ]; then
    echo "note: oracle bakes skipped (needs ../shared/oracle, $PY and xvfb-run)" >&2
fi

for name in "${NAMES[@]}"; do
    doc="examples/materials/$name.mtlx"
    [ -f "$doc" ] || { echo "error: $doc does not exist" >&2; exit 1; }
    out="NG_$name/base_color"
    stem="NG_${name}__base_color"
    "${MX[@]}" bake "$doc" --output "$out" --size "$SIZE" --format png --outdir "$WORK/$name" >/dev/null
    cp "$WORK/$name/$stem.png" "$OUT/$name.png"
    echo "docs/gallery/$name.png"
    if [ "$have_oracle" = 1 ] && [[ " ${ORACLE[*]} " == *" $name "* ]]; then
        # Every nodegraph output, for the comparison; the base colour also as the .ref.png.
        mx_args=() ; ref_args=()
        while IFS= read -r o; do mx_args+=(--output "$o"); ref_args+=(--output "$o"); done < <(
            "$PY" - "$doc" "$name" <<'EOF'
import sys, xml.etree.ElementTree as ET
root = ET.parse(sys.argv[1]).getroot()
for g in root.findall("nodegraph"):
    if g.get("name") == "NG_" + sys.argv[2]:
        for o in g.findall("output"):
            print(f"{g.get('name')}/{o.get('name')}")
EOF
        )
        "${MX[@]}" bake "$doc" "${mx_args[@]}" --size "$SIZE" --outdir "$WORK/cmp/mxjit/$name" >/dev/null
        MXREF_IMAGE_PATH="$ROOT/examples/materials" xvfb-run -a "$PY" "$ORACLE_PY" bake "$doc" \
            "${ref_args[@]}" --size "$SIZE" --outdir "$WORK/cmp/ref/$name" 2>/dev/null
        exr_to_png "$WORK/cmp/ref/$name/$stem.exr" "$OUT/$name.ref.png"
        echo "docs/gallery/$name.ref.png"
    fi
done

if [ "$have_oracle" = 1 ] && [ -d "$WORK/cmp/ref" ]; then
    echo "mxjit against the oracle at $SIZE x $SIZE (compare.py --tol 1.6e-2):"
    "$PY" "$COMPARE_PY" "$WORK/cmp/ref" "$WORK/cmp/mxjit" --tol 1.6e-2 --list || true
fi
