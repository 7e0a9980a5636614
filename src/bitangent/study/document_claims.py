"""docs/study.md's section on the paper's claims (`document.render_document`): per claim a
table of each design's comparisons, and the verdict counted from them."""

from __future__ import annotations

from .document_extra import ci_text, summary_of

__all__ = ["claims_section", "CLAIM_WORDS"]

CLAIM_WORDS = {"length_grows_with_static": "path length grows with the static obstacles",
               "length_grows_with_people": "path length grows with the moving obstacles",
               "time_grows_with_static": "time of arrival grows with the static obstacles",
               "time_grows_with_people": "time of arrival grows with the moving obstacles"}


def claims_section(runs) -> list[str]:
    out = ["## 2. The paper's claims, per design", "",
           "A claim is tested between the smallest and the largest count of the grid, the "
           "other count held at each of its levels, for PST and VCT (time: the delay policy). "
           "Nested: paired by seed (bootstrap CI of the mean difference, Wilcoxon p). "
           "Independent: unpaired (scipy's two-sample percentile bootstrap, Mann-Whitney p). "
           "`P(one scene)` is the chance that one scene per count, as the paper ran, shows "
           "growth. Verdicts: *grows* (CI above 0 and p < 0.05), *no change* (every paired "
           "difference is 0, by construction), *no evidence*.", ""]
    for claim, words in CLAIM_WORDS.items():
        out += [f"### {words.capitalize()}", "",
                "| design | planner | compared | held at | n | mean diff [95 % CI] | p | "
                "P(one scene) | verdict |", "|" + "---|" * 9]
        entries = []
        for name in ("nested", "independent"):
            for c in summary_of(runs, name, "claims", []):
                if c["claim"] != claim:
                    continue
                entries.append(c)
                stat = ("–" if not c["n"] else
                        f"{c['mean_diff']:+.2f} {ci_text(c['ci95'])} | {c['p']:.2g} | "
                        f"{c['p_one_scene']:.2f}")
                out.append(f"| {c['design']} | {c['planner']} | {c['fewer']} → {c['more']} | "
                           f"{c['fixed']} = {c['level']} | {c['n']} | {stat} | {c['verdict']} |")
        out += ["", _claim_sentence(claim, entries), ""]
    return out


def _claim_sentence(claim, entries) -> str:
    """The verdict on one claim, design by design, counted from its table's entries."""
    parts, holds, rank_more = [], {}, False
    for design in ("nested", "independent"):
        mine = [c for c in entries if c["design"] == design and c["n"]]
        if not mine:
            continue
        n = len(mine)
        grows = sum(c["verdict"] == "grows" for c in mine)
        rank = sum(c["p"] < 0.05 for c in mine)
        above = sum(c["ci95"][0] > 0 for c in mine)
        zero = sum(c["verdict"] == "no change" for c in mine)
        holds[design] = grows == n
        rank_more = rank_more or (design == "independent" and rank > above)
        parts.append(f"{design}: grows in {grows} of {n} comparisons" +
                     (f", every difference 0 in {zero}" if zero else
                      f" (p < 0.05 in {rank}, mean's CI above 0 in {above})"))
    said = "; ".join(parts)
    if claim == "length_grows_with_people":
        return (f"**Does not hold** ({said}). On the nested design that is by construction, "
                "not a finding against the paper: the planners ignore people and the static "
                "scene is the same for every people count. On independent scenes the "
                "differences are scene-to-scene variation around 0; with one scene per "
                "configuration, as in the paper, growth shows by chance about as often as "
                "not (`P(one scene)`).")
    if holds and all(holds.values()):
        return f"**Holds** on every design run ({said})."
    if holds.get("nested"):
        why = (" (the rank test sees a shift more often than the mean's CI clears 0: a few "
               "long delays widen the mean's interval)" if rank_more else "")
        return (f"**Holds on the nested design** ({said}). Pairing removes the scene-to-scene "
                "variance; on independent scenes the same effect is mostly within it at this "
                f"number of scenes{why}.")
    return f"**Not supported** ({said})."

