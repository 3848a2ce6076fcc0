#!/usr/bin/env bash
# Draws the benchmarks' CSV tables as PNG plots with gnuplot (Debian's gnuplot-nox).
# Usage: tests/bench/plot.sh [CSV_DIR] [OUT_DIR]   (defaults: data/bench data/pictures)
# The CSVs come from: texmap_bench_io --csv bench_io.csv, texmap_bench_project --csv bench_project,
# texmap_bench_texture --csv bench_texture.csv.
set -euo pipefail
csv=${1:-data/bench}
out=${2:-data/pictures}
command -v gnuplot >/dev/null || { echo "plot.sh: install Debian's gnuplot-nox" >&2; exit 1; }
mkdir -p "$out"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
term='set terminal pngcairo size 720,440 font "DejaVu Sans,10"; set grid; set key outside right'

# 1. Texture filters: error against time, noise map, one point per footprint case.
if [ -f "$csv/bench_texture.csv" ]; then
  plots=""
  for f in nearest bilinear trilinear sat ewa "OIIO trilinear" "OIIO aniso 32"; do
    name=${f// /_}
    awk -F, -v f="$f" 'NR > 1 && $1 == "noise" && $3 == f { print $4, ($5 > 1e-5 ? $5 : 1e-5) }' "$csv/bench_texture.csv" > "$tmp/$name.dat"
    plots+="'$tmp/$name.dat' using 1:2 with points pointsize 1.4 title '$f', "
  done
  gnuplot -e "$term; set output '$out/plot_texture_error_vs_time.png'; set logscale xy; \
    set title 'Texture filters, 4096^2 noise map: error against the exact box average vs time'; \
    set xlabel 'ns per lookup (one thread)'; set ylabel 'RMS error / map deviation (floor 1e-5)'; plot ${plots%, }"
fi

# 2. --max-uv-error: faces against remaining error.
if [ -f "$csv/bench_project_refine.csv" ]; then
  awk -F, 'NR > 1 && $1 > 0 { print $2, $6, $7 }' "$csv/bench_project_refine.csv" > "$tmp/refine.dat"
  gnuplot -e "$term; set output '$out/plot_refine_faces_vs_error.png'; set logscale xy; \
    set title '--max-uv-error: faces needed against the largest remaining UV error (12x6 sphere)'; \
    set xlabel 'faces after refinement'; set ylabel 'largest UV error'; \
    plot '$tmp/refine.dat' using 1:2 with linespoints title 'reported (test points)', \
         '$tmp/refine.dat' using 1:3 with linespoints title 'dense check'"
fi

# 3. Projection speed per surface and O-mapping.
if [ -f "$csv/bench_project_speed.csv" ]; then
  awk -F, 'NR > 1 { print $1 "/" $2, $4, $6 }' "$csv/bench_project_speed.csv" > "$tmp/speed.dat"
  gnuplot -e "$term; set output '$out/plot_projection_speed.png'; set style data histograms; set style fill solid 0.8; set yrange [0:*]; \
    set boxwidth 0.8; set xtics rotate by -45; set ylabel 'million corners per second'; \
    set title 'texmap project: whole mapping call on 2M triangles'; \
    plot '$tmp/speed.dat' using 2:xtic(1) title '1 thread', '' using 3 title 'all cores'"
fi

# 4. Mesh I/O throughput.
if [ -f "$csv/bench_io.csv" ]; then
  awk -F, 'NR > 1 { print "\"" $1 " " $2 "\"", $6 }' "$csv/bench_io.csv" > "$tmp/io.dat"
  gnuplot -e "$term; set output '$out/plot_io.png'; set style data histograms; set style fill solid 0.8; set yrange [0:*]; \
    set boxwidth 0.8; set xtics rotate by -30; set ylabel 'million vertices per second'; \
    set title 'Mesh I/O, 2M triangles (OpenMesh and tinyobjloader readers as peers)'; \
    plot '$tmp/io.dat' using 2:xtic(1) notitle"
fi
ls -1 "$out"/plot_*.png
