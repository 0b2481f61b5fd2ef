"""Old binary against new: every metric of `simulate --json` equal (wall_ms
left out) over the tlc NTD regimes (closed form, sub-stepped, sqrt zone,
map off). Run from the repository root:
  python3 bench/same_results.py OLD/vesseltune NEW/vesseltune
Exit status: the number of cases that differ."""
import json, subprocess, sys
old, new = sys.argv[1], sys.argv[2]
def strip(x):
    if isinstance(x, dict): return {k: strip(v) for k, v in x.items() if k != 'wall_ms'}
    if isinstance(x, list): return [strip(v) for v in x]
    return x
cases = []
for sc in ['paper-case1', 'paper-case2', 'otter-lemniscate', 'supply-waypoints']:
    cases.append([sc, 'tlc'])
cases += [['paper-case2', 'tlc', '--params', 'bench/tuning_specs/tlc.best.params.json'],
          ['paper-case2', 'tlc', '--param', 'h1=0.0001'],
          ['paper-case2', 'tlc', '--param', 'h1=0.001', '--param', 'r1=500'],
          ['paper-case1', 'tlc', '--param', 'h1=0.0003', '--param', 'r1=5'],
          ['paper-case1', 'tlc', '--param', 'h1=0.0001', '--param', 'r1=2', '--param', 'ntd_closed_form=0'],
          ['paper-case2', 'tlc', '--param', 'h1=0.0005', '--param', 'r1=50']]
bad = 0
for c in cases:
    args = ['simulate', '--scenario', c[0], '--controller', c[1], '--json'] + c[2:]
    a = strip(json.loads(subprocess.run([old] + args, capture_output=True, text=True).stdout))
    b = strip(json.loads(subprocess.run([new] + args, capture_output=True, text=True).stdout))
    print('equal' if a == b else 'DIFFERENT', ' '.join(c))
    bad += a != b
sys.exit(bad)
