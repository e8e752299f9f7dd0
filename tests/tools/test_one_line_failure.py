#!/usr/bin/python3
"""A command that cannot do what it is asked exits non-zero with one line
matching a pattern and no Python traceback.

    test_one_line_failure.py PATTERN COMMAND ARG...
"""
import re
import subprocess
import sys


def main(pattern, *command):
    done = subprocess.run(list(command), capture_output=True, text=True)
    lines = [line for line in (done.stdout + done.stderr).splitlines() if line.strip()]
    assert done.returncode != 0, f"exit 0:\n{lines}"
    assert len(lines) == 1, f"expected one line, got {len(lines)}:\n" + "\n".join(lines)
    assert "Traceback" not in lines[0]
    assert re.search(pattern, lines[0]), f"{lines[0]!r} does not match {pattern!r}"
    print(lines[0])
    return 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:]))
