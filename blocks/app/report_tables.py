"""The Table 2 analogue as Markdown and CSV (for ``divesim compare``)."""
from __future__ import annotations

import csv
import io
import math


from .scenarios import BY_KEY, CONTROLLERS, SCENARIOS


def _csv_value(v) -> str:
    if isinstance(v, str):
        return v
    if isinstance(v, bool):
        return str(v).lower()
    return "" if v is None else f"{v:.6g}"


def csv_table(rows: list[dict], columns) -> str:
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(columns)
    for r in rows:
        w.writerow([_csv_value(r.get(c)) for c in columns])
    return buf.getvalue()


def format_number(v, digits=4, missing="—") -> str:
    """``v`` to ``digits`` significant digits; ``missing`` for None or NaN."""
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return missing
    return f"{v:.{digits}g}"


def markdown_table(rows: list[dict], settings: dict) -> str:
    by = {(r["scenario"], r["controller"]): r for r in rows}
    lines = ["# Table 2 analogue: FSMC against ANFSMC", "",
             f"Measured by `{settings['command']}` "
             f"(solver {settings['solver']}, dt {settings['dt']}, controllers sampled every "
             f"0.01 s, stern plane limited to +-25 deg, e = z_d - z on the true depth). "
             "The paper's 'EDFSMC' column is the ANFSMC. The bounds hold for any "
             "controller on a step from rest (|z'| <= u0 = 1.5 m/s): ISE >= h^3/(3 u0), "
             "IAE >= h^2/(2 u0).", ""]
    paper_rows = [s for s in SCENARIOS if s.paper and any((s.key, c) in by
                                                         for c, _ in CONTROLLERS)]
    if paper_rows:
        lines += ["## As in the paper's Table 2", "",
                  "| case | | ISE FSMC | ISE ANFSMC | ISE bound | IAE FSMC | IAE ANFSMC "
                  "| IAE bound |", "|---|---|---|---|---|---|---|---|"]
        for s in paper_rows:
            for who, src in (("ours", None), ("paper", "paper")):
                cells = []
                for metric, idx in (("ISE", 0), ("IAE", 1)):
                    for c, _ in CONTROLLERS:
                        r = by.get((s.key, c))
                        if src == "paper":
                            cells.append(format_number(s.paper[c][idx]))
                        else:
                            cells.append(format_number(r[metric]) if r else "—")
                    any_r = by.get((s.key, "fsmc")) or by.get((s.key, "anfsmc"))
                    cells.append(format_number(any_r[f"{metric}_lower_bound"], 3)
                                 if any_r else "—")
                lines.append(f"| {s.title} | {who} | " + " | ".join(cells) + " |")
        lines.append("")
    lines += bound_section(rows, settings)
    lines += ["## Every scenario", "",
              "| scenario | controller | ISE | IAE | ITAE | overshoot % | 2 % settling s "
              "| max abs(δ) deg | ∫δ² dt rad²s | TV(δ) rad | paper ISE | paper IAE "
              "| ISE bound | IAE bound |",
              "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        s = BY_KEY[r["scenario"]]
        settle = r["settling_2pct_s"]
        unsettled = settle is not None and math.isnan(settle)
        settle_txt = "not settled" if unsettled else format_number(settle)
        cells = [format_number(r[c]) for c in ("ISE", "IAE", "ITAE")]
        cells += [format_number(r["overshoot_pct"], 3), settle_txt,
                  format_number(r["max_abs_delta_deg"], 3)]
        cells += [format_number(r[c]) for c in ("energy_delta2_rad2s", "tv_delta_rad",
                                                "paper_ISE", "paper_IAE")]
        cells += [format_number(r[c], 3) for c in ("ISE_lower_bound", "IAE_lower_bound")]
        lines.append("| " + " | ".join([s.title, r["label"], *cells]) + " |")
    lines.append("")
    return "\n".join(lines)


def bound_section(rows: list[dict], settings: dict) -> list[str]:
    """The step scenarios against the open-loop optimum of ``divesim bound``."""
    by = {(r["scenario"], r["controller"]): r for r in rows}
    keys = [s.key for s in SCENARIOS if any(by.get((s.key, c), {}).get("ISE_optimum")
                                              is not None for c, _ in CONTROLLERS)]
    if not keys:
        return []
    b = settings.get("bound", {})
    lines = ["## Against the open-loop optimum (`divesim bound`)", "",
             f"The optimum is the best stern-plane history for the same plant, limits and "
             f"reference ({b.get('text', '')}); see docs/bound.md. It is a local optimum of "
             "a direct (open-loop, full-knowledge) problem: the true infimum can only be "
             "lower, and no causal controller can beat the infimum, so a ratio is >= 1 only "
             "up to that caveat. The kinematic bounds h^3/(3 u0) and h^2/(2 u0) are beside it.",
             "", "| scenario | ISE optimum | ISE FSMC / opt | ISE ANFSMC / opt | ISE kinematic "
             "| IAE optimum | IAE FSMC / opt | IAE ANFSMC / opt | IAE kinematic |",
             "|---|---|---|---|---|---|---|---|---|"]
    for key in keys:
        f, a = by.get((key, "fsmc"), {}), by.get((key, "anfsmc"), {})
        any_r = f or a
        cells = []
        for m in ("ISE", "IAE"):
            cells += [format_number(any_r[f"{m}_optimum"]),
                      format_number(f.get(f"{m}_ratio"), 3), format_number(a.get(f"{m}_ratio"), 3),
                      format_number(any_r[f"{m}_lower_bound"], 3)]
        lines.append(f"| {BY_KEY[key].title} | " + " | ".join(cells) + " |")
    lines.append("")
    return lines


