#!/usr/bin/env bash
# Sets up (Debian packages), builds, runs the main job on the embedded
# defaults (the paper's static envelope) and draws it:
#   out/paper-envelope.h5, out/paper-envelope/fig07-envelope.png (and the model's Figs. 4, 5, 8)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/scripts/setup.sh"
build="${TAILSWEEP_BUILD_DIR:-$root/build}"
mkdir -p "$root/out"
"$build/tools/tailsweep" run -o "$root/out/paper-envelope.h5" --overwrite
"$build/tools/tailsweep" figures "$root/out/paper-envelope.h5" -o "$root/out/paper-envelope"
