#!/usr/bin/env python3
"""Resource-exhaustion fuzzing of the fenyx CLI (issue 12).

Runs `fenyx check G`, `fenyx compile G -o DIR` and `fenyx render S --via cpu -o DIR/x.png` on the
seed corpora (fuzz/corpus/graph, fuzz/corpus/scene) and on seeded mutations of them (byte flips,
numbers blown up, nodes duplicated into huge graphs and chains, truncation, deep nesting, huge
images and light counts), each in a child process under an address-space cap (RLIMIT_AS, what
`ulimit -v` sets) taken from a small list and a wall-clock timeout.

A finding is:
  - an exit status other than 0, 1 or 3 (a signal, an abort, exit 134, a usage error), or a run
    that goes past the timeout;
  - `compile` exiting 1 or 3 with files left in its output folder (a graph's files are all
    written or none), or exiting 0 with an incomplete file set, or any `.fenyx-*` temporary left;
  - `render` exiting 1 or 3 with a PNG (or anything else) left behind;
  - a stderr that is not UTF-8 or holds a control byte other than the newline.

Each finding is copied to --out (the input, the files a scene names, and FINDING.txt with the
command, the cap, the exit status and the tail of stderr). Exit status: 0 no findings, 1 findings,
2 usage, 77 skipped (--skip-if-asan with an ASan-built fenyx: RLIMIT_AS does not work under ASan).

  python3 fuzz/exhaustion.py --fenyx build/fenyx --seconds 600 --seed 1 --out /tmp/exhaustion
"""

import argparse
import json
import os
import random
import re
import resource
import shutil
import signal
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
GRAPH_CORPUS = os.path.join(ROOT, "fuzz", "corpus", "graph")
SCENE_CORPUS = os.path.join(ROOT, "fuzz", "corpus", "scene")
TEXTURES = os.path.join(ROOT, "graphs", "textures")

CAPS_MB = [100, 150, 300, 600]
JOBS = [None, None, "1", "2", "8", "64"]  # compile -j: None is the default (one per CPU)
OK_EXITS = (0, 1, 3)

BLOWUP_NUMBERS = ["1e30", "-1e30", "65536", "3.4028235e38", "3.4028236e38", "1e39", "1e308",
                  "4294967297", "2147483648", "16384", "16385", "1e9", "1e10", "64", "65", "0",
                  "-1", "1e-45", "-0", "1e-30", "100000", "200001"]
NUMBER_RE = re.compile(rb"-?\d+(?:\.\d+)?(?:[eE][+-]?\d+)?")
UNARY_OPS = ["negate", "sin", "abs", "fract", "saturate"]

# Source files of one compiled stage and the SPIR-V they give: glsl NAME.S.glsl -> NAME.glsl.S.spv,
# hlsl NAME.X.hlsl -> NAME.hlsl.S.spv.
HLSL_STAGES = {"vs": "vert", "ps": "frag", "hs": "tesc", "ds": "tese", "gs": "geom", "cs": "comp"}


# --------------------------------------------------------------------------------------------
# Mutations. Each takes (rng, bytes, kind) and returns bytes; `kind` is "graph" or "scene".

def mut_byte_flips(rng, data, kind):
    b = bytearray(data)
    if not b:
        return bytes(b)
    for _ in range(rng.randint(1, 8)):
        i = rng.randrange(len(b))
        b[i] = rng.choice([rng.randrange(256), 0, 0x1b, 0x0a, 0xff, 0x7f, 0x9b, ord("["), ord("{")])
    return bytes(b)


def mut_numbers(rng, data, kind):
    spans = list(NUMBER_RE.finditer(data))
    if not spans:
        return data
    chosen = spans if rng.random() < 0.15 else rng.sample(spans, min(len(spans), rng.randint(1, 3)))
    chosen = sorted(chosen, key=lambda m: m.start(), reverse=True)
    out = data
    for m in chosen:
        out = out[:m.start()] + rng.choice(BLOWUP_NUMBERS).encode() + out[m.end():]
    return out


def mut_truncate(rng, data, kind):
    if len(data) < 2:
        return data
    return data[:rng.randrange(1, len(data))]


def mut_deep_nesting(rng, data, kind):
    depth = rng.choice([63, 64, 65, 1000, 100000, 1000000])
    spans = list(NUMBER_RE.finditer(data))
    if rng.random() < 0.5 and spans:
        m = rng.choice(spans)
        if rng.random() < 0.5:
            inner = b"[" * depth + m.group(0) + b"]" * depth
        else:
            inner = b'{"a":' * depth + m.group(0) + b"}" * depth
        if rng.random() < 0.2:  # unbalanced
            inner = inner[:len(inner) - depth // 2]
        return data[:m.start()] + inner + data[m.end():]
    # The whole document as the last member of nested arrays.
    return b"[" * depth + data + b"]" * depth


def _load(data):
    try:
        doc = json.loads(data.decode("utf-8"))
        return doc if isinstance(doc, dict) else None
    except (ValueError, UnicodeDecodeError, RecursionError):
        return None


def _dump(rng, doc):
    return json.dumps(doc, separators=(",", ":") if rng.random() < 0.7 else None).encode()


def mut_duplicate_nodes(rng, data, kind):
    """Copies of every node (inputs renamed within each copy): huge node counts."""
    doc = _load(data)
    if doc is None or not isinstance(doc.get("nodes"), dict) or not doc["nodes"]:
        return mut_numbers(rng, data, kind)
    nodes = doc["nodes"]
    target = rng.choice([1000, 10000, 50000, 199999, 200001, 400000])
    copies = max(1, target // len(nodes))
    new = dict(nodes)
    for c in range(copies):
        for nid, node in nodes.items():
            node2 = json.loads(json.dumps(node))
            if isinstance(node2, dict) and isinstance(node2.get("inputs"), dict):
                node2["inputs"] = {k: (v + "_d%d" % c if isinstance(v, str) and v in nodes else v)
                                   for k, v in node2["inputs"].items()}
            new[nid + "_d%d" % c] = node2
    doc["nodes"] = new
    return _dump(rng, doc)


def mut_chain(rng, data, kind):
    """A long chain of unary ops spliced into one input: deep graphs that reach the output."""
    doc = _load(data)
    if doc is None or not isinstance(doc.get("nodes"), dict):
        return mut_numbers(rng, data, kind)
    nodes = doc["nodes"]
    users = [(nid, port) for nid, n in nodes.items() if isinstance(n, dict)
             and isinstance(n.get("inputs"), dict)
             for port, v in n["inputs"].items() if isinstance(v, str) and v in nodes]
    if not users:
        return mut_duplicate_nodes(rng, data, kind)
    nid, port = rng.choice(users)
    prev = nodes[nid]["inputs"][port]
    length = rng.choice([1000, 20000, 100000, 199990])
    ops = [rng.choice(UNARY_OPS)] if rng.random() < 0.5 else UNARY_OPS
    for i in range(length):
        cid = "zc%d" % i
        nodes[cid] = {"op": ops[i % len(ops)], "inputs": {"a": prev}}
        prev = cid
    nodes[nid]["inputs"][port] = prev
    return _dump(rng, doc)


def mut_scene_sizes(rng, data, kind):
    """Image size, tessellation factor, light count: the scene's budgets."""
    doc = _load(data)
    if doc is None:
        return mut_numbers(rng, data, kind)
    what = rng.randrange(3)
    if what == 0:
        for key in ("width", "height"):
            if rng.random() < 0.8:
                doc[key] = rng.choice([16384, 16385, 8192, 4096, 2048, 1, 0, 1000000000, 1e30])
    elif what == 1:
        doc["tessellation"] = {"factor": rng.choice([1, 32, 63, 64, 65, 1e30])}
        if rng.random() < 0.5:
            doc["width"] = doc["height"] = rng.choice([8, 32, 64])
    else:
        lights = doc.get("lights") if isinstance(doc.get("lights"), list) else []
        if lights:
            n = rng.choice([64, 65, 1000, 100000])
            doc["lights"] = [lights[i % len(lights)] for i in range(n)]
        doc["width"] = doc["height"] = rng.choice([8, 16, 64])
    return _dump(rng, doc)


GRAPH_MUTATORS = [mut_byte_flips, mut_numbers, mut_truncate, mut_deep_nesting, mut_duplicate_nodes,
                  mut_chain]
SCENE_MUTATORS = [mut_byte_flips, mut_numbers, mut_truncate, mut_deep_nesting, mut_scene_sizes,
                  mut_scene_sizes]


def mutate(rng, data, kind):
    names = []
    for _ in range(rng.choice([1, 1, 1, 2])):
        m = rng.choice(GRAPH_MUTATORS if kind == "graph" else SCENE_MUTATORS)
        data = m(rng, data, kind)
        names.append(m.__name__[4:])
    return data, "+".join(names)


# --------------------------------------------------------------------------------------------
# Inputs: round 0 gives each seed and one mutant of it, later rounds only mutants.

class Input:
    def __init__(self, kind, name, data, seed_name, material=None):
        self.kind, self.name, self.data, self.seed_name = kind, name, data, seed_name
        self.material = material  # (file name, bytes) of a mutated material a scene names


def read_seeds(folder):
    out = []
    for f in sorted(os.listdir(folder)):
        if f.endswith(".json"):
            with open(os.path.join(folder, f), "rb") as fh:
                out.append((f, fh.read()))
    return out


def inputs(rng, graphs, scenes):
    seeds = [("graph", n, d) for n, d in graphs] + [("scene", n, d) for n, d in scenes]
    graph_by_name = dict(graphs)
    order = seeds[:]
    rng.shuffle(order)
    counter = 0

    def mutant(kind, name, data):
        nonlocal counter
        counter += 1
        mdata, how = mutate(rng, data, kind)
        inp = Input(kind, "m%05d-%s-%s" % (counter, how, name), mdata, name)
        if kind == "scene" and rng.random() < 0.3:
            doc = _load(data)
            mat = doc.get("material") if doc else None
            if isinstance(mat, str) and mat in graph_by_name:
                matdata, mhow = mutate(rng, graph_by_name[mat], "graph")
                inp.material = ("mutated_material.json", matdata)
                inp.data = mdata.replace(json.dumps(mat).encode(), b'"mutated_material.json"')
                inp.name += "-material_" + mhow
        return inp

    for kind, name, data in order:
        yield Input(kind, name, data, name)
        yield mutant(kind, name, data)
    while True:
        kind, name, data = rng.choice(seeds)
        yield mutant(kind, name, data)


# --------------------------------------------------------------------------------------------
# Runs and checks.

def printable_problem(stderr):
    try:
        text = stderr.decode("utf-8")
    except UnicodeDecodeError as e:
        return "stderr is not UTF-8 (%s)" % e
    for line in text.split("\n"):
        for ch in line:
            o = ord(ch)
            if o < 0x20 or o == 0x7f or 0x80 <= o <= 0x9f:
                return "stderr holds a raw control character U+%04X in: %r" % (o, line[:200])
    return None


def compile_set_problem(files, rc):
    tmp = [f for f in files if ".fenyx-" in f]
    if tmp:
        return "temporaries left in the output folder: %s" % ", ".join(sorted(tmp)[:5])
    if rc != 0:
        return ("exit %d but the output folder holds %d files: %s"
                % (rc, len(files), ", ".join(sorted(files)[:5]))) if files else None
    layouts = [f for f in files if f.endswith(".layout.json")]
    if len(layouts) != 1:
        return "exit 0 with %d layout files (%s)" % (len(layouts), ", ".join(sorted(files)[:9]))
    name = layouts[0][:-len(".layout.json")]
    rest = set(files) - {layouts[0]}
    glsl_src, glsl_spv, hlsl_src, hlsl_spv = set(), set(), set(), set()
    for f in rest:
        if not f.startswith(name + "."):
            return "exit 0 with a file of another name: %s (material %s)" % (f, name)
        parts = f[len(name) + 1:].split(".")
        if len(parts) == 2 and parts[1] == "glsl":
            glsl_src.add(parts[0])
        elif len(parts) == 2 and parts[1] == "hlsl" and parts[0] in HLSL_STAGES:
            hlsl_src.add(HLSL_STAGES[parts[0]])
        elif len(parts) == 3 and parts[0] == "glsl" and parts[2] == "spv":
            glsl_spv.add(parts[1])
        elif len(parts) == 3 and parts[0] == "hlsl" and parts[2] == "spv":
            hlsl_spv.add(parts[1])
        else:
            return "exit 0 with an unexpected file %s" % f
    if not glsl_src or not (glsl_src == glsl_spv == hlsl_src == hlsl_spv):
        return ("exit 0 with an incomplete file set: glsl %s / spv %s, hlsl %s / spv %s"
                % (sorted(glsl_src), sorted(glsl_spv), sorted(hlsl_src), sorted(hlsl_spv)))
    return None


def list_all(folder):
    out = []
    for base, _dirs, files in os.walk(folder):
        for f in files:
            out.append(os.path.relpath(os.path.join(base, f), folder))
    return out


def run_child(cmd, cap_mb, timeout, cwd):
    def limit():
        os.setsid()
        cap = cap_mb * 1024 * 1024
        resource.setrlimit(resource.RLIMIT_AS, (cap, cap))
        resource.setrlimit(resource.RLIMIT_CORE, (0, 0))

    start = time.monotonic()
    for attempt in range(5):
        try:
            p = subprocess.Popen(cmd, cwd=cwd, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
                                 stderr=subprocess.PIPE, preexec_fn=limit)
            break
        except OSError:  # fenyx being relinked by a build: wait for it
            if attempt == 4:
                raise
            time.sleep(2)
    # The last seconds of a run that times out are watched: no CPU time in them is a deadlock.
    watch = min(5.0, timeout / 4)
    try:
        _, err = p.communicate(timeout=timeout - watch)
        return p.returncode, err, time.monotonic() - start, False
    except subprocess.TimeoutExpired:
        pass
    cpu0 = cpu_ticks(p.pid)
    try:
        _, err = p.communicate(timeout=watch)
        return p.returncode, err, time.monotonic() - start, False
    except subprocess.TimeoutExpired:
        cpu1 = cpu_ticks(p.pid)
        try:
            os.killpg(p.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        _, err = p.communicate()
        idle = cpu0 is not None and cpu0 == cpu1
        return None, err, time.monotonic() - start, ("idle %.0f s" % watch) if idle else "busy"


def cpu_ticks(pid):
    """User + system CPU ticks of a process and its threads (its children not included)."""
    try:
        with open("/proc/%d/stat" % pid) as fh:
            fields = fh.read().rsplit(")", 1)[1].split()
        return int(fields[11]) + int(fields[12])
    except (OSError, IndexError, ValueError):
        return None


def describe_rc(rc):
    if rc is None:
        return "timeout"
    if rc < 0:
        try:
            return "signal %d (%s)" % (-rc, signal.Signals(-rc).name)
        except ValueError:
            return "signal %d" % -rc
    return "exit %d" % rc


def is_asan(fenyx):
    try:
        out = subprocess.run(["nm", "-D", fenyx], capture_output=True, timeout=60).stdout
        if b"__asan_init" in out:
            return True
    except (OSError, subprocess.SubprocessError):
        pass
    try:
        with open(fenyx, "rb") as fh:
            tail = b""
            while True:
                chunk = fh.read(1 << 20)
                if not chunk:
                    return False
                if b"__asan_init" in tail + chunk:
                    return True
                tail = chunk[-16:]
    except OSError:
        return False


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--fenyx", default=os.path.join(ROOT, "build", "fenyx"))
    ap.add_argument("--seconds", type=float, default=60, help="time budget (default 60)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--max-inputs", type=int, default=0, help="stop after N inputs (0: no limit)")
    ap.add_argument("--out", default=None, help="copy findings here (default: a temp folder)")
    ap.add_argument("--timeout", type=float, default=20, help="seconds per run (default 20)")
    ap.add_argument("--caps", default=",".join(map(str, CAPS_MB)),
                    help="address-space caps in MB, comma-separated (default 100,150,300,600)")
    ap.add_argument("--skip-if-asan", nargs="?", const="auto", default=None, metavar="BOOL",
                    help="exit 77 when fenyx is built with ASan (BOOL 1/ON: it is; otherwise look "
                         "for __asan_init in the binary; FENYX_SANITIZE=1 in the environment too)")
    ap.add_argument("-v", "--verbose", action="store_true")
    args = ap.parse_args()

    fenyx = os.path.abspath(args.fenyx)
    if not os.access(fenyx, os.X_OK):
        print("exhaustion: %s is not an executable" % fenyx, file=sys.stderr)
        return 2
    if args.skip_if_asan is not None:
        flag = args.skip_if_asan.strip().upper()
        env = os.environ.get("FENYX_SANITIZE", "").strip().upper()
        if flag in ("1", "ON", "TRUE", "YES") or env in ("1", "ON", "TRUE", "YES") or is_asan(fenyx):
            print("exhaustion: skipped: %s is built with AddressSanitizer (RLIMIT_AS does not "
                  "apply under ASan)" % fenyx)
            return 77
    caps = [int(c) for c in args.caps.split(",") if c.strip()]

    rng = random.Random(args.seed)
    graphs, scenes = read_seeds(GRAPH_CORPUS), read_seeds(SCENE_CORPUS)
    out_dir = args.out or tempfile.mkdtemp(prefix="fenyx-exhaustion-findings-")
    work = tempfile.mkdtemp(prefix="fenyx-exhaustion-")
    # One workspace with every seed graph and the textures, so that a scene finds the material,
    # post graph and textures it names inside its own folder (the default path policy).
    base = os.path.join(work, "base")
    os.makedirs(base)
    for n, d in graphs:
        with open(os.path.join(base, n), "wb") as fh:
            fh.write(d)
    if os.path.isdir(TEXTURES):
        shutil.copytree(TEXTURES, os.path.join(base, "textures"))

    start = time.monotonic()
    # Leave a second for starting, cleaning up and the summary: the whole run stays within --seconds.
    deadline = start + max(1.0, args.seconds - 1.5)
    runs = findings = cut = n_inputs = 0
    exits = {}
    try:
        for inp in inputs(rng, graphs, scenes):
            if args.max_inputs and n_inputs >= args.max_inputs:
                break
            if time.monotonic() >= deadline:
                break
            n_inputs += 1
            folder = os.path.join(work, "in")
            shutil.rmtree(folder, ignore_errors=True)
            shutil.copytree(base, folder, symlinks=True)
            fname = "input.json" if inp.kind == "graph" else "input.scene.json"
            path = os.path.join(folder, fname)
            with open(path, "wb") as fh:
                fh.write(inp.data)
            if inp.material:
                with open(os.path.join(folder, inp.material[0]), "wb") as fh:
                    fh.write(inp.material[1])
            jobs = rng.choice(JOBS)
            if inp.kind == "graph":
                cmds = [("check", [fenyx, "check", path]),
                        ("compile", [fenyx, "compile", path, "-o", "OUT"]
                         + (["-j", jobs] if jobs else []))]
            else:
                cmds = [("render", [fenyx, "render", path, "--via", "cpu", "-o", "OUT/x.png"])]
            for what, cmd in cmds:
                left = deadline - time.monotonic()
                if left <= 0.5:
                    break
                cap = rng.choice(caps)
                outd = os.path.join(work, "out")
                shutil.rmtree(outd, ignore_errors=True)
                if what == "render":
                    os.makedirs(outd)
                cmd = [c.replace("OUT", outd) if c.startswith("OUT") else c for c in cmd]
                timeout = min(args.timeout, left)
                rc, err, secs, timed_out = run_child(cmd, cap, timeout, folder)
                if timed_out and timeout < args.timeout:
                    cut += 1  # stopped by the time budget, not a hang
                    break
                runs += 1
                key = describe_rc(rc)
                exits[key] = exits.get(key, 0) + 1
                problems = []
                if timed_out:
                    problems.append("no exit after %.0f s (the timeout); %s"
                                    % (args.timeout, "no CPU time used in its last " + timed_out[5:]
                                       + ": a deadlock?" if timed_out.startswith("idle")
                                       else "still using CPU"))
                elif rc not in OK_EXITS:
                    problems.append("%s, not 0, 1 or 3" % describe_rc(rc))
                p = printable_problem(err)
                if p:
                    problems.append(p)
                if not timed_out and what == "compile":
                    files = list_all(outd) if os.path.isdir(outd) else []
                    p = compile_set_problem(files, rc)
                    if p:
                        problems.append(p)
                if not timed_out and what == "render":
                    files = list_all(outd)
                    if rc != 0 and files:
                        problems.append("exit %d but left %s" % (rc, ", ".join(files[:5])))
                    if rc == 0 and files != ["x.png"]:
                        problems.append("exit 0 with files %s" % files)
                if args.verbose:
                    print("%-8s %4d MB %-10s %5.1fs %s" % (what, cap, key, secs, inp.name),
                          flush=True)
                if problems:
                    findings += 1
                    save_finding(out_dir, findings, inp, what, cmd, cap, rc, err, secs, problems,
                                 folder, work)
                    print("FINDING %d: %s %s under %d MB: %s" % (findings, what, inp.name, cap,
                                                                  "; ".join(problems)), flush=True)
    finally:
        shutil.rmtree(work, ignore_errors=True)

    elapsed = time.monotonic() - start
    print("exhaustion: %d inputs, exits %s, %.0f s, caps %s MB, timeout %.0f s, seed %d%s"
          % (n_inputs, ", ".join("%s: %d" % kv for kv in sorted(exits.items())), elapsed,
             "/".join(map(str, caps)), args.timeout, args.seed,
             ", %d run(s) cut by the time budget" % cut if cut else ""))
    if findings:
        print("exhaustion: findings in %s" % out_dir)
    elif not args.out:
        shutil.rmtree(out_dir, ignore_errors=True)
    print("exhaustion: %d runs, %d findings" % (runs, findings))
    print("%d passed, %d failed" % (runs - findings, findings))
    return 1 if findings else 0


def save_finding(out_dir, n, inp, what, cmd, cap, rc, err, secs, problems, folder, work):
    os.makedirs(out_dir, exist_ok=True)
    stem = "finding-%03d" % n
    ext = ".scene.json" if inp.kind == "scene" else ".json"
    with open(os.path.join(out_dir, stem + ext), "wb") as fh:
        fh.write(inp.data)
    if inp.material:
        with open(os.path.join(out_dir, stem + "-" + inp.material[0]), "wb") as fh:
            fh.write(inp.material[1])
    shown = " ".join(c.replace(work, "$WORK") for c in cmd)
    tail = err.decode("utf-8", "backslashreplace").splitlines()[-20:]
    with open(os.path.join(out_dir, stem + ".txt"), "w") as fh:
        fh.write("input: %s (a %s; from seed %s)\n" % (inp.name, inp.kind, inp.seed_name))
        fh.write("command: %s\n" % shown)
        fh.write("  ($WORK/in holds the seed graphs, textures/ and the input as %s%s)\n"
                 % (os.path.basename(cmd[2]),
                    ", the material as " + inp.material[0] if inp.material else ""))
        fh.write("cap: RLIMIT_AS %d MB (ulimit -v %d)\n" % (cap, cap * 1024))
        fh.write("status: %s after %.1f s\n" % (describe_rc(rc), secs))
        fh.write("problems:\n" + "".join("  - %s\n" % p for p in problems))
        fh.write("stderr (last %d lines):\n" % len(tail) + "".join("  %s\n" % l for l in tail))


if __name__ == "__main__":
    sys.exit(main())
