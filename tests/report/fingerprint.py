#!/usr/bin/env python3
"""The behaviour fingerprint of a small job (issue 22's constraint): one SHA-256 per results and
report/gen file, of its content with what is not behaviour taken out, so that a refactoring can
be checked to leave every number, table and figure script as it was.

Taken out: the seal of a CSV (a `# twofacets-seal ...` last line, or since the plain CSV the
NAME.csv.seal file beside it: it hashes the lines kept); the machine's paths (the source tree, the results and report folders,
written as SRC, RESULTS, REPORT); and in JSON the keys that record the build and the command
rather than the result (git_commit, version, command, threads, seal, and the hashes of files
and inputs, which cover those: inputs_sha256, a study's point_inputs, whose hashed inputs name
files by their machine's paths). Left out: the PDFs and pdflatex's logs, the package versions,
the provenance section (the commit, the date, the command line), lock files.

Usage: fingerprint.py SOURCE RESULTS REPORT > list     (lines "sha256  relative-path")
       fingerprint.py --diff EXPECTED ACTUAL          (exit 1 with the differences)
"""
import hashlib
import json
import os
import sys

SKIP_SUFFIXES = ('.pdf', '.aux', '.log', '.out', '.toc', '.lock', '.seal')
SKIP_NAMES = {'versions.txt', 'provenance.tex', 'provenance-runs.tex', 'provenance-commands.tex',
              'provenance-versions.tex'}
JSON_DROP = {'git_commit', 'version', 'command', 'threads', 'seal', 'outputs', 'inputs_sha256', 'point_inputs'}


def normal_paths(text, roots):
    for root, name in roots:
        text = text.replace(root, name)
    return text


def drop_keys(value):
    if isinstance(value, dict):
        return {k: drop_keys(v) for k, v in value.items() if k not in JSON_DROP}
    if isinstance(value, list):
        return [drop_keys(v) for v in value]
    return value


def content(path, roots):
    with open(path, 'rb') as f:
        raw = f.read()
    try:
        text = raw.decode('utf-8')
    except UnicodeDecodeError:
        return raw
    text = normal_paths(text, roots)
    if path.endswith('.json'):
        body = text.split('\n# twofacets-seal ', 1)[0]
        try:
            return json.dumps(drop_keys(json.loads(body)), sort_keys=True, indent=1).encode()
        except ValueError:
            pass
    lines = [l for l in text.split('\n') if not l.startswith('# twofacets-seal ')]
    return '\n'.join(lines).encode()


def fingerprint(source, results, report):
    roots = sorted([(os.path.abspath(source), 'SRC'), (os.path.abspath(results), 'RESULTS'),
                    (os.path.abspath(report), 'REPORT')], key=lambda r: -len(r[0]))
    out = []
    for top, name in ((results, 'results'), (os.path.join(report, 'gen'), 'gen')):
        for folder, dirs, files in os.walk(top):
            dirs.sort()
            for f in sorted(files):
                if f.endswith(SKIP_SUFFIXES) or f in SKIP_NAMES or f.startswith('.'):
                    continue
                path = os.path.join(folder, f)
                rel = name + '/' + os.path.relpath(path, top)
                out.append((rel, hashlib.sha256(content(path, roots)).hexdigest()))
    return sorted(out)


def read_list(path):
    with open(path) as f:
        return {l.split()[1]: l.split()[0] for l in f if l.strip() and not l.startswith('#')}


def main(argv):
    if len(argv) == 4 and argv[1] == '--diff':
        expected, actual = read_list(argv[2]), read_list(argv[3])
        bad = [f'missing: {p}' for p in sorted(expected.keys() - actual.keys())]
        bad += [f'new: {p}' for p in sorted(actual.keys() - expected.keys())]
        bad += [f'changed: {p}' for p in sorted(expected.keys() & actual.keys()) if expected[p] != actual[p]]
        for line in bad:
            print(line)
        return 1 if bad else 0
    if len(argv) != 4:
        print(__doc__, file=sys.stderr)
        return 2
    for rel, digest in fingerprint(*argv[1:]):
        print(f'{digest}  {rel}')
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
