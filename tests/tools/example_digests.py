#!/usr/bin/python3
"""Digests of every dataset and attribute of the files the examples write,
so that a refactoring can show it changes no result.

  example_digests.py write TAILSWEEP REF.json   run every examples/*.json, write REF.json
  example_digests.py check REF.json FILE.h5...  compare files (named after their example) with REF.json

A digest is the SHA-256 of a value's type, shape and bytes (texts as UTF-8).
What measures the run itself rather than its results (timestamps, wall
times, host, thread count, build flags, the source version) is recorded by
name only. A change that deliberately alters results regenerates REF.json
with `write` and says so in its commit message."""
import hashlib
import json
import pathlib
import subprocess
import sys
import tempfile

import h5py
import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[2]
RUN_ONLY = {"/provenance/started", "/provenance/finished", "/provenance/wall_s", "/provenance/host",
            "/provenance/threads", "/provenance/build", "/transitions/wall_s",
            "/provenance/job_records", "/provenance/jobs_reused"}
RUN_ONLY_ROOT_ATTRIBUTES = {"created", "source", "history"}
REFERENCE_ATTRIBUTES = {"DIMENSION_LIST", "REFERENCE_LIST"}


def digest(value):
    a = np.asarray(value)
    h = hashlib.sha256()
    if a.dtype.kind in "OSU":
        texts = [v.decode() if isinstance(v, bytes) else str(v) for v in a.reshape(-1)]
        h.update(f"text{a.shape}".encode())
        for t in texts:
            h.update(len(t.encode()).to_bytes(8, "little") + t.encode())
    else:
        h.update(f"{a.dtype.str}{a.shape}".encode())
        h.update(np.ascontiguousarray(a).tobytes())
    return h.hexdigest()[:32]


def file_digests(path):
    out = {}
    with h5py.File(path, "r") as f:
        for key in sorted(f.attrs.keys()):
            out[f"/@{key}"] = "run" if key in RUN_ONLY_ROOT_ATTRIBUTES else digest(f.attrs[key])

        def visit(name, obj):
            name = "/" + name
            if isinstance(obj, h5py.Dataset):
                out[name] = "run" if name in RUN_ONLY else digest(obj[()])
            for key in sorted(obj.attrs.keys()):
                if key not in REFERENCE_ATTRIBUTES:
                    out[f"{name}@{key}"] = digest(obj.attrs[key])
        f.visititems(visit)
    return out


def write(tailsweep, ref):
    result = {}
    with tempfile.TemporaryDirectory() as tmp:
        for spec in sorted((ROOT / "examples").glob("*.json")):
            out = pathlib.Path(tmp) / f"{spec.stem}.h5"
            subprocess.run([tailsweep, "run", str(spec), "-o", str(out), "--overwrite", "-q", "--threads", "2"],
                           check=True)
            result[spec.stem] = file_digests(out)
    pathlib.Path(ref).write_text(json.dumps(result, indent=1, sort_keys=True) + "\n")
    print(f"wrote {ref}: {len(result)} examples, {sum(len(v) for v in result.values())} digests")
    return 0


def check(ref, files):
    expected = json.loads(pathlib.Path(ref).read_text())
    problems = []
    seen = set()
    for path in files:
        name = pathlib.Path(path).stem
        seen.add(name)
        if name not in expected:
            problems.append(f"{name}: no reference digests (examples: {', '.join(sorted(expected))})")
            continue
        want, got = expected[name], file_digests(path)
        for key in sorted(want.keys() | got.keys()):
            if key not in got:
                problems.append(f"{name}: {key} missing")
            elif key not in want:
                problems.append(f"{name}: {key} not in the reference")
            elif want[key] != got[key]:
                problems.append(f"{name}: {key} differs")
    for name in sorted(expected.keys() - seen):
        problems.append(f"{name}: example not checked")
    for p in problems:
        print(p)
    print(f"{len(seen)} examples identical to {ref}" if not problems else f"{len(problems)} difference(s)")
    return 1 if problems else 0


def main():
    if len(sys.argv) == 4 and sys.argv[1] == "write":
        return write(sys.argv[2], sys.argv[3])
    if len(sys.argv) >= 4 and sys.argv[1] == "check":
        return check(sys.argv[2], sys.argv[3:])
    print(__doc__, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main())
