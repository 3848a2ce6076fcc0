#!/usr/bin/env python3
"""A glTF scene texmap rewrote must not gain a Khronos glTF Validator issue its input did not have.

    no_new_issues.py PAIRS        (run where gltf_validate.js and its node_modules are: gltf_validator_setup.sh DIR)

PAIRS holds one "INPUT<TAB>OUTPUT" line per conversion. Both sides go through the validator; every error or warning
code the output has must be one the input has too (texmap keeps what it does not model, materials and extensions,
as the file had them, so a broken input's own issues come along). Exit 0 when none is new, 1 listing them.
"""
import collections
import re
import subprocess
import sys


def issues(files):
    """File -> the set of error and warning codes the validator reports for it."""
    out = subprocess.run(['node', 'gltf_validate.js'] + files, capture_output=True, text=True).stdout
    found, current = collections.defaultdict(set), None
    for line in out.split('\n'):
        head = re.match(r'(.*): \d+ errors, \d+ warnings', line)
        if head and not line.startswith('  '):
            current = head.group(1)
            found[current]
        m = re.match(r'  (error|warning) (\S+)', line)
        if m and current is not None:
            found[current].add(m.group(2))
    missing = [f for f in files if f not in found]
    if missing:
        print(f'the validator said nothing about {missing[0]}:\n{out[-2000:]}')
        sys.exit(1)
    return found


def main():
    pairs = [line.rstrip('\n').split('\t') for line in open(sys.argv[1]) if line.strip()]
    if not pairs:
        return 0
    before = issues([p[0] for p in pairs])
    after = issues([p[1] for p in pairs])
    bad = 0
    for src, dst in pairs:
        new = after[dst] - before[src]
        if new:
            print(f'{dst} (from {src}): new issues {sorted(new)}; the input had {sorted(before[src])}')
            bad = 1
    return bad


if __name__ == '__main__':
    sys.exit(main())
