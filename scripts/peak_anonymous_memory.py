#!/usr/bin/python3
"""Run a command and write the peak of its anonymous resident memory.

usage: peak_anonymous_memory.py OUT_FILE COMMAND [ARGS...]

Peak resident memory (`time -v`) counts the pages of the shared libraries a
process maps, which for a program linked against deal.II is about 150 MB
before it reads its input. The anonymous part (RssAnon of /proc/<pid>/status:
heap, stacks, the data the program made) is what its own data takes. This
script samples it every 20 ms, summed over the command and its descendants,
and writes the largest sum in kB to OUT_FILE; a peak shorter than a sample
can be missed. The command's exit status is this script's.
"""

import subprocess
import sys
import time


def descendants(pid):
    """pid and every process below it."""
    found, todo = [], [pid]
    while todo:
        p = todo.pop()
        found.append(p)
        try:
            with open(f"/proc/{p}/task/{p}/children") as f:
                todo.extend(int(c) for c in f.read().split())
        except OSError:
            pass
    return found


def anonymous_kb(pid):
    try:
        with open(f"/proc/{pid}/status") as f:
            for line in f:
                if line.startswith("RssAnon:"):
                    return int(line.split()[1])
    except OSError:
        pass
    return 0


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    process = subprocess.Popen(sys.argv[2:])
    peak = 0
    while process.poll() is None:
        peak = max(peak, sum(anonymous_kb(p) for p in descendants(process.pid)))
        time.sleep(0.02)
    with open(sys.argv[1], "w") as f:
        f.write(f"{peak}\n")
    sys.exit(process.returncode)


if __name__ == "__main__":
    main()
