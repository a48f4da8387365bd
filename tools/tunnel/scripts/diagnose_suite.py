#!/usr/bin/env python3
"""Runs `aeromu diagnose` on every case of a virtual-tunnel suite, two at a time with one
thread each, keeping each case's JSON (RUNS/<id>.json); cases already done are skipped.

    diagnose_suite.py AEROMU MODEL SUITE RUNS [extra diagnose options...]
Environment: JOBS (default 2), CASES (comma list, default all), FLUTTER=1 (pass each case's
flutter.json as the measured flutter point).
"""
import json, os, subprocess, sys, time
from concurrent.futures import ThreadPoolExecutor

aeromu, model, suite, out = sys.argv[1:5]
extra = sys.argv[5:]
manifest = json.load(open(os.path.join(suite, 'manifest.json')))
ids = manifest['cases']
if os.environ.get('CASES'):
    ids = [i for i in ids if i in os.environ['CASES'].split(',')]
os.makedirs(out, exist_ok=True)


def flutter(case):
    # FLUTTER=1: with each case's measured flutter point (cases/ID/flutter.json).
    if os.environ.get('FLUTTER') != '1':
        return []
    return ['--flutter', os.path.join(suite, 'cases', case, 'flutter.json')]


def run(case):
    path = os.path.join(out, case + '.json')
    if os.path.exists(path) and os.path.getsize(path) > 0:
        return case, 0, 0.0
    t = time.time()
    r = subprocess.run([aeromu, 'diagnose', model, '--data', os.path.join(suite, 'cases', case, 'frf.csv'),
                        '--averages', str(manifest['averages']),
                        '--holdout', ','.join(str(h) for h in manifest['holdout_m_s']),
                        '--json', '--threads', '1'] + extra + flutter(case), capture_output=True, text=True, timeout=1800)
    with open(path if r.returncode == 0 else os.path.join(out, case + '.err'), 'w') as f:
        f.write(r.stdout if r.returncode == 0 else r.stderr)
    return case, r.returncode, time.time() - t


with ThreadPoolExecutor(int(os.environ.get('JOBS', '2'))) as ex:
    for case, rc, dt in ex.map(run, ids):
        print(case, rc, '%.0f s' % dt, flush=True)
