#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Every scene must pass both validators, and every refused scene must be refused by both.

The loader (sudodem-run --check) and the JSON Schema that sudodem-run --schema exports are
derived from the same declarations (kernel/src/SceneSchema.cpp and the plugins' schemas);
this holds them to agreeing on real scenes.

  check_scenes.py --run SUDODEM_RUN --work DIR --good DIR... --bad DIR...

--good: every *.json below it (or the file itself) (recursively) must be accepted by both. A scene that starts
from a checkpoint is accepted by the loader when its only problems are that the checkpoint
does not exist yet (it is written by running another scene): the rest of it validated.
--bad: every *.json below it must be refused by both, the loader with exit status 2 and a
message at the JSON pointer that <name>.pointer next to it names.
"""
import argparse
import json
import pathlib
import subprocess
import sys

import jsonschema


def scenes(dirs):
    for d in map(pathlib.Path, dirs):
        yield from [d] if d.is_file() else sorted(d.rglob("*.json"))


def check(run, scene, work):
    p = subprocess.run([run, str(scene), "--check"], cwd=work, capture_output=True, text=True, timeout=300)
    return p.returncode, p.stderr


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--run", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--good", nargs="*", default=[])
    ap.add_argument("--bad", nargs="*", default=[])
    a = ap.parse_args()
    work = pathlib.Path(a.work)
    work.mkdir(parents=True, exist_ok=True)

    out = subprocess.run([a.run, "--schema"], capture_output=True, text=True, check=True).stdout
    schema = json.loads(out)
    jsonschema.Draft202012Validator.check_schema(schema)
    validator = jsonschema.Draft202012Validator(schema)

    failures = []
    n_good = n_bad = 0
    for scene in scenes(a.good):
        n_good += 1
        doc = json.loads(scene.read_text())
        errors = sorted(validator.iter_errors(doc), key=lambda e: list(e.absolute_path))
        for e in errors[:5]:
            failures.append(f"{scene}: JSON Schema refuses it at /{'/'.join(map(str, e.absolute_path))}: {e.message[:300]}")
        rc, err = check(a.run, scene, work)
        if rc != 0:
            problems = [l for l in err.splitlines() if l.startswith("error:")]
            waiting = "start" in doc and problems and all(
                ":/start/checkpoint:" in l and "no such checkpoint file" in l for l in problems)
            if not waiting:
                failures.append(f"{scene}: sudodem-run --check exits with {rc}:\n{err}")
    for scene in scenes(a.bad):
        n_bad += 1
        doc = json.loads(scene.read_text())
        if validator.is_valid(doc):
            failures.append(f"{scene}: the JSON Schema accepts a scene it must refuse")
        rc, err = check(a.run, scene, work)
        pointer_file = scene.with_suffix(".pointer")
        pointer = pointer_file.read_text().strip() if pointer_file.exists() else None
        if rc != 2:
            failures.append(f"{scene}: sudodem-run --check exits with {rc}, not 2:\n{err}")
        elif pointer is not None and f"{scene}:{pointer}:" not in err:
            failures.append(f"{scene}: the loader's message is not at {pointer}:\n{err}")
    if n_good + n_bad == 0:
        failures.append("no scenes found")
    for f in failures:
        print("FAIL:", f)
    print(f"{n_good} scenes to accept, {n_bad} to refuse, {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
