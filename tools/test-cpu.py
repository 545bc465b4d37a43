#!/usr/bin/python3
"""CPU seconds of each CTest test, one test at a time (docs/performance.md §7).

    tools/test-cpu.py BUILD_DIR [-R REGEX] [-L LABEL] [--out FILE.tsv]

Runs the tests `ctest --show-only=json-v1` lists for BUILD_DIR (with ctest's -R and -L filters),
one after the other in ctest's order, each with its command, working directory and environment,
and measures the user + system CPU seconds of the test's process and every process it waited for
(getrusage of the children). On a shared machine a test's wall time depends on the other users;
its CPU time much less. Prints, and writes to --out, one line per test (name, labels, CPU s,
wall s, exit status), then the sums by label. The pass/fail regular expressions are not judged:
run ctest for that.
"""
import argparse
import json
import os
import resource
import subprocess
import sys
import time


def cpu_of_children():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("build")
    parser.add_argument("-R", dest="regex")
    parser.add_argument("-L", dest="label")
    parser.add_argument("-E", dest="exclude")
    parser.add_argument("--out")
    args = parser.parse_args()

    select = ["ctest", "--test-dir", args.build, "--show-only=json-v1"]
    if args.regex:
        select += ["-R", args.regex]
    if args.label:
        select += ["-L", args.label]
    if args.exclude:
        select += ["-E", args.exclude]
    listing = json.loads(subprocess.run(select, check=True, capture_output=True, text=True).stdout)

    rows = []
    out = open(args.out, "w") if args.out else None
    for test in listing["tests"]:
        props = {p["name"]: p["value"] for p in test.get("properties", [])}
        if props.get("DISABLED"):
            continue
        env = dict(os.environ)
        for item in props.get("ENVIRONMENT", []):
            key, _, value = item.partition("=")
            env[key] = value
        timeout = float(props.get("TIMEOUT", 1500))
        before, start = cpu_of_children(), time.monotonic()
        try:
            rc = subprocess.run(test["command"], cwd=props.get("WORKING_DIRECTORY"), env=env,
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                                stdin=subprocess.DEVNULL, timeout=timeout).returncode
        except subprocess.TimeoutExpired:
            rc = "timeout"
        cpu, wall = cpu_of_children() - before, time.monotonic() - start
        labels = props.get("LABELS", [])
        row = (test["name"], ",".join(labels), cpu, wall, rc)
        rows.append(row)
        line = "%s\t%s\t%.2f\t%.2f\t%s" % row
        print(line, flush=True)
        if out:
            print(line, file=out, flush=True)

    sums = {}
    for name, labels, cpu, wall, _ in rows:
        for label in (labels.split(",") if labels else ["(none)"]):
            s = sums.setdefault(label, [0, 0.0, 0.0])
            s[0] += 1
            s[1] += cpu
            s[2] += wall
    print("label\ttests\tCPU s\twall s (one at a time)")
    for label, (n, cpu, wall) in sorted(sums.items(), key=lambda kv: -kv[1][1]):
        print("%s\t%d\t%.1f\t%.1f" % (label, n, cpu, wall))
    print("all\t%d\t%.1f\t%.1f" % (len(rows), sum(r[2] for r in rows), sum(r[3] for r in rows)))


if __name__ == "__main__":
    sys.exit(main())
