"""The benchmarks' figure code, shared by tools/bench-learning and tools/bench-compare: a run is judged by its
summary.json (written by `vertebra learn` or `vertebra baseline`, which compute the figures from the centre of
mass's track, sim_host/progress.hpp), and a set of runs by the median and quartiles of those figures.

Also the variants: a copy of a robot file with some [table] keys set. Standard library only.
"""
import json
import math
import os
import statistics
import sys


def fail(message):
    """Ends the calling script with status 2 and `message`, under the script's name."""
    print(f"{os.path.basename(sys.argv[0])}: {message}", file=sys.stderr)
    sys.exit(2)


def parse_variant(text):
    name, sep, assignments = text.partition(":")
    if not sep or not name or not assignments:
        fail(f"--variant {text}: expected NAME:TABLE.KEY=VALUE[,TABLE.KEY=VALUE...]")
    tables = {}
    for item in assignments.split(","):
        key, sep, value = item.partition("=")
        table, dot, leaf = key.partition(".")
        if not sep or not dot or not table or not leaf or not value:
            fail(f"--variant {text}: '{item}' is not TABLE.KEY=VALUE (e.g. learner.decision=best_law)")
        tables.setdefault(table, []).append((leaf, value))
    return name, tables


def toml_value(value):
    try:
        float(value)
        return value
    except ValueError:
        pass
    if value in ("true", "false") or value.startswith('"'):
        return value
    return json.dumps(value)


def variant_file(robot, out, name, tables):
    """A copy of the robot file with the variant's keys set: a key already in its table is replaced, a table the
    file lacks is appended."""
    with open(robot) as f:
        lines = f.read().rstrip("\n").splitlines()
    for table, keys in tables.items():
        names = {k for k, _ in keys}
        setting = [f"{k} = {toml_value(v)}  # benchmark variant {name}" for k, v in keys]
        header = next((i for i, line in enumerate(lines) if line.strip() == f"[{table}]"), None)
        if header is None:
            lines += ["", f"[{table}]"] + setting
            continue
        end = next((i for i in range(header + 1, len(lines)) if lines[i].lstrip().startswith("[")), len(lines))
        body = [line for line in lines[header + 1:end] if line.split("=", 1)[0].strip() not in names]
        lines = lines[:header + 1] + setting + body + lines[end:]
    path = os.path.join(out, f"{name}.toml")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    return path


def quartiles(values):
    """(first quartile, median, third quartile): statistics.quantiles(n=4, method="inclusive")'s interpolation,
    except that an order statistic with no weight is left out, so that an infinite time (a run that never got
    there) makes a quartile infinite only when it takes part in it."""
    data = sorted(values)
    if len(data) < 2:
        return data[0], data[0], data[0]
    m = len(data) - 1
    out = []
    for i in (1, 2, 3):
        j, delta = divmod(i * m, 4)
        out.append(data[j] if delta == 0 else (data[j] * (4 - delta) + data[j + 1] * delta) / 4)
    return tuple(out)


def fmt_time(t, digits=0):
    return "never" if t is None or t == math.inf else f"{t:.{digits}f} s"


def summarise(name, runs, goal):
    fractions = [r.get("fraction_of_reference") for r in runs.values()]
    if any(f is None for f in fractions):
        fail(f"{name}: no fraction of a reference: {next(iter(runs.values())).get('no_fraction_because')}")
    straight = [r["straightness"] for r in runs.values()]
    half = [r.get("time_to_half_reference_s") for r in runs.values()]
    eighty = [r.get("time_to_80pct_reference_s") for r in runs.values()]
    inf = lambda t: math.inf if t is None else t
    row = {
        "variant": name,
        "runs": len(runs),
        "fraction_quartiles": quartiles(fractions),
        "net_speed_mps_median": statistics.median(r["net_speed_mps"] for r in runs.values()),
        "reference_net_speed_mps": next(iter(runs.values()))["reference_net_speed_mps"],
        "runs_at_half_reference": sum(1 for f in fractions if f >= 0.5),
        "straightness_median": statistics.median(straight),
        "time_to_half_reference_s_median": statistics.median(inf(t) for t in half),
        "time_to_80pct_reference_s_median": statistics.median(inf(t) for t in eighty),
        "heading_speed_mps_median": statistics.median(r["heading_speed_mps"] for r in runs.values()),
        "tail_first_runs": sum(1 for r in runs.values() if r["heading_speed_mps"] < 0),
        # What the modules were paid for over the same window: progress along the goal direction (or towards
        # the goal point), as a fraction of the reference. Net progress counts any direction.
        "goal_fraction_quartiles": quartiles([r["reward_speed_mps"] / r["reference_net_speed_mps"]
                                              for r in runs.values()]),
    }
    if goal:
        closest = [r["goal"]["closest_distance_m"] for r in runs.values()]
        row["goal_closest_m_median"] = statistics.median(closest)
        row["goal_reached_runs"] = sum(1 for r in runs.values() if r["goal"].get("reached_s") is not None)
    return row


def read_summary(run_dir):
    """A run's summary.json; a missing or unreadable one ends the script, naming the file."""
    path = os.path.join(run_dir, "summary.json")
    try:
        with open(path) as f:
            summary = json.load(f)
    except OSError as e:
        fail(f"{path}: cannot read the run's summary: {e.strerror}")
    except json.JSONDecodeError as e:
        fail(f"{path}: not JSON: {e}")
    for key in ("fraction_of_reference", "net_speed_mps", "straightness", "time_to_half_reference_s",
                "time_to_80pct_reference_s", "reference_net_speed_mps"):
        if key not in summary:
            fail(f"{path}: no '{key}' (not a learning or baseline run's summary)")
    return summary


def time_quartiles(runs, key):
    """Quartiles of a time-to-X figure over runs, a run that never got there counting as infinitely late."""
    return quartiles([math.inf if r.get(key) is None else r[key] for r in runs.values()])


def fmt_fraction_quartiles(q):
    q1, med, q3 = q
    return f"{100 * med:.0f}% ({100 * q1:.0f}-{100 * q3:.0f}%)"


def fmt_time_quartiles(q, digits=1):
    """Tenths of a second by default: the control period, at which times near the 10 s floor differ."""
    q1, med, q3 = q
    return f"{fmt_time(med, digits)} ({fmt_time(q1, digits)}-{fmt_time(q3, digits)})"


def json_safe(value):
    """`value` with every infinite or NaN number as None (null): JSON has no infinity, and a run that never
    reached a speed has an infinite time to it in the tables."""
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, dict):
        return {k: json_safe(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [json_safe(v) for v in value]
    return value
