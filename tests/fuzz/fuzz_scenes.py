#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Mutation fuzzing of sudodem-run with the shipped scenes.

Every case takes one scene of scenes/ (recursively), mutates it with a fixed seed (deleted
keys, values of other types, huge/negative/denormal numbers, deep nesting, duplicated
array elements, component types swapped for other kinds, truncated text) and runs
`sudodem-run --check` on it, or for some cases a short run (--iterations). A case fails
when the program dies from a signal, exceeds its time limit, or exits with a status other
than 0, 2 (bad input) or 3 (a run that became non-finite); exit 1 is accepted only with a
documented run error. A failing case is printed with its mutated scene and kept in the
work directory, so that it can be run again by hand.

  fuzz_scenes.py --run build/bin/sudodem-run --scenes scenes --work /tmp/fuzz [--seed 1] [--cases 300]
"""

import argparse
import concurrent.futures
import copy
import json
import os
import random
import re
import resource
import subprocess
import sys
import time

# Exit 1 is a run failure; only those the user guide documents are accepted.
DOCUMENTED_RUN_ERRORS = [
    re.compile(r"error: .*cannot open '.*' for writing"),
]

HOSTILE_NUMBERS = [1e308, -1e308, 1e-320, -1e-320, 0, -1, 1, 2**63, -(2**63), 2**64 + 1, 0.5, 1e15, -1e15]
HOSTILE_VALUES = HOSTILE_NUMBERS + ["", "x", "1/0", "sqrt(-1)", "1e309", "nan", "-inf", "uniform(1,0)", None, True,
                                    False, [], {}, [1, 2, 3], [0, 0], ["a"], {"type": "Sphere"}, "a" * 5000]


def scene_files(root):
    out = []
    for d, _, files in os.walk(root):
        for f in files:
            if f.endswith(".json"):
                out.append(os.path.join(d, f))
    return sorted(out)


def paths(v, prefix=()):
    """Every (path, value) of the document, the root included."""
    yield prefix, v
    if isinstance(v, dict):
        for k, x in v.items():
            yield from paths(x, prefix + (k,))
    elif isinstance(v, list):
        for i, x in enumerate(v):
            yield from paths(x, prefix + (i,))


def get(doc, path):
    for p in path:
        doc = doc[p]
    return doc


DEEP = "__deep_nesting_%d__"


def deep_text(levels):
    """Nesting too deep for Python's own json module: spliced into the text after dumping."""
    opening, closing = ('{"a": ', "}") if levels % 2 else ("[", "]")
    return opening * levels + "1" + closing * levels


def splice_deep(text):
    for levels in (50, 199, 201, 1001):
        text = text.replace(json.dumps(DEEP % levels), deep_text(levels))
    return text


def type_names(docs):
    names = set()
    for d in docs:
        for _, v in paths(d):
            if isinstance(v, dict):
                for k in ("type", "generate"):
                    if isinstance(v.get(k), str):
                        names.add(v[k])
    return sorted(names)


def mutate(rng, doc, types):
    """Mutates doc in place; returns a description of what was done."""
    all_paths = [p for p, _ in paths(doc)]
    path = rng.choice(all_paths)
    target = get(doc, path)
    parent = get(doc, path[:-1]) if path else None
    op = rng.choice(["delete", "replace", "replace", "number", "duplicate", "swap-type", "deep", "wrap"])
    where = "/" + "/".join(str(p) for p in path)
    if op == "delete" and path:
        del parent[path[-1]]
        return "delete " + where
    if op == "duplicate":
        lists = [p for p in all_paths if isinstance(get(doc, p), list) and get(doc, p)]
        if lists:
            p = rng.choice(lists)
            lst = get(doc, p)
            i = rng.randrange(len(lst))
            lst.insert(i, copy.deepcopy(lst[i]))
            return "duplicate element %d of /%s" % (i, "/".join(str(x) for x in p))
    if op == "swap-type":
        comps = [p for p in all_paths if isinstance(get(doc, p), dict) and "type" in get(doc, p)]
        if comps:
            p = rng.choice(comps)
            t = rng.choice(types)
            get(doc, p)["type"] = t
            return "type of /%s := %s" % ("/".join(str(x) for x in p), t)
    if op == "number":
        nums = [p for p in all_paths if isinstance(get(doc, p), (int, float)) and not isinstance(get(doc, p), bool)]
        if nums:
            p = rng.choice(nums)
            v = rng.choice(HOSTILE_NUMBERS)
            get(doc, p[:-1])[p[-1]] = v
            return "number /%s := %r" % ("/".join(str(x) for x in p), v)
    if op == "deep" and path:
        levels = rng.choice([50, 199, 201, 1001])
        parent[path[-1]] = DEEP % levels
        return "%s := nested %d levels" % (where, levels)
    if op == "wrap" and path:
        parent[path[-1]] = [target] if rng.random() < 0.5 else {"type": target}
        return "wrap " + where
    if not path:
        return "none"
    v = copy.deepcopy(rng.choice(HOSTILE_VALUES))
    parent[path[-1]] = v
    return "%s := %s" % (where, json.dumps(v)[:60])


def shrink(doc):
    """Caps the generators of a scene at a few hundred bodies: the fuzzing is about the
    structure of the input, and a shipped 27 000-body scene would take most of the time
    budget in building its bodies (huge counts still come from the mutations)."""
    for b in doc.get("bodies", []) if isinstance(doc.get("bodies"), list) else []:
        if not isinstance(b, dict) or "generate" not in b:
            continue
        if isinstance(b.get("count"), int) and b["count"] > 200:
            b["count"] = 200
        if isinstance(b.get("counts"), list):
            b["counts"] = [min(c, 6) if isinstance(c, int) else c for c in b["counts"]]
    return doc


def limit_memory():
    # A scene that slips past the estimate must fail here (bad_alloc), not take the machine.
    resource.setrlimit(resource.RLIMIT_AS, (6 << 30, 6 << 30))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--run", required=True)
    ap.add_argument("--scenes", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--cases", type=int, default=300)
    ap.add_argument("--runs-every", type=int, default=6, help="every Nth case is a short run instead of --check")
    ap.add_argument("--timeout", type=float, default=20)
    ap.add_argument("--jobs", type=int, default=2, help="cases run at once (the outcome does not depend on it)")
    a = ap.parse_args()

    os.makedirs(a.work, exist_ok=True)
    files = scene_files(a.scenes)
    if not files:
        sys.exit("no scenes under " + a.scenes)
    texts = {f: open(f).read() for f in files}
    docs = {f: shrink(json.loads(t)) for f, t in texts.items()}
    types = type_names(docs.values()) + ["Clump", "VTKRecorder", "NoSuchType"]
    rng = random.Random(a.seed)
    cases = []
    for n in range(a.cases):
        src = rng.choice(files)
        case = os.path.join(a.work, "case-%03d.json" % n)
        if rng.random() < 0.12:
            text = texts[src]
            cut = rng.randrange(len(text))
            text = text[:cut]
            what = "truncated at byte %d" % cut
        else:
            doc = copy.deepcopy(docs[src])
            whats = [mutate(rng, doc, types) for _ in range(rng.choice([1, 1, 2, 3]))]
            what = "; ".join(whats)
            text = splice_deep(json.dumps(doc, indent=1))
            if rng.random() < 0.05:
                text = text.replace("1e-05", "1e309", 1)
                what += "; 1e-05 -> 1e309 in the text"
        with open(case, "w") as f:
            f.write(text)
        run = n % a.runs_every == a.runs_every - 1
        out = os.path.join(a.work, "out-%03d" % n)
        cmd = [a.run, case, "--max-memory", "2G", "-q"]
        cmd += ["--iterations", "5", "--out", out] if run else ["--check"]
        cases.append((n, src, case, what, text, cmd))

    def execute(c):
        n, src, case, what, text, cmd = c
        start = time.time()
        try:
            p = subprocess.run(cmd, capture_output=True, text=True, timeout=a.timeout, preexec_fn=limit_memory,
                               cwd=a.work)
            return p.returncode, p.stderr, time.time() - start
        except subprocess.TimeoutExpired as e:
            err = e.stderr.decode(errors="replace") if isinstance(e.stderr, bytes) else (e.stderr or "")
            return "timeout", err, time.time() - start

    t0 = time.time()
    with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as pool:
        results = list(pool.map(execute, cases))
    failures = 0
    counts = {}
    for (n, src, case, what, text, cmd), (rc, err, took) in zip(cases, results):
        counts[rc] = counts.get(rc, 0) + 1
        bad = None
        if rc == "timeout":
            bad = "no exit within %g s" % a.timeout
        elif rc < 0:
            bad = "killed by signal %d" % -rc
        elif rc == 1:
            if not any(r.search(err) for r in DOCUMENTED_RUN_ERRORS):
                bad = "exit 1 without a documented run error"
        elif rc not in (0, 2, 3):
            bad = "exit status %d" % rc
        if bad is None and rc == 2 and "error: " not in err:
            bad = "exit 2 without an error message"
        if bad is None and "json.exception" in err:
            bad = "nlohmann's exception text reached the user"
        if bad is not None:
            failures += 1
            print("FAIL case %d: %s" % (n, bad))
            print("  scene: %s, mutation: %s" % (os.path.relpath(src, a.scenes), what))
            print("  command: %s" % " ".join(cmd))
            print("  kept as: %s" % case)
            print("  stderr: %s" % err[-2000:].replace("\n", "\n          "))
            print("  mutated scene:\n%s" % (text if len(text) < 6000 else text[:6000] + "\n... (see the file)"))
    slowest = sorted(zip(results, cases), key=lambda x: -x[0][2])[:3]
    print("slowest: " + ", ".join("case %d %.1f s (%s)" % (c[0], r[2], os.path.relpath(c[1], a.scenes))
                                  for r, c in slowest))
    n = len(cases) - 1
    print("%d cases in %.1f s (seed %d): exit statuses %s; %d failure(s)" %
          (n + 1, time.time() - t0, a.seed, dict(sorted(counts.items(), key=str)), failures))
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
