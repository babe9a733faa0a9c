"""Cell values, table scores and claims from conaim result folders (slug/seed-n/{summary.json,test.csv})."""
import json, math, os, sys, csv
from scipy.stats import mannwhitneyu

ROWS = [("EXP02", "EXP01"), ("EXP05", "EXP04"), ("EXP03", "EXP01"), ("EXP06", "EXP04")]
COLS = ["salience", "sonar", "salience-sonar", "non"]

def runs(root, slug):
    d = os.path.join(root, slug)
    out = {}
    if not os.path.isdir(d):
        return out
    for s in sorted(os.listdir(d)):
        p = os.path.join(d, s, "summary.json")
        if os.path.exists(p):
            out[int(s.split("-")[1])] = d + "/" + s
    return out

def slug(row, col):
    e, non = row
    return f"{non}-sonar" if col == "non" else f"{e}-{col}"

def cells(root, seeds=None):
    """{(row, col): {seed: measured}} and thesis values."""
    vals, thesis = {}, {}
    for row in ROWS:
        for col in COLS:
            sl = slug(row, col)
            r = runs(root, sl)
            v = {}
            for s, d in r.items():
                if seeds and s not in seeds:
                    continue
                j = json.load(open(d + "/summary.json"))
                v[s] = j["thesis"]["measured"]
                thesis[(row[0], col)] = j["thesis"]["thesisValue"]
            vals[(row[0], col)] = v
    return vals, thesis

def mean(v):
    return sum(v) / len(v) if v else float("nan")

def score(vals, thesis):
    pairs = 0
    for row in ROWS:
        e = row[0]
        m = [mean(list(vals[(e, c)].values())) for c in COLS]
        t = [thesis[(e, c)] for c in COLS]
        for i in range(4):
            for j in range(i + 1, 4):
                if (t[i] - t[j]) * (m[i] - m[j]) > 0:
                    pairs += 1
    sq = [math.log((mean(list(vals[k].values())) + 1) / (thesis[k] + 1)) ** 2 for k in vals]
    return pairs, math.sqrt(sum(sq) / len(sq))

def move(a, b):
    """RMS of ln((a + 1)/(b + 1)) over the cells' seed means."""
    sq = [math.log((mean(list(a[k].values())) + 1) / (mean(list(b[k].values())) + 1)) ** 2 for k in a]
    return math.sqrt(sum(sq) / len(sq))

def testruns(root, sl, seeds=None):
    rows = []
    for s, d in runs(root, sl).items():
        if seeds and s not in seeds:
            continue
        with open(d + "/test.csv") as f:
            for r in csv.DictReader(f):
                rows.append(r)
    return rows

if __name__ == "__main__":
    for root in sys.argv[1:]:
        v, t = cells(root)
        p, r = score(v, t)
        print(root, "pairs", p, "RMS %.3f" % r)
