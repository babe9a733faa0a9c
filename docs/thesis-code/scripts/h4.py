from analyse import *
base, th = cells("h4m/spec")
import glob, os
def root(n):
    for d in [f"h4m/{n}/spec", f"h4m/{n}"]:
        if os.path.isdir(d + "/EXP02-salience"):
            return d
    return None
bp, br = score(base, th)
print("spec baseline: pairs %d RMS %.3f" % (bp, br))
for n in ["f1", "ior", "wta", "sonar", "laser", "e", "test-e", "gamma", "learner", "thesis-code"]:
    r = root(n)
    if r is None:
        print(n, "not run"); continue
    v, _ = cells(r)
    for k in v:
        if not v[k]:
            v[k] = base[k]  # non-attentive cells of an attention factor: the baseline's runs
    if any(len(x) < 2 for x in v.values()):
        print(n, "incomplete", {k: len(x) for k, x in v.items() if len(x) < 2}); continue
    p, rr = score(v, th)
    print("%-12s move %.3f  pairs %2d  RMS %.3f   per-cell seed means: %s" % (n, move(v, base), p, rr,
          " ".join("%.0f" % mean(list(v[k].values())) for k in v)))
print("baseline cells:", " ".join("%.0f" % mean(list(base[k].values())) for k in base))
print("thesis cells:  ", " ".join("%.0f" % th[k] for k in base))
