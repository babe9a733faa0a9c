from analyse import *
import statistics
tr, th = cells("h1/thesis-code"); un, _ = cells("h2-untrained/thesis-code")
print("trained vs untrained move (RMS ln ratio): %.3f" % move(tr, un))
for k in tr:
    print(k, "thesis", th[k], "trained %.1f" % mean(list(tr[k].values())), "untrained %.1f" % mean(list(un[k].values())))
print("C1: trained > untrained (one-sided MWU over pooled test runs)")
for sl in ["EXP01-sonar", "EXP02-salience", "EXP02-sonar", "EXP02-salience-sonar"]:
    a = testruns("h1/thesis-code", sl); b = testruns("h2-untrained/thesis-code", sl)
    for m in ["steps", "reward"]:
        x = [float(r[m]) for r in a]; y = [float(r[m]) for r in b]
        p = mannwhitneyu(x, y, alternative="greater").pvalue
        print(f"  {sl} {m}: trained median {statistics.median(x):.0f} mean {mean(x):.1f}, untrained median {statistics.median(y):.0f} mean {mean(y):.1f}, p = {p:.3g}")
a = testruns("h1/thesis-code", "EXP01-sonar"); b = testruns("h2-untrained/thesis-code", "EXP01-sonar")
fs = [float(r["MOVE_FORWARD"]) / float(r["steps"]) for r in a]
print("C4: EXP01 forward share mean %.3f; median survival %.0f; area trained %.1f vs untrained %.1f, p = %.3g" % (
    mean(fs), statistics.median([float(r["steps"]) for r in a]), mean([float(r["areaCells"]) for r in a]),
    mean([float(r["areaCells"]) for r in b]),
    mannwhitneyu([float(r["areaCells"]) for r in a], [float(r["areaCells"]) for r in b], alternative="greater").pvalue))
fsu = [float(r["MOVE_FORWARD"]) / float(r["steps"]) for r in b]
print("   untrained EXP01 forward share %.3f, median survival %.0f" % (mean(fsu), statistics.median([float(r["steps"]) for r in b])))
for name, d in [("trained", "h1/thesis-code"), ("untrained", "h2-untrained/thesis-code")]:
    for sl in ["EXP02-salience", "EXP02-sonar", "EXP01-sonar"]:
        rr = testruns(d, sl)
        print(name, sl, "test steps per run", [int(r["steps"]) for r in rr], "collided", sum(r["collided"] == "true" for r in rr))
