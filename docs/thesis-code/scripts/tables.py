"""Per-seed tables of H1, H2 and H4 (docs/thesis-code-protocol.md) from the result folders."""
import sys
from analyse import *
H1, H2, H4 = sys.argv[1], sys.argv[2], sys.argv[3]
NAMES = {"salience": "Salience", "sonar": "Sonar", "salience-sonar": "Salience + Sonar", "non": "non-attentive"}
def fmt(v):
    return ", ".join("%.1f" % v[s] for s in sorted(v))
tr, th = cells(H1); un, _ = cells(H2)
print("### H1 and H2: per seed (seeds 1–5), mean count over a seed's 3 test runs\n")
print("| row | column | thesis | trained, 300 episodes: mean | per seed | untrained twin: mean | per seed |")
print("|---|---|---:|---:|---|---:|---|")
for (e, c) in tr:
    print(f"| {e} | {NAMES[c]} | {th[(e, c)]} | {mean(list(tr[(e, c)].values())):.1f} | {fmt(tr[(e, c)])} | "
          f"{mean(list(un[(e, c)].values())):.1f} | {fmt(un[(e, c)])} |")
print()
base, _ = cells(H4 + "/spec")
facs = ["f1", "ior", "wta", "sonar", "laser", "e", "test-e", "gamma", "learner", "thesis-code"]
cols = {}
for n in facs:
    d = f"{H4}/{n}/spec" if os.path.isdir(f"{H4}/{n}/spec/EXP02-salience") else f"{H4}/{n}"
    v, _ = cells(d)
    for k in v:
        if not v[k]:
            v[k] = base[k]
    cols[n] = v
print("### H4: per seed (seeds 1–2, 100 episodes), seed 1 / seed 2\n")
print("| row | column | thesis | spec | " + " | ".join(facs) + " |")
print("|---|---|---:|---|" + "---|" * len(facs))
for (e, c) in base:
    print(f"| {e} | {NAMES[c]} | {th[(e, c)]} | " + " / ".join("%.0f" % base[(e, c)][s] for s in (1, 2)) + " | "
          + " | ".join(" / ".join("%.0f" % cols[n][(e, c)][s] for s in (1, 2)) for n in facs) + " |")
