#!/usr/bin/env python3
"""tools/trace_table.py LOG: the Markdown table of a tools/trace_programs.sh run (its stdout saved as LOG).

One row per program: its frames' results (pass, fail with the differing pixels, error with the refusal), then
the totals and the refusals ranked by frames. docs/trace-import.md publishes it for every GL hack of
xscreensaver-gl and xscreensaver-gl-extra:
    tools/trace_programs.sh -o OUT $( (dpkg -L xscreensaver-gl; dpkg -L xscreensaver-gl-extra) |
        grep '^/usr/libexec/xscreensaver/' | xargs -n1 basename | sort -u) > OUT.log
    tools/trace_table.py OUT.log
"""
import collections
import re
import sys


def reason(message):
    """The refusal without its file, call numbers and the hint every refusal ends with."""
    m = re.sub(r" \(lampa import-trace --skip-unsupported.*", "", message)
    m = re.sub(r"^rc \d+: lampa: ", "", m)
    m = re.sub(r"/\S+\.trace: ", "", m)
    m = re.sub(r"call \d+ ", "", m)
    m = re.sub(r" \(in list \d+, called by call \d+\)", " (in a list)", m)
    m = re.sub(r"\(uncompressed offset .*", "(a corrupt capture)", m)
    m = re.sub(r"\(glBegin was call \d+\)", "", m)
    m = re.sub(r"\(see \S+\)", "", m)
    m = re.sub(r"GL_LIGHT\d", "GL_LIGHTi", m)
    m = re.sub(r"texture \d+", "texture N", m)
    return m.strip()


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: tools/trace_table.py LOG")
    rows = collections.OrderedDict()
    for line in open(sys.argv[1], encoding="utf-8", errors="replace"):
        parts = line.rstrip("\n").split(" ", 5)
        if len(parts) < 5 or parts[2] not in ("pass", "warn", "fail", "error", "skip"):
            continue
        program, frame, status = parts[0], parts[1], parts[2]
        rest = parts[5] if len(parts) > 5 else ""
        rows.setdefault(program, []).append((frame, status, parts[3], rest))
    totals = collections.Counter()
    causes = collections.Counter()
    print("| program | frames | result |")
    print("|---|---|---|")
    for program, frames in rows.items():
        cells = []
        for frame, status, differing, rest in frames:
            totals[status] += 1
            if status == "pass":
                cells.append("exact")
            elif status == "warn":  # lampa exact, the gl-convention reference of the import not
                cells.append("exact (the gl-convention reference differs)")
            elif status == "fail":
                cells.append(f"differs {differing} px")
            elif status == "error":
                causes[reason(rest)] += 1
                cells.append("refused: `" + reason(rest) + "`")
            else:
                cells.append(status)
        names = ", ".join(f for f, _, _, _ in frames)
        if len(set(cells)) == 1:
            result = cells[0]
        else:
            result = "; ".join(f"{f}: {c}" for (f, _, _, _), c in zip(frames, cells))
        print(f"| {program} | {names} | {result} |")
    n = sum(totals.values())
    print()
    print(f"{len(rows)} programs, {n} frames: {totals['pass'] + totals['warn']} exact ({totals['warn']} of them with the "
          f"gl-convention reference differing), {totals['fail']} differ, "
          f"{totals['error']} refused or not importable, {totals['skip']} skipped.")
    print()
    print("| refusal | frames |")
    print("|---|---|")
    for cause, count in causes.most_common():
        print(f"| `{cause}` | {count} |")


if __name__ == "__main__":
    main()
