#!/usr/bin/env python3
"""Scores a suite's diagnose JSONs (diagnose_suite.py) against its sealed truth with the
harness's definitions (top-1/top-3, Brier, S*, flutter before/after); with --delta etc. it
re-ranks the stored hypotheses under other knobs (s = ln chi2_eff + cp p + sum(delta +
extra_e); P ~ exp(-kappa (s - s_min)); the `unexplained` rule), without refitting.

    rescore.py SUITE RUNS [-v] [--delta D --kappa K --uchi2 U --ushare S --extra e=x,...] [--no-flutter]

Runs made with a measured flutter point (diagnose_suite.py with FLUTTER=1) carry each
hypothesis's flutter evidence and written-model flutter speed; re-ranked, the "after" flutter
speed is the selected hypothesis's, and --no-flutter drops the evidence (the FRF-only ranking
of the same fits).
"""
import json, glob, math, sys, os, argparse
from collections import Counter, defaultdict
ap = argparse.ArgumentParser()
ap.add_argument('suite'); ap.add_argument('runs')
ap.add_argument('--delta', type=float); ap.add_argument('--kappa', type=float)
ap.add_argument('--cp', type=float, default=0.01)
ap.add_argument('--uchi2', type=float); ap.add_argument('--ushare', type=float)
ap.add_argument('-v', action='store_true')
ap.add_argument('--extra', default='')
ap.add_argument('--no-flutter', action='store_true')
ap.add_argument('--surrogate', type=float, help='with unexplained and the flutter evidence, write the best fix when it removes this share of the held-out excess over 1 and is no further from the measured flutter point')
a = ap.parse_args()
EXTRA = {kv.split('=')[0]: float(kv.split('=')[1]) for kv in a.extra.split(',') if kv}
recs = []
for f in sorted(glob.glob(a.runs + '/*.json')):
    cid = os.path.basename(f)[:-5]
    s = json.load(open(f'{a.suite}/sealed/{cid}.json'))
    j = json.load(open(f))
    recs.append((cid, s, j))
def decide(j):
    hyps = j['hypotheses']
    if a.delta is None:  # as reported
        probs = {c['effect']: c['probability'] for c in j['candidates']}
        rank = list(j['diagnosis']['effects']) + [c['effect'] for c in j['candidates']]
        r2 = []
        [r2.append(x) for x in rank if x not in r2]
        return r2, probs, j['diagnosis']['effects']
    S = []
    for h in hyps:
        ef = [] if h['effects'] == 'none' else h['effects'].split('+')
        S.append(math.log(max(h['chi2_eff_per_point'], 0.5)) + a.cp * h['params'] + h.get('look_elsewhere', 0) + (0 if a.no_flutter else h.get('flutter_evidence', 0)) + sum(a.delta + EXTRA.get(e, 0) for e in ef))
    smin = min(S); ib = S.index(smin)
    chi_best = hyps[ib]['chi2_eff_per_point']
    chi_none = [h for h in hyps if h['effects'] == 'none'][0]['chi2_eff_per_point']
    une = chi_best > a.uchi2 and chi_best > a.ushare * chi_none
    su = smin + (-0.1 if une else 0.5)
    w = [math.exp(-a.kappa * (x - smin)) for x in S]; wu = math.exp(-a.kappa * (su - smin))
    tot = sum(w) + wu
    probs = defaultdict(float); probs['unexplained'] = wu / tot
    for h, x in zip(hyps, w):
        ef = h['effects'].split('+')
        for e in ef: probs[e] += x / tot / len(ef)
    if une: sel = ['unexplained']
    else: sel = hyps[ib]['effects'].split('+')
    # The written model's flutter speed, when the run has each hypothesis's.
    none = [h for h in hyps if h['effects'] == 'none'][0]
    written = none if une else hyps[ib]
    # The partial fix (DiagnosisOptions::partial_fix_share): only with the flutter evidence,
    # and no further from the measured flutter point than none.
    if une and a.surrogate is not None and not a.no_flutter and hyps[ib]['effects'] != 'none' and \
            none['held_out_chi2'] > 1 and hyps[ib].get('flutter_evidence', 1) <= none.get('flutter_evidence', 0) and \
            none['held_out_chi2'] - hyps[ib]['held_out_chi2'] >= a.surrogate * (none['held_out_chi2'] - 1):
        written = hyps[ib]
    decide.written = written; decide.none = none
    decide.flutter = written.get('flutter_speed_m_s')
    rank = list(sel)
    for e, p in sorted(probs.items(), key=lambda kv: -kv[1]):
        if e not in rank: rank.append(e)
    return rank, probs, sel
top1 = top3 = n = 0; brier = 0; conf = defaultdict(Counter); pairs = []
nonegs = [j['shrinkage']['held_out_chi2']['before'] for cid, s, j in recs if s['labels'] == ['none']]
floor = sorted(nonegs)[len(nonegs)//2] if nonegs else 1
Ss = []
for cid, s, j in recs:
    labels = s['labels']; rank, probs, sel = decide(j)
    G = j['shrinkage']['held_out_chi2']
    if a.delta is not None and decide.written is not decide.none and sel == ['unexplained']:
        G = dict(G, after=G['before'] * decide.written['held_out_chi2'] / decide.none['held_out_chi2'])
    if G['before'] - floor >= 2 * floor:
        Ss.append((cid, (G['before'] - G['after']) / (G['before'] - floor)))
    if len(labels) != 1:
        pairs.append((cid, labels, rank[:3])); continue
    t = labels[0]; n += 1
    top1 += rank[0] == t; top3 += t in rank[:3]
    conf[t][rank[0]] += 1
    b = sum((p - (e == t)) ** 2 for e, p in probs.items()) + (0 if t in probs else 1)
    brier += b
    if a.v: print(cid, t, s['tier'], '%.1f' % s['detectability'], '->', rank[:3], '%.2f' % probs.get(rank[0], 0))
print(f'single {n}: top1 {top1} ({100*top1/max(n,1):.0f}%), top3 {top3} ({100*top3/max(n,1):.0f}%), Brier {brier/max(n,1):.3f}')
for t, c in sorted(conf.items()): print(' ', t, dict(c))
print('floor', round(floor, 2), 'S*:', ' '.join(f'{c}:{x:.2f}' for c, x in Ss))
for p in pairs: print(' pair', *p)
moved = closer = 0; eb = []; ea = []
for cid, s, j in recs:
    tf, t0 = s.get('flutter'), s.get('flutter_without_effects')
    fl = j['shrinkage'].get('flutter', {})
    if not tf or not fl.get('before') or not fl.get('after'): continue
    vb, va, vt = fl['before']['speed_m_s'], fl['after']['speed_m_s'], tf['speed_m_s']
    if a.delta is not None:
        decide.flutter = None
        decide(j)
        if decide.flutter: va = decide.flutter
    eb.append(abs(vb - vt) / vt); ea.append(abs(va - vt) / vt)
    if t0 and abs(vt - t0['speed_m_s']) / t0['speed_m_s'] > 0.02:
        moved += 1; closer += abs(va - vt) < abs(vb - vt)
        if a.v: print('  flutter', cid, s['labels'], 'truth %.2f before %.2f after %.2f' % (vt, vb, va))
med = lambda v: sorted(v)[len(v)//2] if v else float('nan')
print('effect moves V_f > 2 %%: %d cases, written model closer in %d; median |V_f error| before %.2f %%, after %.2f %%' % (moved, closer, 100*med(eb), 100*med(ea)))
big = [x for c, x in Ss]
print('large-gap cases %d: median S* %.2f, S*>=0.7: %d' % (len(big), med(big), sum(x >= 0.7 for x in big)))
