#!/usr/bin/env bash
# Renders the path tracer scenes (examples/scenes/*.scene) into docs/gallery/scene_*.png
# with the release build, printing each render's summary line. Usage:
#   scripts/render_gallery.sh [SAMPLES]   (default: each scene's own samples)
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release --bin mxjit
mkdir -p docs/gallery
for s in spheres torus library; do
    args=(render "examples/scenes/$s.scene" -o "docs/gallery/scene_$s.png")
    if [ $# -ge 1 ]; then args+=(--samples "$1"); fi
    target/release/mxjit "${args[@]}"
done
