#!/usr/bin/env python3
"""Rewrite the measured tables of BENCHMARKS.md from bench/run's results.

    writeTables.py <results dir> <BENCHMARKS.md>

Everything between '<!-- tables -->' and '<!-- end tables -->' is replaced;
the rest of the file (what was tried, what did not work) is kept."""
import os, platform, statistics, subprocess, sys, datetime

res, md = sys.argv[1], sys.argv[2]

def rows(name):
    path = os.path.join(res, name)
    out = []
    if not os.path.exists(path):
        return out
    for line in open(path):
        if line.startswith("#") or not line.strip():
            continue
        f = line.split()
        d = {"kind": f[0]}
        if f[0] == "case":          # "case <name> key value ..."
            d["case"], f = f[1], f[1:]
        for k, v in zip(f[1::2], f[2::2]):
            d[k] = v
        out.append(d)
    return out

def machine():
    try:
        info = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
        model = next((l.split(":", 1)[1].strip() for l in info.splitlines()
                      if l.startswith("Model name")), platform.processor())
    except OSError:
        model = platform.processor()
    mem = ""
    try:
        kb = int(next(l for l in open("/proc/meminfo") if l.startswith("MemTotal")).split()[1])
        mem = f", {kb/2**20:.0f} GiB"
    except (OSError, StopIteration):
        pass
    return f"{model}, {os.cpu_count()} cores{mem}, {platform.system()} {platform.release()}"

lbm = rows("lbm.txt")
t = ["<!-- tables -->",
     f"Measured {datetime.date.today()} on {machine()}.",
     "Medians of the repetitions. The roofline is the triad with streaming stores",
     "(as the kernel writes; STREAM's plain-store triad also reads every written",
     "line), measured in the same run before and again after each lattice size.", ""]
t += ["### Lattice (`rbcBenchLbm`)", "",
      "| threads | triad GB/s (plain stores) | triad GB/s (streaming stores) | n³ | model | kernel MLUPS | solver MLUPS | roofline MLUPS | kernel / roofline | solver / roofline |",
      "|---|---|---|---|---|---|---|---|---|---|"]
triad = {r["threads"]: r["GBs"] for r in lbm if r["kind"] == "triad"}
triadS = {r["threads"]: r.get("streamingGBs", "") for r in lbm if r["kind"] == "triad"}
for r in lbm:
    if r["kind"] != "lbm":
        continue
    t.append(f"| {r['threads']} | {triad.get(r['threads'], '')} | {triadS.get(r['threads'], '')} | {r['n']} | {r['model']} | "
             f"{r['kernelMLUPS']} | {r['solverMLUPS']} | {r['rooflineMLUPS']} | "
             f"{float(r['kernelFraction']):.0%} | {float(r['solverFraction']):.0%} |")
mem = rows("membrane.txt")
t += ["", "### Membranes (`rbcBenchMembrane`, ns per point and step)", "",
      "| threads | cells | points | forces | interpolation | spreading | coupled update | fluid step of the same lattice, per point |",
      "|---|---|---|---|---|---|---|---|"]
for r in mem:
    t.append(f"| {r['threads']} | {r['cells']} | {r['points']} | {r['forcesNs']} | {r['interpolateNs']} | "
             f"{r['spreadNs']} | {r['coupledNs']} | {r['fluidNsPerPoint']} |")
case = rows("case.txt")
t += ["", "### Cases (`rbcLbmFoam`)", "",
      "| case | threads | result |", "|---|---|---|"]
for r in case:
    name = r.get("case", "")
    if "MLUPS" in r:
        roof = [float(x["rooflineMLUPS"]) for x in lbm
                if x["kind"] == "triad" and x["threads"] == r["threads"]]
        frac = f", {float(r['MLUPS'])/statistics.median(roof):.0%} of the roofline" if roof else ""
        t.append(f"| walled duct 96³, {r.get('write', 'ascii')} write | {r['threads']} | "
                 f"{float(r['MLUPS']):.1f} MLUPS (solver log){frac} |")
    else:
        t.append(f"| rbcConstriction (4 µm gap, {r.get('steps')} steps) | {r['threads']} | "
                 f"{r.get('stepsPerSecond')} steps/s, {r.get('clockTime')} s to solution |")
t.append("<!-- end tables -->")

text = open(md).read() if os.path.exists(md) else ""
a, b = text.find("<!-- tables -->"), text.find("<!-- end tables -->")
if a >= 0 and b > a:
    text = text[:a] + "\n".join(t) + text[b + len("<!-- end tables -->"):]
else:
    text = text + "\n" + "\n".join(t) + "\n"
open(md, "w").write(text)
