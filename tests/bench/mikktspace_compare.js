// Compares texmap's tangents (from texmap_tangent_frames) with MikkTSpace's on the same unwelded triangles.
const { generateTangents } = require('mikktspace');
const dir = process.argv[2];
const fs = require('fs');
let failed = false;
for (const f of ['sphere', 'plane']) {
  const rows = fs.readFileSync('' + dir + '/' + f + '.txt', 'utf8').trim().split('\n').map(l => l.split(' ').map(Number));
  const pos = new Float32Array(rows.length * 3), nor = new Float32Array(rows.length * 3), uv = new Float32Array(rows.length * 2);
  rows.forEach((r, i) => { pos.set(r.slice(0, 3), 3 * i); nor.set(r.slice(3, 6), 3 * i); uv.set(r.slice(6, 8), 2 * i); });
  const t = generateTangents(pos, nor, uv);
  let worst = 0, signs = 0;
  rows.forEach((r, i) => {
    const T = [t[4 * i], t[4 * i + 1], t[4 * i + 2]], w = t[4 * i + 3];
    // ours, made perpendicular to N (MikkTSpace's T is)
    const N = r.slice(3, 6); let O = r.slice(8, 11); const d = O[0]*N[0]+O[1]*N[1]+O[2]*N[2];
    O = [O[0]-d*N[0], O[1]-d*N[1], O[2]-d*N[2]]; const l = Math.hypot(...O); O = O.map(x => x / l);
    const ang = Math.acos(Math.min(1, Math.max(-1, T[0]*O[0]+T[1]*O[1]+T[2]*O[2])));
    worst = Math.max(worst, ang); signs += (Math.sign(w) === Math.sign(r[11])) ? 0 : 1;
  });
  if (worst > 1e-3 || signs > 0) failed = true;
  console.log(f + ': ' + rows.length + ' corners; largest angle between MikkTSpace and texmap tangents ' + worst.toExponential(3) + ' rad; sign disagreements ' + signs);
}

if (failed) { console.log('FAILED: more than 1e-3 rad from MikkTSpace, or a sign disagreement'); process.exit(1); }
