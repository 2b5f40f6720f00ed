#!/usr/bin/env python3
"""Writes bench/RESULTS.md from the JSON reports in bench/results/: the
render and fablet runs in the columns of the thesis's Table 7.1, set
against the thesis's own figures, then the stage benchmarks.
  bench/make_results.py [--record-host] [--results DIR --out FILE]
--record-host (run-suite.sh, as a suite starts) first writes the date and
this machine's CPU into bench/results/host.json; RESULTS.md names the
machine from there, so that rewriting it elsewhere (after profiles.md
changes) does not relabel the suite's figures.

Another machine's suite is kept beside this one's: its bench/results/
moved to bench/results-NAME/, then --results bench/results-NAME --out
bench/RESULTS-NAME.md writes its record. The main record lists those
records and carries bench/profiles.md; theirs do not."""
import argparse
import datetime
import glob
import json
import os
import platform
import subprocess
import sys

root = os.path.dirname(os.path.abspath(__file__))
parser = argparse.ArgumentParser()
parser.add_argument("--record-host", action="store_true")
parser.add_argument("--results", default=os.path.join(root, "results"))
parser.add_argument("--out", default=os.path.join(root, "RESULTS.md"))
args = parser.parse_args()
results = os.path.abspath(args.results)
main_record = results == os.path.join(root, "results")
shown = os.path.relpath(results, os.path.dirname(root))  # as the repository names it


def load(name):
    path = os.path.join(results, name)
    return json.load(open(path)) if os.path.exists(path) else None


def cpu():
    # A virtual machine may name only the vendor ("AMD EPYC"); the family
    # and model then say which generation it is.
    try:
        fields = {}
        for line in subprocess.run(["lscpu"], capture_output=True, text=True).stdout.splitlines():
            key, _, value = line.partition(":")
            fields[key.strip()] = value.strip()
        if "Model name" in fields:
            return "{} (family {}, model {})".format(fields["Model name"], fields.get("CPU family", "?"),
                                                    fields.get("Model", "?"))
    except OSError:
        pass
    return platform.processor() or "unknown"


# Thesis Table 7.1 (one 2.0 GHz processor, 1.5 GB budget): voxels per second.
THESIS = {"3-inch rhino": 0.12e9 / (7 * 60), "6-inch marble table": 1.2e9 / (25 * 60)}
# Our workload standing in for each (the displaced, textured armadillo for
# the rhino), compared at the thesis's size.
THESIS_ROWS = {("fablet_Spikes_png", 3): "3-inch rhino", ("world_marble-table", 6): "6-inch marble table"}

def this_host():
    return {"date": datetime.date.today().isoformat(), "cpu": cpu(), "threads": os.cpu_count()}


if args.record_host:
    os.makedirs(results, exist_ok=True)
    with open(os.path.join(results, "host.json.partial"), "w") as f:
        json.dump(this_host(), f, indent=2)
    os.replace(os.path.join(results, "host.json.partial"), os.path.join(results, "host.json"))
    sys.exit(0)
host = load("host.json") or this_host()

lines = [
    "# Benchmark results",
    "",
    f"Recorded {host['date']} on {host['cpu']}, {host['threads']} hardware threads,",
    f"by `bench/run-suite.sh` (each benchmark's JSON is in `{shown}/`).",
    "",
    "## Renders (the columns of the thesis's Table 7.1)",
    "",
    "| workload | size | voxels | first slice | mean per slice | total | voxels/s | peak RSS | vs thesis |",
    "|---|---|---|---|---|---|---|---|---|",
]
runs = []
for name in ("render.json", "fablet.json"):
    report = load(name)
    if report:
        runs += report["runs"]
runs.sort(key=lambda r: (r["benchmark"], r["height_in"]))
for r in runs:
    per_slice = r.get("mean_seconds_per_slice")
    thesis = THESIS_ROWS.get((r["benchmark"], r["height_in"]))
    lines.append(
        "| {} | {:g} in | {:.3g} G | {:.2f} s | {} | {:.1f} s | {:.1f} M | {} MB | {} |".format(
            r["benchmark"], r["height_in"], r["voxels"] / 1e9, r["first_slice_seconds"],
            f"{per_slice * 1000:.0f} ms" if per_slice else "n/a", r["wall_seconds"],
            r["voxels_per_second"] / 1e6, r["peak_rss_bytes"] >> 20,
            f"{r['voxels_per_second'] / THESIS[thesis]:.0f}x the {thesis}" if thesis else ""))
first = load("first_slice.json")
if first:
    # Runs of slice 1 alone, by workload: the median and the spread.
    by = {}
    for r in first["runs"]:
        by.setdefault((r["benchmark"], r["height_in"], r.get("fablets", "compiled")), []).append(r)
    lines += ["", "Time to the first slice, the thesis's startup time: from the start of the job, before the world "
              "is read, to the first slice written. Rendering slice 1 alone (bench/render/run_first_slices.sh; "
              "target 1 s at 12 inches). Fablets *compiled*: in memory, as the first render of an edited "
              "fablet; *cached*: found in the fablet cache, as a repeated `openfab render`:", "",
              "| workload | size | fablets | runs | first slice, median | fastest | slowest | peak RSS |",
              "|---|---|---|---|---|---|---|---|"]
    for (name, size, fablets), rs in sorted(by.items()):
        t = sorted(r["first_slice_seconds"] for r in rs)
        lines.append(f"| {name} | {size:g} in | {fablets} | {len(t)} | {t[len(t) // 2]:.2f} s | {t[0]:.2f} s | "
                     f"{t[-1]:.2f} s | {max(r['peak_rss_bytes'] for r in rs) >> 20} MB |")
    around = [load(f"host_speed_first_slice_{when}.json") for when in ("start", "end")]
    if all(around):
        start, end = (s["volume_phase"]["mvoxels_per_s"] for s in around)
        lines += ["", f"The host-speed check (below) just before these runs: {start:.1f} M voxels/s; just after: "
                  f"{end:.1f}."]
lines += ["", "Thesis, for comparison: " + ", ".join(
    f"{k} {v / 1e6:.2f} M voxels/s" for k, v in THESIS.items()) + " (target: 100 times these).", ""]

stages = load("stages.json")
if stages:
    lines += ["## Stages (Google Benchmark, one thread unless the stage parallelises itself)", "",
              "| stage | time per iteration | items/s |", "|---|---|---|"]
    for b in stages["benchmarks"]:
        lines.append(f"| {b['name']} | {b['real_time']:.3g} {b['time_unit']} | {b.get('items_per_second', 0) / 1e6:.1f} M |")
    lines.append("")

speed = [load(f"host_speed_{when}.json") for when in ("start", "end")]
if all(speed):
    start, end = (s["volume_phase"]["mvoxels_per_s"] for s in speed)
    lines += ["## Host speed during the suite", "",
              f"The Marble volume phase, the same work before and after the suite: {start:.1f} M voxels/s at its "
              f"start, {end:.1f} at its end. This host's speed swings by up to a third within an hour; suites "
              "compare only where these agree, changes only in alternating runs.", ""]

openfl = load("openfl.json")
if openfl:
    v = openfl["volume_phase"]
    lines += ["## OpenFL", "",
              f"Marble fablet on {openfl['device']}: compile {openfl['compile_ms']['median']:.0f} ms "
              f"(target {openfl['compile_ms']['target']}), volume phase {v['mvoxels_per_s']:.1f} M voxels/s "
              f"(target {v['target_mvoxels_per_s']}), first slab {openfl['first_slab_ms']['value']:.0f} ms "
              f"(target {openfl['first_slab_ms']['target']}).", ""]
studio = load("studio.json")
if studio:
    lines += ["## Studio", "",
              f"Edit to slice, {studio['object']}, {studio['dpi']} DPI: median "
              f"{studio['edit_to_slice_ms']['median']:.0f} ms after the typing pause (target {studio['target_ms']} ms).", ""]
jump = load("studio_jump.json")
if jump:
    lines += ["Far slider jumps (a layer not prefetched; median of 6): the print placed once per world state "
              "and kept, against placed again for each slice (same run).", "",
              "| world | layers | placement ms | jump ms, session | jump ms, placed each slice |", "|---|---|---|---|---|"]
    for w in jump["worlds"]:
        lines.append(f"| {w['world']} | {w['layers']} | {w['placement_ms']:.0f} | "
                     f"{w['jump_ms_session']['median']:.0f} | {w['jump_ms_placed_each_slice']['median']:.0f} |")
    lines.append("")
dither = load("dither.json")
if dither:
    lines += ["## Dithering", "", f"See `{shown}/dither.json` and docs/dithering.md "
              "(per method, slab and thread count, before and after). The suite does not run "
              "`bench/dither`: these runs carry their own dates, and may come from another machine.", ""]
    # The latest full run of every method (each entry notes what changed).
    latest = dither.get("dense_gather") or dither.get("tile_dithering")
    if latest:
        run = latest["run"]
        lines += [f"Graded slab {run['slab']['nx']} x {run['slab']['ny']} x {run['slab']['layers']}, "
                  f"{run['threads']} threads (same run, {latest['date']}):", "",
                  "| method | Mvoxel/s | 1 thread | ditherer MB |", "|---|---|---|---|"]
        for m in run["slabs"][0]["dither"]:
            lines.append(f"| {m['method']} | {m['voxels_per_second'] / 1e6:.1f} | "
                         f"{m['voxels_per_second_1_thread'] / 1e6:.1f} | {m['ditherer_bytes_for_slab'] / 1e6:.1f} |")
        lines.append("")
    fea = dither.get("fea")
    if fea:
        a = fea["after"]
        lines += [f"FEA (matrix-free, block-Jacobi CG; {fea['date']}): the 4,800-element bar in {a['fea_bar_4800']['seconds']:.2f} s "
                  f"({a['fea_bar_4800']['iterations']} iterations), the 100k-element part in "
                  f"{a['fea_part_100k']['seconds']:.1f} s ({a['fea_part_100k']['iterations']} iterations); "
                  f"before: {fea['before']['fea_bar_4800_seconds']:.2f} s and {fea['before']['fea_part_100k_seconds']:.1f} s.", ""]
if main_record:
    # Other machines' records (see the docstring), by the line that names
    # their machine.
    others = sorted(glob.glob(os.path.join(root, "RESULTS-*.md")))
    if others:
        lines += ["## Other machines", ""]
        for path in others:
            recorded = next((l for l in open(path) if l.startswith("Recorded ")), "Recorded ?").rstrip()
            lines.append(f"- `bench/{os.path.basename(path)}`: {recorded[len('Recorded '):].rstrip(',')}.")
        lines.append("")
    # Profiles are read by a person, not measured by the suite: they come
    # from bench/profiles.md, written by hand from perf runs, and say which
    # code.
    profiles = os.path.join(root, "profiles.md")
    if os.path.exists(profiles):
        lines += [open(profiles).read().rstrip(), ""]
with open(args.out + ".partial", "w") as f:
    f.write("\n".join(lines))
os.replace(args.out + ".partial", args.out)
print(open(args.out).read())
