#!/usr/bin/env python3
"""Compiles every HLSL stage file under DIR/*/ with Slang (the slangpy wheel's compiler, on
its CPU device: no GPU needed): load, find the entry point `main`, link. Prints
"ACCEPTED REFUSED SECONDS" and each refusal; exits 1 if any file is refused or none is found.

    python3 tests/slang_check.py DIR        (pip install slangpy)
"""
import glob, re, sys, time

try:
    import slangpy as spy
except ImportError as e:
    print(f"slangpy is not installed ({e}): pip install slangpy", file=sys.stderr)
    sys.exit(2)

d = spy.create_device(type=spy.DeviceType.cpu)
files = sorted(glob.glob(sys.argv[1] + '/*/*.hlsl'))
ok = 0; bad = []
t = time.time()
for f in files:
    stage = 'vertex' if f.endswith('.vs.hlsl') else 'fragment'
    src = open(f).read()
    # slangc takes the stage on the command line (-stage); through the API it is the attribute.
    src2, n = re.subn(r'^(\w+\s+main\s*\()', f'[shader("{stage}")]\n\\1', src, count=1, flags=re.M)
    try:
        m = d.load_module_from_source('m' + re.sub(r'\W', '_', f), src2)
        e = m.entry_point("main")
        d.link_program([m], [e])
        ok += 1
    except Exception as e:
        bad.append((f, str(e)[:400]))
print(ok, len(bad), f'{time.time()-t:.1f}s')
for b in bad[:3]:
    print(b)
sys.exit(0 if files and not bad else 1)
