#!/usr/bin/env bash
# Single-thread throughput of mxjit against the reference oracle (MaterialX 1.39.5's GLSL on
# Mesa llvmpipe, ../shared/oracle) baking the same document at SIZE x SIZE, and their ratio.
#
# Usage, from anywhere:   scripts/llvmpipe_ratio.sh [DOC [SIZE]]
#   DOC   default benches/graphs/noise.mtlx (relative to the current folder or the repository)
#   SIZE  default 1024
# Environment:
#   MXREF_PYTHON  the oracle's Python (default /opt/mxref/bin/python)
#   RUNS          runs of each bake, medians are reported (default 3)
#   WARM          extra renders per output in each oracle run, timed warm (default 2)
#   TINY          the tiny bake size subtracted from the wall times (default 16)
#   NO_BUILD=1    use target/release/mxjit as it is (no `cargo build --release`)
#
# When the oracle is not installed (its Python, mxref.py in /work/shared/oracle or
# ../shared/oracle, xvfb-run, /usr/bin/time) the script prints "skipped: ..." and exits 0.
# Any other failure exits non-zero.
#
# Method. Both bakes run RUNS times at SIZE and RUNS times at TINY x TINY; every figure is
# the median over the runs, throughput = outputs * pixels / seconds.
# - Oracle: `LP_NUM_THREADS=1 xvfb-run -a mxref.py bake DOC --size SIZE` (float32 RGBA
#   framebuffer), with the Mesa shader disk cache off. Its wall time also holds Python
#   start-up, document and library loading, GLSL generation, GLSL compile/link, the LLVM
#   compile of the fragment shader (at the first draw), a per-pixel Python read-back loop
#   (getTexelColor, SIZE^2 Python calls) and the EXR write; mxref.py prints no timing. So a
#   wrapper runs mxref.py unchanged in-process with the renderer's methods timed:
#     * "warm render": render() + captureImage() (glReadPixels of the float target, which
#       waits for the draw) repeated WARM times after the oracle's own render, so the
#       shader is already compiled: pure shading plus one float read-back;
#     * "cold minus tiny": the oracle's own first render + capture at SIZE minus the same
#       at TINY (removes the LLVM compile), over SIZE^2 - TINY^2 pixels;
#     * "wall minus tiny": process wall time at SIZE minus at TINY (removes start-up,
#       loading, generation and compiles, but keeps the Python read-back and EXR write).
#   The warm renders are also timed in process CPU time (all threads). One thread: the
#   wrapper lists the process's threads and their CPU time (schedstat) across the warm
#   renders, and /usr/bin/time -v gives "Percent of CPU" of the process.
# - mxjit: `target/release/mxjit bake DOC --size SIZE --threads 1 --no-color-management`
#   (release build; the oracle has no colour management). "evaluation" is the figure mxjit
#   prints (the pixel loop only, after the Cranelift compile, before the EXR write);
#   "wall minus tiny" is the process wall time at SIZE minus at TINY (keeps the EXR write),
#   and "CPU minus tiny" the same in user+sys CPU time (/usr/bin/time).
# The headline ratio is mxjit evaluation / oracle warm render; the other ratios are printed
# too, the CPU-time one (mxjit CPU minus tiny / oracle warm render CPU) for a busy machine:
# a warning is printed when a timed run got under 90% of a core. Then compare.py --tol
# 1.6e-2 checks that the first pair of SIZE bakes agree (its summary line is printed).
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
DOC="${1:-benches/graphs/noise.mtlx}"
# A relative DOC: from the current folder if it is there, else from the repository.
if [ -f "$DOC" ]; then DOC="$(cd "$(dirname "$DOC")" && pwd)/$(basename "$DOC")"; fi
cd "$ROOT"
SIZE="${2:-1024}"
RUNS="${RUNS:-3}"
WARM="${WARM:-2}"
TINY="${TINY:-16}"
PY="${MXREF_PYTHON:-/opt/mxref/bin/python}"

for n in "$SIZE" "$RUNS" "$WARM" "$TINY"; do
    [[ "$n" =~ ^[1-9][0-9]*$ ]] || { echo "error: '$n' is not a positive integer" >&2; exit 2; }
done
[ -f "$DOC" ] || { echo "error: $DOC does not exist" >&2; exit 2; }
DOC="$(cd "$(dirname "$DOC")" && pwd)/$(basename "$DOC")"

ORACLE_DIR=""
for d in /work/shared/oracle "$ROOT/../shared/oracle"; do
    if [ -f "$d/mxref.py" ] && [ -f "$d/compare.py" ]; then ORACLE_DIR="$(cd "$d" && pwd)"; break; fi
done
missing=()
[ -n "$ORACLE_DIR" ] || missing+=("mxref.py/compare.py (/work/shared/oracle or ../shared/oracle)")
[ -x "$PY" ] || missing+=("$PY")
command -v xvfb-run >/dev/null 2>&1 || missing+=("xvfb-run")
[ -x /usr/bin/time ] || missing+=("/usr/bin/time")
if [ "${#missing[@]}" -gt 0 ]; then
    echo "skipped: the reference oracle is not installed (missing: ${missing[*]}); see ../shared/oracle/README.md"
    exit 0
fi

if [ -z "${NO_BUILD:-}" ]; then
    echo "building mxjit (cargo build --release) ..." >&2
    cargo build --release --bin mxjit >&2
fi
MXJIT="$ROOT/target/release/mxjit"
[ -x "$MXJIT" ] || { echo "error: $MXJIT does not exist" >&2; exit 1; }

WORK="$(mktemp -d)"
trap 'rm -rf "$WORK"' EXIT

# The wrapper: runs mxref.py unchanged (runpy) with GlslRenderer's methods timed; writes a
# JSON record to argv[1].
cat >"$WORK/timed_mxref.py" <<'EOF'
import ctypes, json, os, runpy, sys, time
import MaterialX.PyMaterialXRenderGlsl as rg

out_json, mxref, warm = sys.argv[1], sys.argv[2], int(sys.argv[3])
rec = {"targets": [], "threads": [], "renderer": "?"}
now = time.perf_counter
t_start = now()

def thread_cpu():
    """tid -> (name, CPU ns) for every thread of this process."""
    res = {}
    for tid in os.listdir("/proc/self/task"):
        try:
            with open(f"/proc/self/task/{tid}/comm") as f:
                name = f.read().strip()
            with open(f"/proc/self/task/{tid}/schedstat") as f:
                ns = int(f.read().split()[0])
        except (OSError, ValueError, IndexError):
            continue
        res[tid] = (name, ns)
    return res

orig_init = rg.GlslRenderer.initialize
orig_program = rg.GlslRenderer.createProgram
orig_render = rg.GlslRenderer.render
orig_capture = rg.GlslRenderer.captureImage

def initialize(self, *a):
    r = orig_init(self, *a)
    rec["init_done"] = now() - t_start
    rec["threads"] = sorted(n for n, _ in thread_cpu().values())
    try:
        gl = ctypes.CDLL("libGL.so.1")
        gl.glGetString.restype = ctypes.c_char_p
        rec["renderer"] = (gl.glGetString(0x1F01) or b"?").decode()
    except (OSError, AttributeError):
        pass
    return r

def create_program(self, *a):
    t = now()
    r = orig_program(self, *a)
    rec["targets"].append({"program_start": t - t_start, "program_s": now() - t})
    return r

def render(self, *a):
    rec["targets"][-1]["render_start"] = now()
    return orig_render(self, *a)

def capture(self, *a):
    img = orig_capture(self, *a)
    cur = rec["targets"][-1]
    cur["cold_s"] = now() - cur.pop("render_start")
    cur["warm_s"], cur["busy"], cur["cpu_per_wall"] = [], {}, []
    for _ in range(warm):
        c0, p0, t0 = thread_cpu(), time.process_time(), now()
        orig_render(self)
        orig_capture(self, *a)
        dt, dp, c1 = now() - t0, time.process_time() - p0, thread_cpu()
        cur["warm_s"].append(dt)
        cur.setdefault("warm_cpu_s", []).append(dp)
        cur["cpu_per_wall"].append(dp / dt if dt > 0 else 0.0)
        for tid, (name, ns) in c1.items():
            share = (ns - c0.get(tid, (name, 0))[1]) / 1e9 / dt if dt > 0 else 0.0
            if share > 0.05:
                key = f"{name}[{tid}]"
                cur["busy"][key] = max(cur["busy"].get(key, 0.0), share)
    cur["capture_end"] = now() - t_start
    return img

rg.GlslRenderer.initialize = initialize
rg.GlslRenderer.createProgram = create_program
rg.GlslRenderer.render = render
rg.GlslRenderer.captureImage = capture
sys.argv = [mxref] + sys.argv[4:]
try:
    runpy.run_path(mxref, run_name="__main__")
finally:
    rec["end"] = now() - t_start
    with open(out_json, "w") as f:
        json.dump(rec, f)
EOF

# /usr/bin/time -v's wall clock ("h:mm:ss" or "m:ss.ss") in seconds, and its CPU percentage.
time_fields() {
    python3 - "$1" <<'EOF'
import sys
wall, cpu, user = None, None, 0.0
for line in open(sys.argv[1]):
    line = line.strip()
    if line.startswith(("User time (seconds)", "System time (seconds)")):
        user += float(line.rsplit(" ", 1)[1])
    if line.startswith("Elapsed (wall clock) time"):
        s = 0.0
        for part in line.rsplit(" ", 1)[1].split(":"):
            s = s * 60 + float(part)
        wall = s
    elif line.startswith("Percent of CPU this job got"):
        cpu = line.rsplit(" ", 1)[1].rstrip("%")
print(f"{wall} {cpu} {user:.2f}")
EOF
}

RECORDS="$WORK/records.tsv"
: >"$RECORDS"
mkdir -p "$WORK/ref" "$WORK/mxjit"
export MESA_SHADER_CACHE_DISABLE=true
load_before="$(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null || echo '?')"
for size in "$TINY" "$SIZE"; do
    for run in $(seq 1 "$RUNS"); do
        echo "run $run/$RUNS at $size x $size: oracle ..." >&2
        od="$WORK/ref/$size.$run"
        LP_NUM_THREADS=1 MXREF_IMAGE_PATH="$(dirname "$DOC")" xvfb-run -a \
            /usr/bin/time -v -o "$WORK/time.txt" \
            "$PY" "$WORK/timed_mxref.py" "$od.json" "$ORACLE_DIR/mxref.py" "$WARM" \
            bake "$DOC" --size "$size" --outdir "$od" 2>"$WORK/oracle.err" \
            || { cat "$WORK/oracle.err" >&2; echo "error: the oracle bake failed" >&2; exit 1; }
        read -r wall cpu cpu_s < <(time_fields "$WORK/time.txt")
        printf 'oracle\t%s\t%s\t%s\t%s\t%s\t%s\n' "$size" "$run" "$wall" "$cpu" "$cpu_s" "$od.json" >>"$RECORDS"

        echo "run $run/$RUNS at $size x $size: mxjit ..." >&2
        md="$WORK/mxjit/$size.$run"
        /usr/bin/time -v -o "$WORK/time.txt" "$MXJIT" bake "$DOC" --size "$size" --threads 1 \
            --no-color-management --outdir "$md" >"$md.out" 2>"$WORK/mxjit.err" \
            || { cat "$md.out" "$WORK/mxjit.err" >&2; echo "error: the mxjit bake failed" >&2; exit 1; }
        read -r wall cpu cpu_s < <(time_fields "$WORK/time.txt")
        printf 'mxjit\t%s\t%s\t%s\t%s\t%s\t%s\n' "$size" "$run" "$wall" "$cpu" "$cpu_s" "$md.out" >>"$RECORDS"
    done
done

load_after="$(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null || echo '?')"
compare_line="$("$PY" "$ORACLE_DIR/compare.py" "$WORK/ref/$SIZE.1" "$WORK/mxjit/$SIZE.1" \
    --tol 1.6e-2 --list 2>&1 | tail -n 5 || true)"

python3 - "$RECORDS" "$DOC" "$ROOT" "$SIZE" "$TINY" "$RUNS" "$load_before" "$load_after" \
    "$compare_line" <<'EOF'
import json, os, re, statistics, sys
records, doc, root, size, tiny, runs, load_before, load_after, compare = sys.argv[1:]
size, tiny, runs = int(size), int(tiny), int(runs)
med = statistics.median
R = {}
for line in open(records):
    kind, sz, run, wall, cpu, cpu_s, path = line.rstrip("\n").split("\t")
    R.setdefault((kind, int(sz)), []).append((float(wall), cpu, float(cpu_s), path))

def oracle(sz):
    out = []
    for wall, cpu, cpu_s, path in R[("oracle", sz)]:
        j = json.load(open(path))
        t = j["targets"]
        if not t or any("cold_s" not in x or not x["warm_s"] for x in t):
            sys.exit(f"error: the oracle rendered no output at {sz} x {sz} ({path})")
        out.append(dict(
            wall=wall, cpu=cpu, cpu_s=cpu_s, n=len(t), renderer=j["renderer"],
            threads=j["threads"], init=j.get("init_done", 0.0),
            gen=t[0]["program_start"] - j.get("init_done", 0.0),
            program=sum(x["program_s"] for x in t),
            cold=sum(x["cold_s"] for x in t),
            warm=sum(med(x["warm_s"]) for x in t),
            warm_cpu=sum(med(x["warm_cpu_s"]) for x in t),
            after=j["end"] - t[-1]["capture_end"],
            cpu_per_wall=min(c for x in t for c in x["cpu_per_wall"]),
            busy={k: v for x in t for k, v in x["busy"].items()}))
    return out

MSG = re.compile(r"^(\d+)/(\d+) outputs baked .* compile ([0-9.]+) ms, evaluation ([0-9.]+) s "
                 r"\(([0-9.]+) Mpx/s, (\d+) threads?\)")
def mxjit(sz):
    out = []
    for wall, cpu, cpu_s, path in R[("mxjit", sz)]:
        text = open(path).read()
        m = next((MSG.match(l) for l in text.splitlines() if MSG.match(l)), None)
        if m is None:
            sys.exit(f"error: no timing line in mxjit's output: {text!r}")
        out.append(dict(wall=wall, cpu=cpu, cpu_s=cpu_s, n=int(m[1]),
                        compile=float(m[3]) / 1e3, eval=float(m[4]), threads=int(m[6])))
    return out

o_big, o_tiny, m_big, m_tiny = oracle(size), oracle(tiny), mxjit(size), mxjit(tiny)
def m(rows, k):
    return med(r[k] for r in rows)
def d(rows_big, rows_tiny, k):
    return m(rows_big, k) - m(rows_tiny, k)
def mpx(px, s):
    return px / s / 1e6 if s > 0 else float("nan")
def ratio(a, b):
    return f"{a / b:.2f}" if a == a and b == b and b > 0 else "n/a"
def line(label, secs, rate, note=""):
    print(f"  {label:<34}{secs:8.3f} s {rate:8.2f} Mpx/s{note}")
n_o, n_m = o_big[0]["n"], m_big[0]["n"]
if n_o != n_m:
    print(f"warning: the oracle baked {n_o} outputs, mxjit {n_m}")
px_o, px_m = n_o * size * size, n_m * size * size
dpx_o, dpx_m = n_o * (size * size - tiny * tiny), n_m * (size * size - tiny * tiny)

o_warm = mpx(px_o, m(o_big, "warm"))
o_warm_cpu = mpx(px_o, m(o_big, "warm_cpu"))
o_cold = mpx(dpx_o, d(o_big, o_tiny, "cold"))
o_wall = mpx(dpx_o, d(o_big, o_tiny, "wall"))
m_eval = mpx(px_m, m(m_big, "eval"))
m_wall = mpx(dpx_m, d(m_big, m_tiny, "wall"))
m_cpu = mpx(dpx_m, d(m_big, m_tiny, "cpu_s"))

shown = os.path.relpath(doc, root) if doc.startswith(root + os.sep) else doc
print(f"llvmpipe ratio: {shown} at {size} x {size} ({n_o} output(s)), "
      f"single thread, median of {runs} runs; tiny size {tiny} x {tiny}; "
      f"load average {load_before} before, {load_after} after")
print(f"oracle: MaterialX GLSL on {o_big[0]['renderer']}, LP_NUM_THREADS=1, float32 RGBA "
      f"target, shader disk cache off")
print(f"  wall {m(o_big, 'wall'):.2f} s at {size}, {m(o_tiny, 'wall'):.2f} s at {tiny}; "
      f"at {size}: start-up+load+GL init {m(o_big, 'init'):.2f} s, GLSL generation "
      f"{m(o_big, 'gen'):.3f} s, GLSL compile/link {m(o_big, 'program'):.3f} s, first render "
      f"(with LLVM compile) {m(o_big, 'cold'):.3f} s, Python read-back + EXR write "
      f"{m(o_big, 'after'):.2f} s")
line("warm render + float read-back", m(o_big, "warm"), o_warm)
line("  the same, process CPU time", m(o_big, "warm_cpu"), o_warm_cpu)
line("first render minus tiny", d(o_big, o_tiny, "cold"), o_cold)
line("wall minus tiny", d(o_big, o_tiny, "wall"), o_wall,
     "  (with the per-pixel Python read-back and EXR write)")
names = o_big[0]["threads"]
threads_text = ", ".join(f"{names.count(n)} x {n}" for n in sorted(set(names)))
busy_text = "; ".join(", ".join("%s %.0f%%" % (k, v * 100) for k, v in sorted(r["busy"].items()))
                      for r in o_big)
cpw_text = ", ".join("%.2f" % r["cpu_per_wall"] for r in o_big)
print(f"  threads: {threads_text}; busy (>5% of a core) during the warm renders, per run: "
      f"{busy_text}")
print(f"  process CPU/wall during the warm renders (lowest per run): {cpw_text}; "
      f"/usr/bin/time 'Percent of CPU' per run: {', '.join(r['cpu'] + '%' for r in o_big)}")
print(f"mxjit: target/release/mxjit bake --threads 1 --no-color-management (jit engine, "
      f"{m_big[0]['threads']} thread)")
print(f"  wall {m(m_big, 'wall'):.2f} s at {size}, {m(m_tiny, 'wall'):.2f} s at {tiny}; "
      f"compile {m(m_big, 'compile') * 1e3:.1f} ms")
line("evaluation (mxjit's figure)", m(m_big, "eval"), m_eval)
line("wall minus tiny", d(m_big, m_tiny, "wall"), m_wall, "  (with the EXR write)")
line("user+sys CPU minus tiny", d(m_big, m_tiny, "cpu_s"), m_cpu, "  (with the EXR write)")
print(f"  /usr/bin/time 'Percent of CPU' per run: {', '.join(r['cpu'] + '%' for r in m_big)}")
print(f"ratio mxjit/llvmpipe: {ratio(m_eval, o_warm)} (evaluation / warm render), "
      f"{ratio(m_eval, o_cold)} (evaluation / first render minus tiny), "
      f"{ratio(m_cpu, o_warm_cpu)} (CPU time: mxjit minus tiny / warm render), "
      f"{ratio(m_wall, o_wall)} (wall minus tiny, both)")
low = [r["cpu"] for r in o_big + m_big if not r["cpu"].isdigit() or int(r["cpu"]) < 90]
if low or min(r["cpu_per_wall"] for r in o_big) < 0.9:
    print("warning: some timed runs got less than 90% of a core: the machine was busy, the "
          "wall-clock figures are pessimistic (the CPU-time ratio is less affected)")
print(f"agreement at {size} x {size}, compare.py --tol 1.6e-2: "
      f"{compare.splitlines()[-1] if compare else '?'}")
for l in compare.splitlines()[:-1]:
    print(f"  {l}")
EOF
