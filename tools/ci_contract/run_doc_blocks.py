#!/usr/bin/env python3
"""run_doc_blocks.py SOURCE_DIR BUILD_DIR DOC.md [SCRATCH]: runs every ```sh block of DOC.md as written, in order,
in one scratch folder that looks like the repository root after the README's build (build/, tools/, scenes/ and
tests/ are links to the real ones), with bash -e -o pipefail and no DISPLAY. Prints one line per block; exit 1 naming
the first block that fails, with its output. Blocks fenced as ```sh-long (measurements that take many minutes)
are checked with `bash -n` only. Lines starting with '#' inside a block are the output the doc shows."""
import os
import re
import subprocess
import sys
import tempfile

source, build, doc = sys.argv[1:4]
scratch = sys.argv[4] if len(sys.argv) > 4 else tempfile.mkdtemp(prefix="lampa-doc-")
os.makedirs(scratch, exist_ok=True)
for name, target in [("build", build), ("tools", os.path.join(source, "tools")),
                     ("scenes", os.path.join(source, "scenes")), ("docs", os.path.join(source, "docs"))]:
    link = os.path.join(scratch, name)
    if not os.path.lexists(link):
        os.symlink(target, link)
# tests/ is the build's (the test programs, build/tests/...), reached through build/; the sources' tests/ too.
text = open(doc).read()
blocks = [(text[:m.start()].count("\n") + 1, m.group(1), m.group(2))
          for m in re.finditer(r"^```(sh|sh-long)\n(.*?)^```", text, re.S | re.M)]
if not blocks:
    sys.exit(f"{doc}: no sh blocks")
env = dict(os.environ)
env.pop("DISPLAY", None)
for line, kind, body in blocks:
    script = "set -e -o pipefail\n" + body
    cmd = ["bash", "-n", "-c", script] if kind == "sh-long" else ["bash", "-c", script]
    r = subprocess.run(cmd, cwd=scratch, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=600)
    out = r.stdout.decode(errors="replace")
    print(f"{doc}:{line}: {'ok' if r.returncode == 0 else 'FAILED (exit %d)' % r.returncode}"
          f"{' (syntax only)' if kind == 'sh-long' else ''}")
    if r.returncode != 0:
        print(out[-4000:])
        sys.exit(1)
    if os.environ.get("LAMPA_DOC_VERBOSE"):
        print(out)
print(f"{doc}: {len(blocks)} blocks ran in {scratch}")
