#!/usr/bin/env python3
"""Calibrates the diagnosis's ranking (DiagnosisOptions) on a DEVELOPMENT suite's diagnose
JSONs (diagnose_suite.py), never on the sealed seeds 2026 and 2027 (docs/diagnosis.md, "Calibration"):
per-effect thresholds delta_e = the Q-quantile (default 0.6) of ln(chi2_none / chi2_e) over
the cases without e, then delta_0, kappa and the `unexplained` rule by coordinate search
(objective top-1 + top-3/2 - Brier/2), and a half-split check. The servo holds the
latency (a pure delay is a servo with w_n -> infinity): its extra parameters must also earn
a margin over the latency, the Q-quantile of ln(chi2_latency / chi2_servo) over the cases
with a latency and no servo (their spurious gain on pure-delay data).
Several development suites calibrate together; with more than one, each suite is also
scored with the knobs tuned on the others.

    calibrate.py SUITE RUNS [SUITE RUNS ...]
"""
import json, glob, math, os, sys, itertools
args = sys.argv[1:]
if len(args) < 2 or len(args) % 2: sys.exit(__doc__)
EFF = ['end_plates','flap_effectiveness','actuator','sensor_delay','structural_damping','added_mass','root_flexibility','wall_blockage','mounted_store']
recs = []
for suite, runs in zip(args[0::2], args[1::2]):
    for f in sorted(glob.glob(runs + '/*.json')):
        cid = os.path.basename(f)[:-5]
        s = json.load(open(f'{suite}/sealed/{cid}.json')); j = json.load(open(f))
        recs.append((suite + '/' + cid, s['labels'], j['hypotheses']))
def decide(hyps, P):
    S = []
    for h in hyps:
        ef = [] if h['effects'] == 'none' else h['effects'].split('+')
        S.append(math.log(max(h['chi2_eff_per_point'], 0.5)) + 0.01 * h['params'] + h.get('look_elsewhere', 0) + h.get('flutter_evidence', 0) + sum(P['d0'] + P.get(e, 0) for e in ef))
    smin = min(S); ib = S.index(smin)
    cb = hyps[ib]['chi2_eff_per_point']; cn = [h for h in hyps if h['effects'] == 'none'][0]['chi2_eff_per_point']
    une = cb > P['uc'] and cb > P['us'] * cn
    su = smin + (-0.1 if une else 0.5)
    w = [math.exp(-P['k'] * (x - smin)) for x in S]; wu = math.exp(-P['k'] * (su - smin)); tot = sum(w) + wu
    pr = {'unexplained': wu / tot}
    for h, x in zip(hyps, w):
        ef = h['effects'].split('+')
        for e in ef: pr[e] = pr.get(e, 0) + x / tot / len(ef)
    sel = ['unexplained'] if une else hyps[ib]['effects'].split('+')
    rank = list(sel) + [e for e, _ in sorted(pr.items(), key=lambda kv: -kv[1]) if e not in sel]
    return rank, pr
def evaluate(P, subset=None):
    t1 = t3 = n = 0; br = 0
    for cid, lab, hyps in recs:
        if subset is not None and cid not in subset: continue
        if len(lab) != 1: continue
        rank, pr = decide(hyps, P); t = lab[0]; n += 1
        t1 += rank[0] == t; t3 += t in rank[:3]
        br += sum((p - (e == t)) ** 2 for e, p in pr.items()) + (0 if t in pr else 1)
    return t1, t3, br / max(n, 1), n
def objective(P, subset=None):
    t1, t3, br, n = evaluate(P, subset)
    return t1 + 0.5 * t3 - 0.5 * br
q = float(os.environ.get('Q', '0.6'))
def extras(subset=None):
    red = {}
    for cid, lab, hyps in recs:
        if subset is not None and cid not in subset: continue
        cn = [h for h in hyps if h['effects'] == 'none'][0]['chi2_eff_per_point']
        for h in hyps:
            e = h['effects']
            if '+' in e or e == 'none' or e in lab: continue
            red.setdefault(e, []).append(math.log(max(cn, 0.5) / max(h['chi2_eff_per_point'], 0.5)))
    x = {e: max(0.0, sorted(v)[int(q * (len(v) - 1))]) for e, v in red.items()}
    # The servo and the latency are one look-alike pair in FRF-only data: one threshold,
    # so that a tie goes to the hypothesis with fewer parameters.
    x['actuator'] = x['sensor_delay'] = max(x.get('actuator', 0), x.get('sensor_delay', 0))
    gain = []
    for cid, lab, hyps in recs:
        if subset is not None and cid not in subset: continue
        if 'sensor_delay' not in lab or 'actuator' in lab: continue
        c = {h['effects']: h['chi2_eff_per_point'] for h in hyps}
        if 'actuator' in c and 'sensor_delay' in c:
            gain.append(math.log(max(c['sensor_delay'], 0.5) / max(c['actuator'], 0.5)))
    if gain and os.environ.get('NESTED', '1') == '1':
        x['actuator'] += max(0.0, sorted(gain)[int(q * (len(gain) - 1))])
    return x
def tune(subset=None):
    P = {'d0': 0.05, 'k': 8.0, 'uc': 3.0, 'us': 0.5, **extras(subset)}
    grid = {'d0': [0.0, 0.01, 0.02, 0.03, 0.05, 0.08, 0.1, 0.15, 0.2], 'uc': [1.5, 2, 2.5, 3, 4, 5, 7, 10, 1e9],
            'us': [0.2, 0.35, 0.5, 0.65, 0.8, 0.9], 'k': [2, 3, 4, 6, 8, 12, 16, 24]}
    for it in range(3):
        for key, vals in grid.items():
            P[key] = max(vals, key=lambda v: (objective({**P, key: v}, subset), -abs(v - P[key])))
    return P
P = tune()
print('q', q, {k: round(v, 3) for k, v in P.items()})
print('all: top1 %d top3 %d Brier %.3f of %d' % evaluate(P))
ids = [r[0] for r in recs]
suites = sorted({i.rsplit('/', 1)[0] for i in ids})
if len(suites) > 1:
    for test in suites:
        a = {i for i in ids if not i.startswith(test + '/')}; b = set(ids) - a
        Q2 = tune(a)
        print('leave-suite-out: test', test, evaluate(Q2, b), {k: round(v, 3) for k, v in Q2.items()})
for a, b in ((set(ids[0::2]), set(ids[1::2])), (set(ids[1::2]), set(ids[0::2]))):
    Q2 = tune(a)
    print('split: train', evaluate(Q2, a)[:3], 'test', evaluate(Q2, b))
