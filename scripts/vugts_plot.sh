#!/bin/sh
# docs/images/validation/vugts_panel3d.png: the 3D panel method's sectional coefficients of a long
# half-immersed horizontal cylinder (tests/hydro/panel_method_vugts_test.cpp, which prints them)
# against Vugts (1968, digitised) and the 2D section solver. Run from the repository root after
# building the test: scripts/vugts_plot.sh [build/release]
set -e
build=${1:-build/release}
tmp=$(mktemp -d)
"$build/tests/hydro_panel_method_vugts_test" | grep '^vugts' |
  awk '{print $3, $6, $8, $13, $15, $20, $22, $27, $29}' >"$tmp/pm.dat"
ref=assets/reference/vugts1968_semicircle_coefficients.csv
for q in heave,A_nd heave,B_nd sway,A_nd sway,B_nd; do
  grep "^$q," "$ref" | awk -F, '{print $3, $4}' >"$tmp/$(echo $q | tr , _).dat"
done
gnuplot <<GP
set terminal pngcairo size 1200,900 font ",11"
set output "docs/images/validation/vugts_panel3d.png"
set multiplot layout 2,2 title "Half-immersed circular cylinder: 3D panel method (lengths 40 R minus 20 R) vs Vugts (1968) and the 2D section solver"
set grid
set xlabel "x = ω √(R/g)"
set xrange [0:1.7]
set key top right
set title "heave added mass A33 / (ρπR²/2)"
plot "$tmp/heave_A_nd.dat" w lp pt 6 ps 0.6 lc rgb "black" t "Vugts (digitised)", \
     "$tmp/pm.dat" u 1:3 w p pt 4 ps 1.5 lc rgb "blue" t "2D section solver", \
     "$tmp/pm.dat" u 1:2 w p pt 7 ps 1.2 lc rgb "red" t "3D panel method"
set title "heave damping B33 √(R/g) / (ρπR²/2)"
plot "$tmp/heave_B_nd.dat" w lp pt 6 ps 0.6 lc rgb "black" t "Vugts (digitised)", \
     "$tmp/pm.dat" u 1:5 w p pt 4 ps 1.5 lc rgb "blue" t "2D section solver", \
     "$tmp/pm.dat" u 1:4 w p pt 7 ps 1.2 lc rgb "red" t "3D panel method"
set title "sway added mass A22 / (ρπR²/2)"
plot "$tmp/sway_A_nd.dat" w lp pt 6 ps 0.6 lc rgb "black" t "Vugts (digitised)", \
     "$tmp/pm.dat" u 1:7 w p pt 4 ps 1.5 lc rgb "blue" t "2D section solver", \
     "$tmp/pm.dat" u 1:6 w p pt 7 ps 1.2 lc rgb "red" t "3D panel method"
set title "sway damping B22 √(R/g) / (ρπR²/2)"
set key top left
plot "$tmp/sway_B_nd.dat" w lp pt 6 ps 0.6 lc rgb "black" t "Vugts (digitised)", \
     "$tmp/pm.dat" u 1:9 w p pt 4 ps 1.5 lc rgb "blue" t "2D section solver", \
     "$tmp/pm.dat" u 1:8 w p pt 7 ps 1.2 lc rgb "red" t "3D panel method"
unset multiplot
GP
rm -r "$tmp"
