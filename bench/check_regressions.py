#!/usr/bin/env python3
"""The regression guard of bench/ (issue 17, target 8): runs the in-process stage benchmarks of
fenyx_compile_bench for the graphs of bench/README.md's table "Stages in process", compares the
fastest of each benchmark's repetitions (interference from other work only adds time, so the
minimum is the steadiest figure on a shared host) with the figure the table gives, and prints every stage that got more than --threshold
(default 10%) slower. Exit status 1 when one did, 0 otherwise; never part of ctest (timings are not
pass/fail tests: on a shared host rerun before believing a regression).

    python3 bench/check_regressions.py --build build [--threshold 0.10] [--repetitions 5]

The figures are read from the README itself, so keeping them current is editing that table.
"""
import argparse
import json
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TABLE = '### Stages in process'

# Table row label -> the benchmark names of its cells, per graph: one name, or a GLSL / HLSL pair.
ROWS = {
    'load (parse + type check)': ['BM_Load/{g}'],
    'IR passes': ['BM_Passes/{g}'],
    'layout': ['BM_Layout/{g}'],
    'print fragment GLSL / HLSL': ['BM_PrintFragment/{g}/glsl', 'BM_PrintFragment/{g}/hlsl'],
    'glslang fragment GLSL / HLSL': ['BM_Glslang/{g}/glsl', 'BM_Glslang/{g}/hlsl'],
    'spirv-opt GLSL / HLSL': ['BM_SpirvOptimize/{g}/glsl', 'BM_SpirvOptimize/{g}/hlsl'],
    'spirv-val GLSL / HLSL': ['BM_SpirvValidate/{g}/glsl', 'BM_SpirvValidate/{g}/hlsl'],
    'whole material, a new one (vertex stages memoized)': ['BM_CompileMaterial/{g}'],
    'whole material recompiled (every stage memoized)': ['BM_CompileMaterialAgain/{g}'],
}
UNITS = {'us': 1.0, 'ms': 1000.0}


def readme_figures(path):
    """{benchmark name: microseconds} from the README's stage table."""
    lines = open(path, encoding='utf-8').read().splitlines()
    start = next(i for i, l in enumerate(lines) if l.startswith(TABLE))
    rows = []
    for line in lines[start + 1:]:
        if line.startswith('|'):
            rows.append([c.strip() for c in line.strip('|').split('|')])
        elif rows:
            break
    graphs = rows[0][1:]
    figures = {}
    for row in rows[2:]:  # past the header and its --- line
        label, cells = row[0], row[1:]
        if label not in ROWS:
            sys.exit(f'check_regressions.py: the README row {label!r} names no benchmark (update ROWS)')
        for graph, cell in zip(graphs, cells):
            m = re.fullmatch(r'([\d.]+)(?:\s*/\s*([\d.]+))?\s*(us|ms)', cell)
            if not m:
                sys.exit(f'check_regressions.py: cannot read the figure {cell!r} ({label}, {graph})')
            values = [v for v in m.group(1, 2) if v is not None]
            names = ROWS[label]
            if len(values) != len(names):
                sys.exit(f'check_regressions.py: {label}, {graph}: expected {len(names)} figures, got {cell!r}')
            for name, value in zip(names, values):
                figures[name.format(g=graph)] = float(value) * UNITS[m.group(3)]
    return figures


def measure(bench, names, repetitions):
    """{benchmark name: the least real time of its repetitions, in microseconds}."""
    pattern = '^(' + '|'.join(re.escape(n) for n in names) + ')$'
    out = subprocess.run([bench, f'--benchmark_filter={pattern}', '--benchmark_format=json',
                          f'--benchmark_repetitions={repetitions}', '--benchmark_min_time=0.2'],
                         check=True, capture_output=True, text=True).stdout
    runs = {}
    for b in json.loads(out)['benchmarks']:
        if b.get('run_type') == 'aggregate':
            continue
        unit = {'ns': 1e-3, 'us': 1.0, 'ms': 1e3, 's': 1e6}[b['time_unit']]
        runs.setdefault(b['run_name'], []).append(b['real_time'] * unit)
    return {name: min(times) for name, times in runs.items()}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    parser.add_argument('--build', default=os.path.join(ROOT, 'build'))
    parser.add_argument('--readme', default=os.path.join(ROOT, 'bench', 'README.md'))
    parser.add_argument('--threshold', type=float, default=0.10)
    parser.add_argument('--repetitions', type=int, default=5)
    args = parser.parse_args()
    bench = os.path.join(args.build, 'bench', 'fenyx_compile_bench')
    if not os.access(bench, os.X_OK):
        sys.exit(f'check_regressions.py: {bench} is missing: configure with -DFENYX_BUILD_BENCH=ON and build')
    figures = readme_figures(args.readme)
    # Other sessions' work on the same cores slows every stage alike: say how loaded the host was.
    print('load average before: %.2f %.2f %.2f (%d cores)' % (*os.getloadavg(), os.cpu_count()))
    measured = measure(bench, sorted(figures), args.repetitions)
    missing = sorted(set(figures) - set(measured))
    if missing:
        sys.exit('check_regressions.py: the bench has no ' + ', '.join(missing))
    print('load average after:  %.2f %.2f %.2f' % os.getloadavg())
    print(f'{"benchmark":34} {"README":>10} {"now":>10} {"ratio":>6}')
    slower = []
    for name in sorted(figures):
        ratio = measured[name] / figures[name]
        flag = ''
        if ratio > 1 + args.threshold:
            flag = '  SLOWER'
            slower.append(name)
        elif ratio < 1 - args.threshold:
            flag = '  faster (update the README)'
        print(f'{name:34} {figures[name]:8.0f}us {measured[name]:8.0f}us {ratio:6.2f}{flag}')
    if slower:
        print(f'\n{len(slower)} of {len(figures)} stages are more than {args.threshold:.0%} slower than '
              f'bench/README.md says: ' + ', '.join(slower))
        return 1
    print(f'\nno stage is more than {args.threshold:.0%} slower than bench/README.md says')
    return 0


if __name__ == '__main__':
    sys.exit(main())
