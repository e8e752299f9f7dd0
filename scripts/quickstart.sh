#!/usr/bin/env bash
# Sets up (Debian packages), builds, runs the main job on the embedded
# defaults (the paper's static envelope) and draws it:
#   out/paper-envelope.h5, out/paper-envelope.png
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/setup.sh"
build="${TAILSWEEP_BUILD_DIR:-$root/build}"
mkdir -p "$root/out"
"$build/tools/tailsweep" run -o "$root/out/paper-envelope.h5" --overwrite
/usr/bin/python3 "$root/tools/plot_envelope.py" "$root/out/paper-envelope.h5" -o "$root/out/paper-envelope.png"
echo "wrote $root/out/paper-envelope.h5 and $root/out/paper-envelope.png"
