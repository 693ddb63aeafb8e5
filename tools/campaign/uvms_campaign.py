#!/usr/bin/env python3
"""Campaign of randomized CP-survey missions on the simulator.

    tools/campaign/uvms_campaign.py [--runs 50] [--jobs N] [--first-seed 1]
                                    [--out DIR] [--mission BINARY]
                                    [--nav-scale LO HI]
                                    [--set KEY.PATH=VALUE ...]

Each run is `uvms_mission --sim --seed S` with the default scenario varied
from the seed (numpy's PCG64, so a seed always gives the same variation):

  structure   axis moved up to 0.3 m north/east, its depth up to 0.2 m
  current     0 to 0.03 m/s, any horizontal direction
  navigation  the sensors at their nominal error levels (the scenario's
              noise.navigation); the seed draws each run's biases, scale
              factor and misalignment anew. --nav-scale LO HI scales every
              navigation error figure by a factor drawn in [LO, HI] per run,
              to map the envelope
  camera      image noise 2 to 5 gray levels, blur 0.6 to 1.2 px
  FT sensor   noise scaled by 0.5 to 2, bias drawn anew (N(0, 2 N), N(0, 0.05 N m))

The seed also drives the simulator's own noise streams. Runs go in parallel
on all cores (--jobs). Each writes its summary JSON and LCM log in --out; the
campaign prints the success rate, the contact-force statistics (RMS error
over each touch from the first entry into the band, and the settled force)
the navigation error against the simulator's truth (RMS and max position
error, final drift, max heading error) and the mission-time distribution,
and writes campaign.json. Exit status 0
when every run succeeded, 1 otherwise, 2 on a usage error.
"""

import argparse
import concurrent.futures
import json
import os
import subprocess
import sys

import numpy as np

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
DEFAULT_MISSION = os.path.join(REPO, "build", "ci", "apps", "uvms_mission", "uvms_mission")
SCENARIO = os.path.join(REPO, "apps", "config", "sim", "default_scenario.yaml")


def yaml_list(values):
    return "[" + ", ".join(f"{v:.6g}" for v in values) + "]"


def navigation_overrides(errors, scale, path="scenario.noise.navigation"):
    """--set assignments scaling every figure of the navigation errors map."""
    out = []
    for key, value in errors.items():
        if isinstance(value, dict):
            if "time" in value:  # a Gauss-Markov error: scale its sigma only
                out.append(f"{path}.{key}.sigma={value['sigma'] * scale:.6g}")
            else:
                out += navigation_overrides(value, scale, f"{path}.{key}")
        else:
            out.append(f"{path}.{key}={value * scale:.6g}")
    return out


def variation(seed, scenario, nav_scale_range):
    """The --set overrides of one seeded run."""
    rng = np.random.default_rng(seed)
    centre = np.array(scenario["structure"]["centre"]) + rng.uniform(-0.3, 0.3, 2)
    depth = scenario["structure"]["reference_depth"] + rng.uniform(-0.2, 0.2)
    speed, heading = rng.uniform(0.0, 0.03), rng.uniform(0.0, 2.0 * np.pi)
    ft = scenario["noise"]["ft_sensor"]
    ft_scale = rng.uniform(0.5, 2.0)
    bias = np.concatenate([rng.normal(0.0, 2.0, 3), rng.normal(0.0, 0.05, 3)])
    return [
        f"scenario.structure.centre={yaml_list(centre)}",
        f"scenario.structure.reference_depth={depth:.6g}",
        f"scenario.current={yaml_list([speed * np.cos(heading), speed * np.sin(heading), 0.0])}",
        f"scenario.noise.ft_sensor.force={ft['force'] * ft_scale:.6g}",
        f"scenario.noise.ft_sensor.torque={ft['torque'] * ft_scale:.6g}",
        f"scenario.noise.ft_sensor.bias={yaml_list(bias)}",
        f"scenario.camera.noise_sigma={rng.uniform(2.0, 5.0):.6g}",
        f"scenario.camera.blur_sigma={rng.uniform(0.6, 1.2):.6g}",
    ] + navigation_overrides(scenario["noise"]["navigation"], rng.uniform(*nav_scale_range))


# Touch acceptance thresholds of docs/mission.md ("Touch metrics"), fixed
# before any campaign measured them: (key, limit, the point passes when).
TOUCH_THRESHOLDS = [
    ("contact_rms_error", 4.0, lambda value, limit: value <= limit),
    ("overshoot", 6.0, lambda value, limit: value <= limit),
    ("time_to_band", 3.0, lambda value, limit: 0.0 <= value <= limit),
    ("in_band_fraction", 0.5, lambda value, limit: value >= limit),
]


def run_one(mission, out, seed, overrides, extra):
    summary = os.path.join(out, f"seed_{seed:04d}.json")
    log = os.path.join(out, f"seed_{seed:04d}.lcmlog")
    for path in (summary, log):
        if os.path.exists(path):
            os.remove(path)
    command = [mission, "--sim", "--quiet", "--seed", str(seed), "--summary", summary,
               "--log", log]
    for assignment in overrides + extra:
        command += ["--set", assignment]
    result = subprocess.run(command, capture_output=True, text=True, cwd=out)
    if result.returncode == 2 or not os.path.exists(summary):
        return {"seed": seed, "outcome": "error", "reason": result.stderr.strip()}
    with open(summary) as f:
        data = json.load(f)
    data["seed"] = seed
    return data


def percentiles(values):
    if not values:
        return {}
    q = np.percentile(values, [0, 50, 90, 100])
    return {"min": q[0], "median": q[1], "p90": q[2], "max": q[3], "mean": float(np.mean(values))}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--runs", type=int, default=50)
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--first-seed", type=int, default=1)
    parser.add_argument("--out", default="campaign")
    parser.add_argument("--mission", default=DEFAULT_MISSION)
    parser.add_argument("--nav-scale", type=float, nargs=2, default=[1.0, 1.0],
                        metavar=("LO", "HI"), help="navigation error scale range (default 1 1)")
    parser.add_argument("--set", action="append", default=[], dest="overrides",
                        help="passed to every run (e.g. mission.feedforward_factor=0)")
    args = parser.parse_args()
    if args.runs < 1 or args.jobs < 1:
        parser.error("--runs and --jobs must be positive")
    if not 0.0 <= args.nav_scale[0] <= args.nav_scale[1]:
        parser.error("--nav-scale needs 0 <= LO <= HI")
    if not os.access(args.mission, os.X_OK):
        parser.error(f"no uvms_mission at {args.mission} (build it, or pass --mission)")
    import yaml  # only needed once the arguments are valid
    with open(SCENARIO) as f:
        scenario = yaml.safe_load(f)
    out = os.path.abspath(args.out)
    os.makedirs(out, exist_ok=True)

    seeds = range(args.first_seed, args.first_seed + args.runs)
    results = []
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        futures = [pool.submit(run_one, args.mission, out, s, variation(s, scenario, args.nav_scale),
                               args.overrides) for s in seeds]
        for future in concurrent.futures.as_completed(futures):
            r = future.result()
            results.append(r)
            print(f"seed {r['seed']:4d}: {r['outcome']}"
                  + (f" ({r.get('abort_cause') or r.get('reason')})"
                     if r["outcome"] != "succeeded" else ""), flush=True)
    results.sort(key=lambda r: r["seed"])

    succeeded = [r for r in results if r["outcome"] == "succeeded"]
    points = [p for r in results for p in r.get("probe_points", []) if p["probed"]]
    report = {
        "runs": len(results),
        "succeeded": len(succeeded),
        "success_rate": len(succeeded) / len(results),
        "failed_seeds": [{"seed": r["seed"], "why": r.get("abort_cause") or r.get("reason", "")}
                         for r in results if r["outcome"] != "succeeded"],
        "detachments": sum(r.get("detachments", 0) for r in results),
        "points_probed": len(points),
        "points_within_band": sum(1 for p in points if p["within_band"]),
        "force_rms_error": percentiles([p["rms_error"] for p in points]),
        "touch_metrics": {key: percentiles([p[key] for p in points]) for key, _, _ in
                          TOUCH_THRESHOLDS},
        "touch_threshold_failures": {
            key: sum(1 for p in points if not passes(p[key], limit))
            for key, limit, passes in TOUCH_THRESHOLDS},
        "settled_force_error": percentiles(
            [abs(p["settled_mean"] - p["desired_force"]) for p in points]),
        "navigation": {
            key: percentiles([r["navigation"][key] for r in results
                              if r.get("navigation", {}).get("samples", 0) > 0])
            for key in ("position_error_rms", "position_error_max", "final_drift",
                        "heading_error_max")},
        "mission_time": percentiles([r["mission_time"] for r in succeeded]),
        "wall_time": percentiles([r["wall_time"] for r in results if "wall_time" in r]),
    }
    with open(os.path.join(out, "campaign.json"), "w") as f:
        json.dump(report, f, indent=2)

    def line(name, stats, unit):
        if stats:
            print(f"  {name:<22} mean {stats['mean']:7.2f}  min {stats['min']:7.2f}  median "
                  f"{stats['median']:7.2f}  p90 {stats['p90']:7.2f}  max {stats['max']:7.2f} {unit}")
    print(f"\ncampaign: {report['succeeded']}/{report['runs']} succeeded "
          f"({100 * report['success_rate']:.0f} %), {report['detachments']} detachment(s), "
          f"{report['points_within_band']}/{report['points_probed']} probed points in band")
    line("force RMS error", report["force_rms_error"], "N")
    line("settled force error", report["settled_force_error"], "N")
    for key, limit, _ in TOUCH_THRESHOLDS:
        line(key.replace("_", " "), report["touch_metrics"][key], "")
        print(f"  {'':<22} {report['touch_threshold_failures'][key]} of "
              f"{report['points_probed']} points break the threshold {limit}")
    nav = report["navigation"]
    line("nav position RMS", {k: v * 100 for k, v in nav["position_error_rms"].items()}, "cm")
    line("nav position max", {k: v * 100 for k, v in nav["position_error_max"].items()}, "cm")
    line("nav final drift", {k: v * 100 for k, v in nav["final_drift"].items()}, "cm")
    line("nav heading max", {k: np.degrees(v) for k, v in nav["heading_error_max"].items()}, "deg")
    line("mission time", report["mission_time"], "s")
    line("wall time per run", report["wall_time"], "s")
    print(f"results: {os.path.join(out, 'campaign.json')}")
    return 0 if report["succeeded"] == report["runs"] else 1


if __name__ == "__main__":
    sys.exit(main())
