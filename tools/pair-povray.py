#!/usr/bin/env python3
"""Paired, interleaved timings of two engine builds and POV-Ray 3.7 on one scene
(docs/performance.md §5, "Transparency in packets").

Each round runs, in turn, `BASELINE render`, `BUILD render` and `povray`, each a fresh process started
from one folder, and takes per run the process's wall time and its own figure: the engine's
`render` seconds, POV-Ray's Trace Time. Ratios are POV-Ray's over the engine's within a round;
printed are their medians over the rounds with the rounds' range, and the load average seen.

  tools/pair-povray.py --baseline A/crosscheck --build B/crosscheck scenes/glass-sphere.json \\
      --size 1024 --threads 2 --rounds 5
"""
import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time


def run(cmd, cwd):
    start = time.perf_counter()
    p = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True)
    wall = time.perf_counter() - start
    if p.returncode != 0:
        sys.exit(f"{' '.join(cmd)}: exit {p.returncode}\n{p.stderr}")
    return wall, p.stdout + p.stderr


def engine_figure(text):
    m = re.search(r"render ([0-9.]+) s", text)
    if not m:
        sys.exit(f"no render time in the engine's output:\n{text}")
    return float(m.group(1))


def povray_figure(text):
    m = re.search(r"Trace Time:.*\(([0-9.]+) seconds\)", text)
    if not m:
        sys.exit(f"no Trace Time in POV-Ray's output:\n{text}")
    return float(m.group(1))


def summary(values):
    return f"{statistics.median(values):.3f} ({min(values):.3f}–{max(values):.3f})"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("scene")
    ap.add_argument("--baseline", required=True, help="the engine build to compare against")
    ap.add_argument("--build", required=True, help="the engine build measured")
    ap.add_argument("--size", type=int, default=1024, help="image width and height")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--rounds", type=int, default=5)
    args = ap.parse_args()

    work = tempfile.mkdtemp(prefix="pair-povray-")
    name = os.path.splitext(os.path.basename(args.scene))[0]
    with open(args.scene) as f:
        scene = json.load(f)
    scene["image"]["width"] = scene["image"]["height"] = args.size
    json_path = os.path.join(work, name + ".json")
    with open(json_path, "w") as f:
        json.dump(scene, f)
    new = os.path.abspath(args.build)
    old = os.path.abspath(args.baseline)
    run([new, "export", "povray", json_path, "-o", name + ".pov"], work)

    threads = str(args.threads)
    engine = lambda binary: [binary, "render", name + ".json", "-o", name + ".exr", "--threads",
                             threads]
    povray = ["povray", f"+I{name}.pov", f"+O{name}.png", f"+W{args.size}", f"+H{args.size}",
              "-D", "-V", "+GS", "-GR", "-A", "-J", "+FN16", "File_Gamma=1.0", f"+WT{threads}"]
    rows = []
    loads = []
    for r in range(args.rounds):
        loads.append(os.getloadavg()[0])
        old_wall, old_out = run(engine(old), work)
        new_wall, new_out = run(engine(new), work)
        pov_wall, pov_out = run(povray, work)
        row = {
            "old_render": engine_figure(old_out), "old_wall": old_wall,
            "new_render": engine_figure(new_out), "new_wall": new_wall,
            "pov_trace": povray_figure(pov_out), "pov_wall": pov_wall,
        }
        rows.append(row)
        print(f"round {r + 1}: load {loads[-1]:.1f}  baseline {row['old_render']:.3f}/{old_wall:.3f} s"
              f"  build {row['new_render']:.3f}/{new_wall:.3f} s"
              f"  povray {row['pov_trace']:.3f}/{pov_wall:.3f} s  (figure/process)")
    col = lambda key: [row[key] for row in rows]
    ratio = lambda a, b: [row[a] / row[b] for row in rows]
    print(f"{name} at {args.size}², {threads} threads, {args.rounds} interleaved rounds, load "
          f"average {min(loads):.1f}–{max(loads):.1f}; medians, the rounds' range in parentheses")
    print(f"  trace to trace, build: {summary(ratio('pov_trace', 'new_render'))}×"
          f"  ({summary(col('new_render'))} s vs {summary(col('pov_trace'))} s)")
    print(f"  trace to trace, baseline: {summary(ratio('pov_trace', 'old_render'))}×"
          f"  ({summary(col('old_render'))} s)")
    print(f"  process to process, build: {summary(ratio('pov_wall', 'new_wall'))}×"
          f"  ({summary(col('new_wall'))} s vs {summary(col('pov_wall'))} s)")
    print(f"  process to process, baseline: {summary(ratio('pov_wall', 'old_wall'))}×"
          f"  ({summary(col('old_wall'))} s)")
    print(f"  render, baseline / build: {summary(ratio('old_render', 'new_render'))}×")


if __name__ == "__main__":
    main()
