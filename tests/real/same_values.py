#!/usr/bin/env python3
"""The values of a mesh file against the OBJ texmap wrote from it, read by a parser of its own (not texmap's).

    same_values.py INPUT OUTPUT.obj

INPUT is an OFF or OBJ file; its vertex positions must come back in OUTPUT bit for bit (Python's float() rounds
correctly, as texmap's readers must; the OBJ writer prints the shortest text that reads back as the same double),
in the same order, and each face with the same corner points in the same order (and, where both files give a
corner one, the same texture coordinate and normal). OUTPUT may have more vertices: copies texmap appended. Exit 0 when they do, 1 naming the first element that
differs, 3 when this parser does not read INPUT (a variant it leaves to texmap's own tests: 4-D or n-D OFF,
free-format vertex records, OBJ with curves or relative indices); the caller counts those as skipped.
"""
import sys


class Skip(Exception):
    pass


def tokens_of(line):
    return line.split('#', 1)[0].split()


def read_off(path):
    with open(path, encoding='latin-1') as f:
        lines = [tokens_of(line) for line in f]
    lines = [t for t in lines if t]
    head = lines.pop(0)
    kind = head[0]
    if not kind.endswith('OFF') or '4' in kind or 'n' in kind.replace('OFF', '') or 'ST' in kind:
        raise Skip(f'OFF variant {kind}')
    counts = head[1:] if len(head) > 1 else lines.pop(0)
    nv, nf = int(counts[0]), int(counts[1])
    if len(lines) < nv + nf:
        raise Skip('free-format records')
    points = []
    for t in lines[:nv]:
        if len(t) < 3:
            raise Skip('free-format vertex records')
        points.append(tuple(float(x) for x in t[:3]))
    faces = []
    for t in lines[nv:nv + nf]:
        n = int(t[0])
        if len(t) < n + 1:
            raise Skip('free-format face records')
        faces.append([(int(x), None, None) for x in t[1:n + 1]])
    return points, faces, [], []


def read_obj(path, strict):
    """Positions, and per face its corners as (vertex, texcoord or None, normal or None) indices, with the texcoord
    and normal lists."""
    points, uvs, normals, faces = [], [], [], []
    with open(path, encoding='latin-1') as f:
        for line in f:
            t = tokens_of(line)
            if not t:
                continue
            if t[0] == 'v':
                points.append(tuple(float(x) for x in t[1:4]))
            elif t[0] == 'vt':
                uvs.append(tuple(float(x) for x in t[1:3]))
            elif t[0] == 'vn':
                normals.append(tuple(float(x) for x in t[1:4]))
            elif t[0] == 'f':
                corners = []
                for c in t[1:]:
                    parts = c.split('/') + ['', '']
                    idx = []
                    for k, n in ((0, len(points)), (1, len(uvs)), (2, len(normals))):
                        if parts[k] == '':
                            idx.append(None)
                            continue
                        i = int(parts[k])
                        if i < 0:
                            if strict:
                                raise Skip('relative indices')
                            i = n + 1 + i
                        idx.append(i - 1)
                    corners.append(tuple(idx))
                faces.append(corners)
            elif strict and t[0] in ('curv', 'surf', 'cstype', 'l', 'p'):
                raise Skip(f'OBJ statement {t[0]}')
    return points, faces, uvs, normals


def main():
    src, out = sys.argv[1], sys.argv[2]
    try:
        a = read_off(src) if src.lower().endswith('.off') else read_obj(src, strict=True)
    except Skip as e:
        print(f'skipped {src}: {e}')
        return 3
    (pa, fa, ta, na), (pb, fb, tb, nb) = a, read_obj(out, strict=False)
    # texmap keeps the vertices in their order and appends a copy for every face it had to give its own (non-manifold
    # or inconsistently oriented input, with a warning; PLY's vertices split at UV and normal seams): the input's
    # vertices are the output's first ones, and every face's corners are the same points. Where both give a corner a
    # texture coordinate or a normal, it is the same too.
    if len(pb) < len(pa) or len(fb) != len(fa):
        print(f'{src}: {len(pa)} vertices and {len(fa)} faces in, {len(pb)} and {len(fb)} out')
        return 1
    for i, (x, y) in enumerate(zip(pa, pb)):
        if x != y:
            print(f'{src}: vertex {i}: {x} in, {y} out')
            return 1
    for i, (x, y) in enumerate(zip(fa, fb)):
        if [pa[c[0]] for c in x] != [pb[c[0]] for c in y]:
            print(f'{src}: face {i}: corners {[pa[c[0]] for c in x]} in, {[pb[c[0]] for c in y]} out')
            return 1
        for what, k, la, lb in (('texture coordinate', 1, ta, tb), ('normal', 2, na, nb)):
            for j, (cx, cy) in enumerate(zip(x, y)):
                if cx[k] is not None and cy[k] is not None and la[cx[k]] != lb[cy[k]]:
                    print(f'{src}: face {i} corner {j}: {what} {la[cx[k]]} in, {lb[cy[k]]} out')
                    return 1
    return 0


if __name__ == '__main__':
    sys.exit(main())
