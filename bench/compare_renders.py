#!/usr/bin/env python3
"""Renders every graphs/*.scene.json through --via glsl, hlsl and cpu and compares the pictures
pixel by pixel: a pair agrees when no channel differs by more than --limit (default 5/255), or
when the pixels that do are at most --fraction (default 0.1%) of the image (the rule of
shared/design/style.md: a step() or floor() edge may fall on the other side of a pixel centre on
the CPU). With --baseline OTHER_FENYX each picture is also compared with the same path rendered by
OTHER_FENYX: a printer or pass change should move no pixel there. A check, not a benchmark.

  bench/compare_renders.py [--fenyx build/fenyx] [--baseline old/fenyx] [--lights static|dynamic]
"""
import argparse, glob, os, struct, subprocess, sys, tempfile, zlib

def read_png(path):
    data = open(path, 'rb').read()
    assert data[:8] == b'\x89PNG\r\n\x1a\n', path
    pos, idat, width = 8, b'', None
    while pos < len(data):
        length, kind = struct.unpack('>I4s', data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b'IHDR':
            width, height, depth, color = struct.unpack('>IIBB', body[:10])
            assert depth == 8 and color == 6, 'RGBA8 expected'
        elif kind == b'IDAT':
            idat += body
        pos += 12 + length
    raw, stride = zlib.decompress(idat), width * 4
    rows, prev = [], bytearray(stride)
    for y in range(height):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - 4] if i >= 4 else 0
            b = prev[i]
            c = prev[i - 4] if i >= 4 else 0
            if f == 1: line[i] = (line[i] + a) & 255
            elif f == 2: line[i] = (line[i] + b) & 255
            elif f == 3: line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        prev = line
    return width, height, b''.join(rows)

def main():
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    ap = argparse.ArgumentParser()
    ap.add_argument('--fenyx', default=os.path.join(root, 'build', 'fenyx'))
    ap.add_argument('--limit', type=int, default=5)
    ap.add_argument('--fraction', type=float, default=0.001)
    ap.add_argument('--lights', default='static')
    ap.add_argument('--baseline', help='another fenyx binary to compare each path with')
    args = ap.parse_args()
    worst_all, failed = 0, False
    with tempfile.TemporaryDirectory() as tmp:
        for scene in sorted(glob.glob(os.path.join(root, 'graphs', '*.scene.json'))):
            name = os.path.basename(scene)[:-len('.scene.json')]
            images = {}
            for binary, tag in ((args.fenyx, ''), (args.baseline, 'baseline ')):
                if not binary: continue
                for via in ('glsl', 'hlsl', 'cpu'):
                    out = os.path.join(tmp, f'{name}.{tag.strip()}{via}.png')
                    r = subprocess.run([binary, 'render', scene, '--via', via, '--lights', args.lights, '-o', out],
                                       capture_output=True, text=True)
                    if r.returncode != 0:
                        print(f'{name} {tag}--via {via}: exit {r.returncode}: {r.stderr.strip()}')
                        failed = True
                        continue
                    images[tag + via] = read_png(out)
            pairs = [('glsl', 'hlsl'), ('glsl', 'cpu'), ('hlsl', 'cpu')]
            if args.baseline: pairs += [(v, 'baseline ' + v) for v in ('glsl', 'hlsl', 'cpu')]
            for a, b in pairs:
                if a not in images or b not in images: continue
                (wa, ha, pa), (wb, hb, pb) = images[a], images[b]
                if (wa, ha) != (wb, hb):
                    print(f'{name}: {a} {wa}x{ha} vs {b} {wb}x{hb}')
                    failed = True
                    continue
                worst = max(abs(x - y) for x, y in zip(pa, pb))
                bad = sum(1 for i in range(0, len(pa), 4) if max(abs(pa[i + c] - pb[i + c]) for c in range(4)) > args.limit)
                share = bad / (wa * ha)
                worst_all = max(worst_all, worst)
                ok = worst <= args.limit or share <= args.fraction
                status = 'ok' if worst <= args.limit else f'ok ({share:.4%} of pixels over)' if ok else 'DIFFERS'
                failed |= not ok
                print(f'{name:18} {a:>5} vs {b:<13}: max diff {worst:3}/255, {bad:4} pixels over {args.limit}  {status}')
    print(f'worst difference {worst_all}/255 (limit {args.limit}/255 or {args.fraction:.1%} of pixels): '
          f'{"FAIL" if failed else "all pictures agree"}')
    return 1 if failed else 0

if __name__ == '__main__':
    sys.exit(main())
