#!/usr/bin/env bash
# Job identity at work: run --reuse of an extended spec, shards + merge,
# merge --allow-partial + resume, each identical to a fresh run of the spec
# (tests/tools/compare_datasets.py); a file of another engine result
# version is skipped, never reused, and never resumed.
# Usage: reuse_shard_merge_test.sh TAILSWEEP PYTHON SMALL.json EXTENDED.json WORKDIR
set -euo pipefail
bin=$1 python=$2 small=$3 extended=$4 dir=$5
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
rm -rf "$dir" && mkdir -p "$dir"
cd "$dir"
compare() { "$python" "$here/compare_datasets.py" "$1" "$2"; }
fail() { echo "FAILED: $*"; exit 1; }

"$bin" run "$extended" -o fresh.h5 -q --threads 2
"$bin" run "$small" -o small.h5 -q --threads 2

# --reuse: the small spec's 6 columns and the 2 cases of its forward J1/J3
# seed group of design m = 0.87 are found again (now design 1 of 2); its
# forward J1 case from u0 = 0 is not: in the extended spec its seed group
# also holds the neighbour u0 = 5. The other 22 of 30 jobs are computed.
"$bin" validate "$extended" --reuse small.h5 | tee validate.txt
grep -q "reusable: 8 of 30 jobs" validate.txt || fail "validate --reuse does not count 8 of 30"
"$bin" run "$extended" -o reused.h5 --threads 2 --reuse small.h5 2> reuse.txt  # with its progress line
cat reuse.txt
grep -q "30 jobs (8 reused)" reuse.txt || fail "run --reuse did not reuse exactly 8 jobs"
grep -q "^30/30 jobs .* 8 reused" reuse.txt || fail "the progress line does not show the 8 reused jobs"
[ "$("$python" -c 'import h5py, sys; print(int(h5py.File(sys.argv[1])["provenance/jobs_reused"][()]))' reused.h5)" = 8 ] ||
  fail "/provenance/jobs_reused is not 8"
"$bin" info reused.h5 | grep -q "jobs_reused: 8" || fail "info does not show the reused count"
compare fresh.h5 reused.h5

# Another engine result version: nothing matches, and --reuse says so.
# other_version.py IN OUT: a copy of a sweep file (its /provenance/job_records)
# or of a journal whose header says result_version + 1.
cat > other_version.py <<'PY'
import shutil, struct, sys, zlib
import h5py, numpy as np
def bump(b):
    b = bytearray(b)
    p = 4 + 4  # file magic, record magic of the header
    length = struct.unpack_from("<Q", b, p + 9)[0]
    payload = p + 17
    q = payload + 4  # after the layout version: build id, spec source, resolved spec
    for _ in range(3):
        q += 8 + struct.unpack_from("<Q", b, q)[0]
    struct.pack_into("<I", b, q, struct.unpack_from("<I", b, q)[0] + 1)  # result_version + 1
    crc = zlib.crc32(bytes(b[p:p + 17]) + bytes(b[payload:payload + length]))
    struct.pack_into("<I", b, payload + length, crc)
    return bytes(b)
source, target = sys.argv[1:3]
if source.endswith(".journal"):
    with open(source, "rb") as f, open(target, "wb") as g:
        g.write(bump(f.read()))
else:
    shutil.copy(source, target)
    with h5py.File(target, "r+") as f:
        b = bump(f["provenance/job_records"][()].tobytes())
        del f["provenance/job_records"]
        f["provenance/job_records"] = np.frombuffer(b, dtype=np.uint8)
PY
"$python" other_version.py small.h5 other-version.h5
"$bin" run "$extended" -o stale.h5 -q --threads 2 --reuse other-version.h5 2> stale.txt
cat stale.txt
grep -q "9 job(s) skipped: computed by engine result version" stale.txt || fail "--reuse did not say why it skipped"
grep -q "reused" <(grep "^wrote" stale.txt) && fail "jobs of another engine version were reused"
compare fresh.h5 stale.h5

# Shards: three parts, each a valid file saying which shard it holds.
for k in 1 2 3; do "$bin" run "$extended" --shard "$k/3" -o "part-$k.h5" -q --threads 1; done
"$bin" info part-2.h5 | grep -q "shard: 2/3" || fail "a shard's file does not say which shard it holds"
if "$bin" merge -o missing.h5 part-1.h5 part-3.h5 2> missing.txt; then fail "merge without shard 2 succeeded"; fi
grep -q "shard 2/3 is missing" missing.txt || fail "merge did not name the missing shard"
if "$bin" merge -o twice.h5 part-1.h5 part-1.h5 part-2.h5 2> /dev/null; then fail "merge of a shard given twice succeeded"; fi
if "$bin" merge -o other.h5 part-1.h5 small.h5 2> /dev/null; then fail "merge of another spec's file succeeded"; fi
"$bin" merge -o merged.h5 -q part-*.h5
compare fresh.h5 merged.h5

# merge --allow-partial, then resume computes shard 2's jobs.
"$bin" merge -o partial.h5 -q --allow-partial part-1.h5 part-3.h5
[ -e partial.h5.part ] && [ -e partial.h5.journal ] || fail "merge --allow-partial left no partial file and journal"
# A journal of another engine result version: resume refuses to mix it in.
cp partial.h5.part stale-partial.h5.part
"$python" other_version.py partial.h5.journal stale-partial.h5.journal
if "$bin" resume stale-partial.h5 -q 2> stale-resume.txt; then fail "resume mixed in another engine version's results"; fi
grep -q "written by engine result version .* cannot continue it" stale-resume.txt ||
  fail "resume did not say why it refused: $(cat stale-resume.txt)"
"$bin" resume partial.h5 -q --threads 2
compare fresh.h5 partial.h5
echo "reuse, shards and merge: all identical"
