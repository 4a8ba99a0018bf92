#!/usr/bin/env python3
"""Checks `fenyx compile --cache` for what bench/README.md promises, with real processes:
  1. a warm rebuild gives byte-identical outputs, all from the cache;
  2. corrupt entries (truncated, bit-flipped, emptied, garbage, another entry's bytes, a
     directory in the way) are detected, ignored, compiled again and replaced;
  3. concurrent runs sharing one cache all succeed with identical outputs, leaving only whole
     entries; a run killed mid-way leaves none that a later run would accept as valid but wrong;
  4. an unusable cache directory is a warning, not a failure.
A check, not a benchmark (and no ctest: it lives with the benchmarks that motivate the cache).

  bench/check_cache.py [--fenyx build/fenyx] [--graphs N]
"""
import argparse, filecmp, glob, os, random, shutil, signal, subprocess, sys, tempfile, time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def compile_(fenyx, graphs, out, cache, extra=(), expect=0):
    os.makedirs(out, exist_ok=True)
    r = subprocess.run([fenyx, 'compile', *graphs, '-o', out, '--cache', cache, *extra],
                       capture_output=True, text=True, env=dict(os.environ, FENYX_STATS='1'))
    if r.returncode != expect:
        sys.exit(f'exit {r.returncode} (expected {expect}):\n{r.stderr}')
    stats = [l for l in r.stderr.splitlines() if l.startswith('fenyx: cache:')]
    return stats[-1] if stats else r.stderr.strip()


def stat(line, what):
    # "fenyx: cache: H hits, M misses, C corrupt, S stored, F not stored"
    for part in line.split(':', 2)[2].split(','):
        n, name = part.split(None, 1)
        if name.strip() == what: return int(n)
    raise ValueError(line)


def same(a, b):
    names = sorted(os.listdir(a))
    if names != sorted(os.listdir(b)): return False
    return not filecmp.cmpfiles(a, b, names, shallow=False)[1]


def entries(cache):
    return sorted(p for p in glob.glob(os.path.join(cache, '??', '*')) if not os.path.basename(p).startswith('.'))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--fenyx', default=os.path.join(ROOT, 'build', 'fenyx'))
    ap.add_argument('--graphs', type=int, default=24)
    args = ap.parse_args()
    gen = os.path.join(os.path.dirname(args.fenyx), 'bench', 'fenyx_bench_graphs')
    work = tempfile.mkdtemp(prefix='fenyx_cache_check_')
    try:
        subprocess.run([gen, work, '--batch', str(args.graphs)], check=True)
        graphs = sorted(glob.glob(os.path.join(work, 'batch', '*.json')))
        cache = os.path.join(work, 'cache')
        j = lambda *p: os.path.join(work, *p)

        # 1. cold, then warm: same bytes, warm all hits.
        cold = compile_(args.fenyx, graphs, j('ref'), cache, ['-j', '1'])
        warm = compile_(args.fenyx, graphs, j('warm'), cache)
        assert stat(cold, 'hits') == 0 and stat(cold, 'stored') == stat(cold, 'misses'), cold
        assert stat(warm, 'misses') == 0 and stat(warm, 'corrupt') == 0, warm
        assert same(j('ref'), j('warm')), 'warm outputs differ'
        n = len(entries(cache))
        print(f'1. cold: {cold[14:]}; warm: {warm[14:]}; outputs identical; {n} entries')

        # 2. corruption of every kind, each in a different entry.
        files = entries(cache)
        random.Random(1).shuffle(files)
        damage = {
            'truncated': lambda p: open(p, 'r+b').truncate(os.path.getsize(p) // 2),
            'emptied': lambda p: open(p, 'wb').close(),
            'bit flipped in the module': lambda p: flip(p, os.path.getsize(p) - 9),
            'bit flipped in the header': lambda p: flip(p, 20),
            'garbage': lambda p: open(p, 'wb').write(os.urandom(777)),
            "another entry's bytes": lambda p: shutil.copyfile(files[-1], p),
            'a directory in its place': lambda p: (os.remove(p), os.mkdir(p)),
            'grown by a byte': lambda p: open(p, 'ab').write(b'\0'),
        }
        def flip(p, at):
            with open(p, 'r+b') as f:
                f.seek(at); b = f.read(1); f.seek(at); f.write(bytes([b[0] ^ 0x10]))
        victims = dict(zip(damage, files))
        for kind, p in victims.items(): damage[kind](p)
        again = compile_(args.fenyx, graphs, j('again'), cache)
        assert same(j('ref'), j('again')), 'outputs after corruption differ'
        broken = stat(again, 'corrupt')
        print(f'2. after {len(damage)} kinds of damage: {again[14:]}; outputs identical')
        assert broken >= len(damage) - 1, again  # a directory reads as a miss
        assert stat(again, 'stored') + stat(again, 'not stored') >= len(damage), again
        healed = compile_(args.fenyx, graphs, j('healed'), cache)
        replaced = [k for k, p in victims.items() if os.path.isfile(p)]
        print(f'   next run: {healed[14:]}; replaced: {len(replaced)} of {len(victims)}'
              f' (a directory in the way stays: {"yes" if os.path.isdir(victims["a directory in its place"]) else "no"})')
        assert stat(healed, 'corrupt') == 0 and stat(healed, 'misses') <= 1, healed

        # 3. concurrent runs on an empty cache.
        shutil.rmtree(cache)
        for i in range(4): os.makedirs(j(f'c{i}'))
        procs = [subprocess.Popen([args.fenyx, 'compile', *graphs, '-o', j(f'c{i}'), '--cache', cache, '-j', '2'],
                                  stderr=subprocess.PIPE, text=True) for i in range(4)]
        codes = [p.wait() for p in procs]
        assert codes == [0] * 4, [p.stderr.read() for p in procs]
        assert all(same(j('ref'), j(f'c{i}')) for i in range(4)), 'concurrent outputs differ'
        check = compile_(args.fenyx, graphs, j('after'), cache)
        assert stat(check, 'misses') == 0 and stat(check, 'corrupt') == 0, check
        temps = glob.glob(os.path.join(cache, '??', '.*'))
        print(f'3. 4 concurrent cold runs: all exit 0, identical outputs; then {check[14:]}; {len(temps)} temporaries left')
        # Killed while storing: whatever it leaves, the next run is correct and finds nothing corrupt.
        shutil.rmtree(cache)
        os.makedirs(j('k'))
        for delay in (0.05, 0.15, 0.3):
            p = subprocess.Popen([args.fenyx, 'compile', *graphs, '-o', j('k'), '--cache', cache], stderr=subprocess.DEVNULL)
            time.sleep(delay)
            p.send_signal(signal.SIGKILL)
            p.wait()
        after_kill = compile_(args.fenyx, graphs, j('ak'), cache)
        assert same(j('ref'), j('ak')) and stat(after_kill, 'corrupt') == 0, after_kill
        print(f'   after 3 runs killed mid-way: {after_kill[14:]}; outputs identical')

        # 4. an unusable cache directory.
        blocker = j('not_a_dir')
        open(blocker, 'w').write('x')
        os.makedirs(j('u'))
        r = subprocess.run([args.fenyx, 'compile', graphs[0], '-o', j('u'), '--cache', os.path.join(blocker, 'c')],
                           capture_output=True, text=True)
        assert r.returncode == 0 and 'warning' in r.stderr, r.stderr
        print(f'4. unusable cache directory: exit 0 with "{r.stderr.strip()}"')
        print('cache checks passed')
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == '__main__':
    main()
