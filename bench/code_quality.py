#!/usr/bin/env python3
"""Code quality of fenyx's fragment SPIR-V: instructions in function bodies (everything between
OpFunction and OpFunctionEnd, those two excluded; no debug instructions are emitted), against
  - bench/seed_spot.hlsl, the seed's hand-written shader for the same model and one spot light,
    compiled with glslangValidator and optimized with `spirv-opt -O` (the target: fenyx <= it);
  - bench/seed_spot_slides.hlsl, the slides' shader without attenuation (a smaller model);
  - `spirv-opt -O` run once more on fenyx's own output (what is left to gain).
for every example graph with dynamic lights and every example scene with its static lights; and each
lighting model of stdlib/ with one static light against a shader of the same model written by hand
(MODELS below: bench/seed_spot.hlsl, bench/blinn_phong_spot.hlsl, bench/pbr_point.glsl), and the
dynamic light loop against a loop written by hand (bench/seed_dynamic.glsl).

  bench/code_quality.py [--fenyx build/fenyx]
"""
import argparse, glob, json, os, struct, subprocess, sys, tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def body_instructions(path):
    data = open(path, 'rb').read()
    words = struct.unpack('<%dI' % (len(data) // 4), data)
    assert words[0] == 0x07230203, path
    i, n, inside = 5, 0, False
    while i < len(words):
        count, op = words[i] >> 16, words[i] & 0xffff
        if op == 54: inside = True          # OpFunction
        elif op == 56: inside = False       # OpFunctionEnd
        elif inside and op not in (8, 317): n += 1  # OpLine, OpNoLine
        i += count
    return n


def sh(cmd):
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0: sys.exit(f'{" ".join(cmd)}:\n{r.stdout}{r.stderr}')


# Each lighting model with one static light: (label, hand-written shader, its glslangValidator
# arguments, fenyx graph, scene giving the light).
MODELS = [
    ('phong, spot', 'seed_spot.hlsl', ['-D', '-e', 'LightingPS'], 'graphs/seed_phong.json', 'graphs/seed_spot.scene.json'),
    ('blinn_phong, spot', 'blinn_phong_spot.hlsl', ['-D', '-e', 'LightingPS'], 'graphs/blinn_phong.json',
     'bench/blinn_phong_spot.scene.json'),
    ('pbr_metallic_roughness, point', 'pbr_point.glsl', [], 'graphs/pbr.json', 'bench/pbr_point.scene.json'),
    # No scene: the dynamic light loop (8 slots); the target allows 1.3x a hand-written loop.
    ('phong, dynamic loop (8)', 'seed_dynamic.glsl', [], 'graphs/seed_phong.json', None),
]
DYNAMIC_ALLOWANCE = 1.3


def hand_written(tmp, name, extra):
    raw, opt = os.path.join(tmp, name + '.spv'), os.path.join(tmp, name + '.O.spv')
    sh(['glslangValidator', '-V', '--target-env', 'vulkan1.1'] + extra + ['-S', 'frag', os.path.join(ROOT, 'bench', name),
                                                                          '-o', raw])
    sh(['spirv-opt', '-O', raw, '-o', opt])
    return body_instructions(opt)


def fenyx_fragments(fenyx, tmp, label, graph, scene):
    """Compiles graph (with scene's static lights) and returns (GLSL, HLSL) fragment instructions."""
    out = os.path.join(tmp, 'model_' + ''.join(c if c.isalnum() else '_' for c in label))
    os.makedirs(out)
    lights = ['--scene', os.path.join(ROOT, scene), '--allow-path', os.path.join(ROOT, 'graphs')] if scene else []
    sh([fenyx, 'compile', os.path.join(ROOT, graph), '-o', out] + lights)
    name = json.load(open(os.path.join(out, [f for f in os.listdir(out) if f.endswith('.layout.json')][0])))['material']
    return (body_instructions(os.path.join(out, name + '.glsl.frag.spv')),
            body_instructions(os.path.join(out, name + '.hlsl.frag.spv')))


def models_table(fenyx, tmp):
    print(f'\n{"lighting model, lights":32} {"hand":>5} {"GLSL":>5} {"HLSL":>5}  fenyx / hand (target)')
    all_met = True
    for label, hand, extra, graph, scene in MODELS:
        n = hand_written(tmp, hand, extra)
        g, h = fenyx_fragments(fenyx, tmp, label, graph, scene)
        allowance = 1.0 if scene else DYNAMIC_ALLOWANCE
        met = max(g, h) <= allowance * n
        all_met &= met
        print(f'{label:32} {n:5} {g:5} {h:5}  {max(g, h) / n:.3f} (<= {allowance}) {"yes" if met else "NO"} '
              f'(bench/{hand})')
    print(f'target: every static model <= its hand-written shader, the dynamic loop <= {DYNAMIC_ALLOWANCE}x, '
          f'on both paths: {"met" if all_met else "NOT met"}')


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--fenyx', default=os.path.join(ROOT, 'build', 'fenyx'))
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        hand = {}
        for name in ('seed_spot', 'seed_spot_slides'):
            raw, opt = os.path.join(tmp, name + '.spv'), os.path.join(tmp, name + '.O.spv')
            sh(['glslangValidator', '-V', '--target-env', 'vulkan1.1', '-D', '-e', 'LightingPS', '-S', 'frag',
                os.path.join(ROOT, 'bench', name + '.hlsl'), '-o', raw])
            sh(['spirv-opt', '-O', raw, '-o', opt])
            hand[name] = body_instructions(opt)
        print(f'hand-written seed shader, one spot light (glslangValidator + spirv-opt -O): '
              f'{hand["seed_spot"]} instructions (bench/seed_spot.hlsl); '
              f'{hand["seed_spot_slides"]} without attenuation and alpha (seed_spot_slides.hlsl)\n')
        cases = [(os.path.basename(g)[:-5], g, None)
                 for g in sorted(glob.glob(os.path.join(ROOT, 'graphs', '*.json'))) if not g.endswith('.scene.json')]
        for scene in sorted(glob.glob(os.path.join(ROOT, 'graphs', '*.scene.json'))):
            doc = json.load(open(scene))
            first = doc['objects'][0] if 'objects' in doc else doc  # a scene of several: its first object
            material = os.path.join(os.path.dirname(scene), first['material'])
            cases.append((os.path.basename(scene)[:-11] + ' (static)', material, scene))
        print(f'{"graph":28} {"lights":22} {"GLSL":>5} {"HLSL":>5} {"-O again":>9} {"/ hand":>7} {"/ slides":>8}')
        met = None
        for label, graph, scene in cases:
            out = os.path.join(tmp, label.replace(' ', '_').replace('(', '').replace(')', ''))
            os.makedirs(out)
            cmd = [args.fenyx, 'compile', graph, '-o', out] + (['--scene', scene] if scene else [])
            sh(cmd)
            layout = json.load(open(os.path.join(out, [f for f in os.listdir(out) if f.endswith('.layout.json')][0])))
            if layout.get('kind') == 'post_process':
                continue  # a compute stage, not a fragment shader: nothing to compare with the seed's
            name = layout['material']
            g = os.path.join(out, name + '.glsl.frag.spv')
            h = os.path.join(out, name + '.hlsl.frag.spv')
            again = [os.path.join(out, 'again_glsl.spv'), os.path.join(out, 'again_hlsl.spv')]
            sh(['spirv-opt', '-O', g, '-o', again[0]])
            sh(['spirv-opt', '-O', h, '-o', again[1]])
            ng, nh = body_instructions(g), body_instructions(h)
            na = f'{body_instructions(again[0])}/{body_instructions(again[1])}'
            lights = 'dynamic (8)' if not scene else ', '.join(l['type'] for l in json.load(open(scene)).get('lights', [])) or 'none'
            print(f'{label:28} {lights:22} {ng:5} {nh:5} {na:>9} {max(ng, nh) / hand["seed_spot"]:7.3f} '
                  f'{max(ng, nh) / hand["seed_spot_slides"]:8.3f}')
            if label == 'seed_spot (static)': met = max(ng, nh) <= hand['seed_spot']
        print(f'\ntarget: seed_phong with one spot light (seed_spot, static) <= the hand-written shader: '
              f'{"met" if met else "NOT met"}')
        models_table(args.fenyx, tmp)


if __name__ == '__main__':
    main()
