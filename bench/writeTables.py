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
     "Medians of the repetitions. The roofline is the STREAM-like triad with",
     "streaming stores (as the A-B kernel writes), measured right before and",
     "right after each kernel (the mean of the two: the machine is shared);",
     "STREAM's plain-store triad (the first column, measured once per thread",
     "count), which also reads every written line, is shown beside it. The in-place",
     "scale a = s a (every line read and written back, as the AA kernel does)",
     "runs faster than any triad here; it is a second, stricter bound (last",
     "column). Bytes per update: 304 in double, 152 in single storage. All",
     "arrays on transparent huge pages. The issue states its goals against",
     "STREAM's plain triad (about 42 GB/s on 1 thread, 79 on 2, where it was",
     "measured): that fraction is the last column, and in brackets for the cases.", ""]
val = [r for r in lbm if r["kind"] == "validation"]
if val:
    t += ["### Validation error of each variant (plane Poiseuille, H = 32, TRT magic 3/16)", "",
          "| scheme | storage | arithmetic | relative L2 error |", "|---|---|---|---|"]
    for r in val:
        t.append(f"| {r.get('scheme', 'AB')} | {r['precision']} | {r.get('arithmetic', 'double')} | {float(r['poiseuilleL2']):.2e} |")
    t.append("")
t += ["### Lattice (`rbcBenchLbm`)", "",
      "| threads | GB/s: triad plain / triad streaming / in-place scale | n³ | model | scheme | storage | kernel MLUPS | solver MLUPS | roofline MLUPS | kernel / roofline | solver / roofline | kernel / in-place bound | kernel / STREAM triad |",
      "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
tri = {r["threads"]: f"{r['GBs']} / {r.get('streamingGBs', '')} / {r.get('inPlaceGBs', '')}"
       for r in lbm if r["kind"] == "triad"}
# STREAM's own triad (plain stores, 24 bytes an element as STREAM counts):
# the measure the issue states its goals in
plain = {r["threads"]: float(r["GBs"]) for r in lbm if r["kind"] == "triad"}
def plainFraction(mlups, threads, single):
    if threads not in plain:
        return "n/a"
    return f"{float(mlups)/(plain[threads]*1e3/(152.0 if single else 304.0)):.0%}"
def storageLabel(r):
    label = r.get('precision', r.get('storage', 'double'))
    return label + (", single arithmetic" if r.get('arithmetic') == 'single' else "")
for r in lbm:
    if r["kind"] != "lbm":
        continue
    t.append(f"| {r['threads']} | {tri.get(r['threads'], '')} | {r['n']} | {r['model']} | "
             f"{r.get('scheme', 'AB')} | {storageLabel(r)} | "
             f"{r['kernelMLUPS']} | {r['solverMLUPS']} | {r['rooflineMLUPS']} | "
             f"{float(r['kernelFraction']):.0%} | {float(r['solverFraction']):.0%} | "
             f"{float(r.get('kernelFractionInPlace', 'nan')):.0%} | "
             f"{plainFraction(r['kernelMLUPS'], r['threads'], r.get('precision') == 'single')} |")
ratio = [r for r in lbm if r["kind"] == "ratio"]
if ratio:
    t += ["", "### Single against double storage (AA, TRT, kernel alone)", "",
          "The kernels timed in turn (double, single storage with double arithmetic,",
          "single storage with single arithmetic; the order rotated each round), so",
          "that each round sees the same phase of the shared machine; a ratio is the",
          "median of the rounds' ratios, its range in brackets. The cycles are per",
          "vector of 8 nodes on each core, from the clock (dependent adds) measured",
          "right before and after each timing: doubling double's speed takes half",
          "its cycles.", "",
          "| threads | n³ | double MLUPS | single MLUPS | single / double (range) | single arithmetic MLUPS | single arithmetic / double (range) | rounds | cycles per 8 nodes: double / single / single arithmetic |",
          "|---|---|---|---|---|---|---|---|---|"]
    for r in ratio:
        arith = (f"{r['singleArithMLUPS']} | {float(r['singleArithOverDouble']):.2f} "
                 f"({float(r['minArith']):.2f}–{float(r['maxArith']):.2f})") if 'singleArithMLUPS' in r else "— | —"
        t.append(f"| {r['threads']} | {r['n']} | {r['doubleMLUPS']} | {r['singleMLUPS']} | "
                 f"{float(r['singleOverDouble']):.2f} ({float(r['min']):.2f}–{float(r['max']):.2f}) | {arith} | {r['pairs']} | "
                 f"{r.get('doubleCycles8', '—')} / {r.get('singleCycles8', '—')} / {r.get('singleArithCycles8', '—')} |")
mem = rows("membrane.txt")
t += ["", "### Membranes (`rbcBenchMembrane`, ns per point and step)", "",
      "| threads | cells | points | forces | interpolation | spreading | coupled update | update + spreading (goal: 100 on 1 thread) | update + spreading in cycles (goal: 350, 100 ns at 3.5 GHz) | clock of those steps (GHz: before and after) | fluid step of the same lattice, per point | clock (GHz, dependent adds, after the timings) |",
      "|---|---|---|---|---|---|---|---|---|---|---|---|"]
for r in mem:
    both = float(r['spreadNs']) + float(r['coupledNs'])
    t.append(f"| {r['threads']} | {r['cells']} | {r['points']} | {r['forcesNs']} | {r['interpolateNs']} | "
             f"{r['spreadNs']} | {r['coupledNs']} | {both:.1f} | {r.get('updateCycles', '—')} | {r.get('updateClockGHz', '—')} | "
             f"{r['fluidNsPerPoint']} | {r.get('clockGHz', '—')} |")
case = rows("case.txt")
t += ["", "### Cases (`rbcLbmFoam`)", "",
      "| case | threads | result |", "|---|---|---|"]
for r in case:
    name = r.get("case", "")
    if "L2vsAAdouble" in r:
        t.append(f"| channel, {r['scheme']} {storageLabel(r)} against AA double | 2 | "
                 f"velocity L2 difference {float(r['L2vsAAdouble']):.1e}, pressure drop {float(r['dpVsAAdouble']):.1e} |")
    elif "MLUPS" in r:
        roof = [float(x["rooflineMLUPS"]) for x in lbm
                if x["kind"] == "triad" and x["threads"] == r["threads"]]
        scale = 2.0 if r.get("storage") == "single" else 1.0   # 152 bytes, not 304
        frac = f", {float(r['MLUPS'])/(scale*statistics.median(roof)):.0%} of the roofline" if roof else ""
        frac += f" ({plainFraction(r['MLUPS'], r['threads'], r.get('storage') == 'single')} of STREAM's triad)"
        spread = (f", median of {r['runs']} runs ({float(r['min']):.1f}–{float(r['max']):.1f})"
                  if 'runs' in r else "")
        t.append(f"| walled duct 96³, {r.get('scheme', 'AA')} {storageLabel(r)}, {r.get('write', 'ascii')} write | {r['threads']} | "
                 f"{float(r['MLUPS']):.1f} MLUPS (solver log{spread}){frac} |")
    else:
        spread = (f" (medians of {r['runs']} runs: {r['rateMin']}–{r['rateMax']} steps/s, {r['clockMin']}–{r['clockMax']} s)"
                  if 'runs' in r else "")
        t.append(f"| rbcConstriction (4 µm gap, {r.get('steps')} steps) | {r['threads']} | "
                 f"{r.get('stepsPerSecond')} steps/s, {r.get('clockTime')} s to solution{spread} |")
t.append("<!-- end tables -->")

text = open(md).read() if os.path.exists(md) else ""
a, b = text.find("<!-- tables -->"), text.find("<!-- end tables -->")
if a >= 0 and b > a:
    text = text[:a] + "\n".join(t) + text[b + len("<!-- end tables -->"):]
else:
    text = text + "\n" + "\n".join(t) + "\n"
open(md, "w").write(text)
