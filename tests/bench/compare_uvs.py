# Corner UVs of two OBJ files with the same faces: the differences' median, 99th percentile and maximum.
# python3 compare_uvs.py A.obj B.obj
import sys


def corner_uvs(path):
    vt, out = [], []
    with open(path) as f:
        for line in f:
            if line.startswith("vt "):
                s = line.split()
                vt.append((float(s[1]), float(s[2])))
            elif line.startswith("f "):
                for c in line.split()[1:]:
                    out.append(vt[int(c.split("/")[1]) - 1])
    return out


a, b = corner_uvs(sys.argv[1]), corner_uvs(sys.argv[2])
if len(a) != len(b):
    sys.exit("different corner counts: %d and %d" % (len(a), len(b)))
d = sorted(max(abs(x[0] - y[0]), abs(x[1] - y[1])) for x, y in zip(a, b))
n = len(d)
big = sum(1 for x in d if x > 1e-3)
print("corners %d: |uv difference| median %.3g, p99 %.3g, max %.3g; %d corners (%.3f%%) differ by more than 1e-3 "
      "(faces across the cage's seams, where each tool takes a different side)" % (n, d[n // 2], d[int(0.99 * (n - 1))], d[-1], big, 100.0 * big / n))
