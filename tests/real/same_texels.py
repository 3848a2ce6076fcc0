#!/usr/bin/env python3
"""What `texmap lookup --filter nearest` reads from a map against the texels the file stores, as OpenImageIO's own
tool dumps them raw (oiiotool --iconfig oiio:UnassociatedAlpha 1 --dumpdata).

    same_texels.py TEXMAP MAP

Checks every texel of a map up to 4096 texels, else 81 from edge to edge, in every channel: texmap's v = 0 is the
bottom row, its u and v address texel centres of the data window (a PNG's oFFs origin included), 8/16-bit values
are scaled to 0..1, and colour is not multiplied by alpha. The decoder is the same library; the addressing, the
row order, the scaling and the alpha are texmap's. Exit 0 when all agree within 1e-6 (relative for HDR values), 1
naming the first texel that does not.
"""
import re
import subprocess
import sys


def main():
    texmap, path = sys.argv[1], sys.argv[2]
    dump = subprocess.run(['oiiotool', '--iconfig', 'oiio:UnassociatedAlpha', '1', '--dumpdata', path],
                          capture_output=True, text=True, check=True).stdout
    # The dump: a header line "PATH : W x H, ..." then one line per texel, rows top first from the data window's origin.
    lines = dump.split('\n')
    w, h = (int(v) for v in re.search(r':\s*(\d+)\s*x\s*(\d+)', lines[0]).groups())
    x0, y0 = (int(v) for v in re.match(r'\s*Pixel \((-?\d+), (-?\d+)\)', lines[1]).groups())

    def texel(i, j):
        m = re.match(r'\s*Pixel \((-?\d+), (-?\d+)\): ([^(]*)(?:\(([^)]*)\))?', lines[1 + j * w + i])
        assert (int(m.group(1)), int(m.group(2))) == (x0 + i, y0 + j), lines[1 + j * w + i]
        values = m.group(4) if m.group(4) is not None else m.group(3)  # integer formats: the normalized values
        return [float(v) for v in values.split()]

    if w * h <= 4096:  # every texel of a small map (icons: their partly transparent edges)
        picks = [(i, j) for i in range(w) for j in range(h)]
    else:  # a 9 x 9 grid from edge to edge
        picks = [(i * (w - 1) // 8, j * (h - 1) // 8) for i in range(9) for j in range(9)]
    args = []
    for i, j in picks:
        args += ['--uv', f'{(i + 0.5) / w!r},{(h - 1 - j + 0.5) / h!r}']
    out = subprocess.run([texmap, 'lookup', path, '--filter', 'nearest', '--wrap', 'clamp'] + args,
                         capture_output=True, text=True, check=True).stdout.split('\n')
    for (i, j), line in zip(picks, out):
        got = [float(v) for v in line.split()[2:]]
        want = texel(i, j)
        if len(got) != len(want) or any(abs(a - b) > 1e-6 * max(1.0, abs(b)) for a, b in zip(got, want)):
            print(f'{path}: texel ({i}, {j}) of {w} x {h}: texmap reads {got}, the file stores {want}')
            return 1
    return 0


if __name__ == '__main__':
    sys.exit(main())
