#!/usr/bin/env python3
"""Times the whole fenyx CLI side by side with glslangValidator, in rounds that interleave every
command (so a change of load hits all of them alike), and prints medians and the ratios the
targets in bench/README.md are stated in. It also checks that the outputs it times are right:
-j 1, -j 2 and a cache rebuild give byte-identical trees, and the rebuild hit the cache only.

  bench/cli_bench.py [--build build-perf] [--rounds 5] [--only latency,batch,cache,scale]
                     [--wait-load 1.5] [--keep DIR]

Needs build/fenyx and build/bench/fenyx_bench_graphs (cmake -DFENYX_BUILD_BENCH=ON) and
glslangValidator on PATH. Timings never decide an exit code: this is a benchmark, not a test.
"""
import argparse, filecmp, os, resource, shutil, statistics, subprocess, sys, tempfile, time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def run(cmd, cwd=None, env=None):
    """Wall seconds and CPU seconds (user + system of the command and its children)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    r = subprocess.run(cmd, cwd=cwd, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if r.returncode != 0:
        sys.exit(f'{" ".join(cmd)}: exit {r.returncode}\n{r.stderr}')
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu, r.stderr


def spin(seconds_of_work, threads):
    """A CPU-bound probe: the same total work on 1 or 2 processes. Under other sessions' load the
    kernel's autogroup scheduler gives this session one share whatever its thread count; then
    no -j can be faster than -j 1, and this probe shows it (speedup 1.0 instead of 2.0)."""
    code = 'import sys\nn=int(sys.argv[1])\nx=0\nfor i in range(n): x+=i\n'
    n = str(int(4_000_000 * seconds_of_work / threads))
    start = time.perf_counter()
    procs = [subprocess.Popen([sys.executable, '-c', code, n]) for _ in range(threads)]
    for p in procs: p.wait()
    return time.perf_counter() - start


def fresh(entry):
    cmd, cwd, _ = entry
    if cwd:  # glslangValidator writes vert.spv and frag.spv where it runs
        for f in ('vert.spv', 'frag.spv'):
            if os.path.exists(os.path.join(cwd, f)): os.remove(os.path.join(cwd, f))
    else:
        out = cmd[cmd.index('-o') + 1]
        shutil.rmtree(out, ignore_errors=True)
        os.makedirs(out)


def same_trees(a, b):
    ca = sorted(os.listdir(a)); cb = sorted(os.listdir(b))
    if ca != cb: return False
    match, mismatch, errors = filecmp.cmpfiles(a, b, ca, shallow=False)
    return not mismatch and not errors


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--build', default=os.path.join(ROOT, 'build-perf'))
    ap.add_argument('--rounds', type=int, default=5)
    ap.add_argument('--only', default='latency,batch,cache,scale')
    ap.add_argument('--batch', type=int, default=200)
    ap.add_argument('--wait-load', type=float, default=0, help='wait (up to 30 min) for a 1-minute load average below this')
    ap.add_argument('--keep', help='work in this directory and keep it')
    args = ap.parse_args()
    fenyx = os.path.join(args.build, 'fenyx')
    gen = os.path.join(args.build, 'bench', 'fenyx_bench_graphs')
    only = set(args.only.split(','))
    if args.wait_load:
        deadline = time.time() + 1800
        while os.getloadavg()[0] >= args.wait_load and time.time() < deadline:
            time.sleep(10)

    work = args.keep or tempfile.mkdtemp(prefix='fenyx_cli_bench_')
    os.makedirs(work, exist_ok=True)
    j = lambda *p: os.path.join(work, *p)
    subprocess.run([gen, work, '--batch', str(args.batch), '--scale', '10000', '--scale', '20000'], check=True)
    batch = sorted(j('batch', f) for f in os.listdir(j('batch')))
    # The generated graphs name the repository's textures, outside their own folder: allowed
    # explicitly, as the path policy asks of any document (docs/reliability.md).
    batch += ['--allow-path', os.path.join(ROOT, 'graphs', 'textures')]
    seed = os.path.join(ROOT, 'graphs', 'seed_phong.json')
    for d in ('one', 'gv', 'b1', 'b2', 'bc', 'bw', 's'):
        os.makedirs(j(d), exist_ok=True)
    run([fenyx, 'compile', seed, '-o', j('gv')])  # the sources glslangValidator compiles

    cache = j('cache')
    cmds = {}
    if 'latency' in only or 'batch' in only or 'scale' in only:
        cmds['glslangValidator'] = (['glslangValidator', '-V', 'seed_phong.vert.glsl', 'seed_phong.frag.glsl'], j('gv'), {})
    if 'latency' in only:
        # For reference: glslangValidator with glibc's tunables for what fenyx does to its heap
        # (cli/main.cpp: reserveHeap), and fenyx without it.
        cmds['gV, THP heap'] = (cmds['glslangValidator'][0], j('gv'),
                                {'GLIBC_TUNABLES': 'glibc.malloc.hugetlb=1:glibc.malloc.top_pad=33554432'})
    if 'latency' in only:
        cmds['one'] = ([fenyx, 'compile', seed, '-o', j('one')], None, {})
        cmds['one -j 1'] = ([fenyx, 'compile', seed, '-o', j('one'), '-j', '1'], None, {})
        cmds['one, helper'] = ([fenyx, 'compile', seed, '-o', j('one')], None, {'FENYX_HELPER': '1'})
        cmds['one, threads'] = ([fenyx, 'compile', seed, '-o', j('one')], None, {'FENYX_HELPER': '0'})
        cmds['one, no THP heap'] = ([fenyx, 'compile', seed, '-o', j('one')], None, {'FENYX_HEAP': '0'})
    if 'batch' in only:
        cmds['batch -j 1'] = ([fenyx, 'compile', *batch, '-o', j('b1'), '-j', '1'], None, {})
        cmds['batch -j 2'] = ([fenyx, 'compile', *batch, '-o', j('b2'), '-j', '2'], None, {})
    if 'cache' in only:
        cmds['cache cold'] = ([fenyx, 'compile', *batch, '-o', j('bc'), '-j', '2', '--cache', cache], None, {})
        cmds['cache warm'] = ([fenyx, 'compile', *batch, '-o', j('bw'), '-j', '2', '--cache', cache], None, {})
    if 'scale' in only:
        cmds['10k nodes'] = ([fenyx, 'compile', j('scale', 'scale_10000.json'), '-o', j('s')], None, {})
        cmds['20k nodes'] = ([fenyx, 'compile', j('scale', 'scale_20000.json'), '-o', j('s')], None, {})

    wall = {k: [] for k in cmds}
    cpu = {k: [] for k in cmds}
    probe = {1: [], 2: []}
    loads = [os.getloadavg()]
    env = dict(os.environ, FENYX_STATS='1')
    names = list(cmds)
    for r in range(args.rounds):
        order = names[r % len(names):] + names[:r % len(names)]  # rotate: no command always first
        if 'cache cold' in order:  # cold must run right before warm, on an emptied cache
            order.remove('cache warm')
            order.insert(order.index('cache cold') + 1, 'cache warm')
        for k in order:
            # Every run writes new files, as a first build does (renaming over existing files costs
            # more on ext4), except the warm rebuild, which rewrites the cold run's outputs.
            if k == 'cache cold':
                shutil.rmtree(cache, ignore_errors=True)
            if k != 'cache warm':
                fresh(cmds[k])
            cmd, cwd, extra = cmds[k]
            w, c, err = run(cmd, cwd=cwd, env=dict(env, **extra))
            wall[k].append(w)
            cpu[k].append(c)
            if k == 'cache warm' and ' 0 misses' not in err:
                sys.exit('the warm rebuild missed the cache: ' + err)
        for t in (1, 2):
            probe[t].append(spin(0.25, t))
        loads.append(os.getloadavg())

    # Correctness of what was timed.
    if 'batch' in only and not same_trees(j('b1'), j('b2')): sys.exit('-j 1 and -j 2 outputs differ')
    if 'cache' in only:
        if not same_trees(j('bc'), j('bw')): sys.exit('cold and warm cache outputs differ')
        if 'batch' in only and not same_trees(j('b1'), j('bw')): sys.exit('cached and uncached outputs differ')

    med = {k: statistics.median(v) for k, v in wall.items()}
    medcpu = {k: statistics.median(v) for k, v in cpu.items()}
    # A ratio of two commands: the median over rounds of the per-round ratio (robust to load drift).
    def ratio(a, b, table=wall):
        return statistics.median(x / y for x, y in zip(table[a], table[b]))

    print(f'machine: {os.cpu_count()} CPUs; load average before {loads[0][0]:.2f}, during '
          f'{statistics.median(l[0] for l in loads):.2f} (1-minute, median of {len(loads)} samples), '
          f'after {loads[-1][0]:.2f}')
    print(f'parallelism probe (2 processes vs 1, same work): speedup {statistics.median(a / b for a, b in zip(probe[1], probe[2])):.2f} '
          '(2.00 = both cores free for this session)')
    print(f'{args.rounds} rounds, every command once per round, in rotated order\n')
    print(f'{"command":18} {"wall median":>12} {"wall min":>9} {"cpu median":>11}')
    for k in names:
        print(f'{k:18} {med[k]:11.3f}s {min(wall[k]):8.3f}s {medcpu[k]:10.3f}s')
    print()
    g = 'glslangValidator'
    rows = []
    if 'latency' in only:
        rows.append(('one graph / glslangValidator (2 GLSL stages)', ratio('one', g), '<= 1.10', ratio('one', g) <= 1.10))
        rows.append(('  same, CPU time', ratio('one', g, cpu), '(info)', None))
        rows.append(('one graph -j 1 / glslangValidator', ratio('one -j 1', g), '(info)', None))
        rows.append(('one graph, helper process / glslangValidator', ratio('one, helper', g), '(info)', None))
        rows.append(('one graph, threads only / glslangValidator', ratio('one, threads', g), '(info)', None))
        rows.append(('one graph, no THP heap / glslangValidator', ratio('one, no THP heap', g), '(info)', None))
        rows.append(('one graph / glslangValidator with THP heap', ratio('one', 'gV, THP heap'), '(info)', None))
    if 'batch' in only:
        rows.append((f'{args.batch} graphs -j 2 / glslangValidator', ratio('batch -j 2', g), '<= 6.0', ratio('batch -j 2', g) <= 6.0))
        rows.append((f'{args.batch} graphs -j 1 / -j 2', ratio('batch -j 1', 'batch -j 2'), '>= 1.70', ratio('batch -j 1', 'batch -j 2') >= 1.70))
    if 'cache' in only:
        rows.append(('cold cache / warm cache rebuild', ratio('cache cold', 'cache warm'), '>= 10', ratio('cache cold', 'cache warm') >= 10))
    if 'scale' in only:
        rows.append(('10k-node graph, seconds', med['10k nodes'], '< 2.0', med['10k nodes'] < 2.0))
        rows.append(('20k / 10k nodes', ratio('20k nodes', '10k nodes'), '<= 2.30', ratio('20k nodes', '10k nodes') <= 2.30))
    print(f'{"ratio":48} {"value":>8}  {"target":8} met')
    for name, value, target, met in rows:
        print(f'{name:48} {value:8.3f}  {target:8} {"" if met is None else "yes" if met else "NO"}')
    if not args.keep: shutil.rmtree(work, ignore_errors=True)


if __name__ == '__main__':
    main()
