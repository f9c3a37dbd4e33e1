"""The markdown table of tools/increment_convergence: the checked figures with their verdicts,
the figures given for information, and both runs' costs."""
import math

# How the values of a unit are written: scale and format.
UNITS = {"MPa": (1e-6, "{:.2f} MPa"), "%": (100.0, "{:.3f} %"), "deg": (1.0, "{:.1f}°"),
         "": (1.0, "{:.4g}")}
# The cost rows first in this order, then any other count column of curve.csv.
LEADING_COUNTS = ("newton_iterations", "rupture_passes", "dem_steps", "dem_evaluations")


def pct(fraction):
    """A strain fraction in percent, as short as it is exact: 0.0075 -> '0.75'."""
    return f"{100 * fraction:.4g}"


def _where(figure):
    if "step" not in figure:
        return ""
    at = f" at {100 * figure['axial_strain']:.3f} %" if "axial_strain" in figure else ""
    return f" (step {figure['step']}{at})"


def value_cell(figure, unit, key="value"):
    """A run's value with the step it was read at, or why it has none."""
    value = figure.get(key)
    if value is None:
        return figure.get("note", "—")
    if unit == "text":
        return str(value)
    scale, form = UNITS[unit]
    shown = form.format(scale * value)
    if unit == "deg" and "resolution_deg" in figure:
        shown += f" ± {figure['resolution_deg']:.1f}°, {figure['course']}"
    return shown + _where(figure)


def amount(kind, value, signed=False):
    """A difference or a bound: relative in %, the strain at the peak in % strain, degrees."""
    if math.isinf(value):
        return "∞"
    sign = "+" if signed else ""
    if kind == "absolute":
        return f"{100 * value:{sign}.3f} % strain"
    if kind == "degrees":
        return f"{value:{sign}.1f}°"
    return f"{100 * value:{sign}.2f} %"


def difference_cell(row):
    if row["difference"] is None:
        return "—"
    return amount(row.get("kind", "relative"), row["difference"], signed=True)


def verdict_cell(row):
    if row["verdict"] == "pass":
        return "pass"
    if row["verdict"] == "fail":
        return "**FAIL**" + (f" ({row['reason']})" if row["reason"] else "")
    return row["reason"]


def _lines(head, rows):
    return [head, "|" + " --- |" * (head.count("|") - 1)] + \
        ["| " + " | ".join(cells) + " |" for cells in rows]


def cost_lines(names, a, b):
    """Both runs' costs: how each ended, the sums of curve.csv, the equilibrium."""
    ca, cb = a["costs"], b["costs"]
    counts = [c for c in LEADING_COUNTS if c in ca["counts"] or c in cb["counts"]]
    for name in list(ca["counts"]) + list(cb["counts"]):
        if name not in counts:
            counts.append(name)

    def ratio(x, y):
        return f"{y / x:.3g}" if isinstance(x, (int, float)) and isinstance(y, (int, float)) \
            and x else "—"

    def ended(run):
        o = run["outcome"]
        code = "" if o["exit_status"] is None else f", exit {o['exit_status']}"
        return f"{o['status']} at {100 * o['reached_strain']:.3f} %{code}"

    def check(run):
        found = run["check_equilibrium"]
        if found is None:
            return "not run"
        return f"{'FAILED' if found['failed'] else 'passed'} ({found['steps']} steps)"

    def job(run):
        return run["outcome"]["job_wall_s"]

    rows = [["how it ended", ended(a), ended(b), "—"],
            ["rows", str(ca["rows"]), str(cb["rows"]), ratio(ca["rows"], cb["rows"])]]
    for name in counts:
        x, y = ca["counts"].get(name), cb["counts"].get(name)
        rows.append([name, "—" if x is None else str(x), "—" if y is None else str(y),
                     ratio(x, y)])
    rows += [["wall_s of the load steps", f"{ca['wall_s']:.1f}", f"{cb['wall_s']:.1f}",
              ratio(ca["wall_s"], cb["wall_s"])],
             ["job wall s (status.txt)", *("—" if job(r) is None else f"{job(r):.1f}"
                                           for r in (a, b)), ratio(job(a), job(b))],
             ["largest residual_ratio", *("—" if c["largest_residual_ratio"] is None else
                                          f"{c['largest_residual_ratio']:.3g}" for c in (ca, cb)),
              "—"],
             ["every row equilibrium 1", *({True: "yes", False: "NO", None: "no column"}[
                 c["all_in_equilibrium"]] for c in (ca, cb)), "—"],
             ["tools/check_equilibrium", check(a), check(b), "—"]]
    return _lines(f"| cost | {names[0]} | {names[1]} | {names[1]}/{names[0]} |", rows)


def markdown(summary):
    names = summary["names"]
    a, b = (summary["runs"][n] for n in names)
    lines = [f"# Increment convergence: {names[1]} against {names[0]}", "",
             f"{names[0]}: `{a['folder']}`; {names[1]}: `{b['folder']}`; bands fitted in the "
             f"{summary['configuration']} configuration.", "",
             f"Passed: {'; '.join(summary['passed']) or 'none'}. "
             f"Failed: {'; '.join(summary['failed_figures']) or 'none'}. "
             f"Not compared: {'; '.join(summary['not_compared']) or 'none'}.", ""]
    lines += _lines(f"| figure | {names[0]} | {names[1]} | difference | bound | verdict |",
                    [[r["figure"], value_cell(r["a"], r["unit"]), value_cell(r["b"], r["unit"]),
                      difference_cell(r), amount(r["kind"], r["bound"]), verdict_cell(r)]
                     for r in summary["checked"]])
    lines += ["", "For information:", ""]
    lines += _lines(f"| figure | {names[0]} | {names[1]} | difference |",
                    [[r["figure"], value_cell(r["a"], r["unit"], r["key"]),
                      value_cell(r["b"], r["unit"], r["key"]),
                      r["reason"] or difference_cell(r)] for r in summary["information"]])
    lines += ["", "Costs (sums over curve.csv's rows):", ""]
    lines += cost_lines(names, a, b)
    return "\n".join(lines) + "\n"
