# The bonded rock-radius series beside the half-space (issue 14, docs/rock-face.md), reading a, base case:
#   python3 tools/identification/rock_face_tables.py radius /tmp/rockface   # writes /tmp/rockface/radius.csv, hs.csv
#   gnuplot -e "dir='/tmp/rockface'" tools/identification/rock_radius.gp    # writes docs/images/rock-radius-series.png
if (!exists("dir")) dir = '/tmp/rockface'
set terminal pngcairo size 900,600 font ",11"
set output 'docs/images/rock-radius-series.png'
set title "w_f of bonded rock plates of particle radius R against the elastic half-space (at R = 0)\nreading a, 20/40, 8 kg/m^2, E 32 GPa, tau 0.75, seed 1, platen-backed plates"
set xlabel "rock particle radius R [mm] (half-space: the flat face, plotted at R = 0)"
set ylabel "w_f [mm]"
set xrange [-0.05:1.05]
set yrange [0:5]
set key bottom left box opaque
set grid
plot dir.'/radius.csv' using 1:2 with linespoints pt 7 lc rgb "#1f77b4" title "bonded, 10 MPa", \
     dir.'/radius.csv' using 1:3 with linespoints pt 7 lc rgb "#ff7f0e" title "bonded, 30 MPa", \
     dir.'/radius.csv' using 1:4 with linespoints pt 7 lc rgb "#2ca02c" title "bonded, 50 MPa", \
     dir.'/hs.csv' using (0):1 with points pt 5 ps 2 lc rgb "#1f77b4" title "half-space, 10 MPa", \
     dir.'/hs.csv' using (0):2 with points pt 5 ps 2 lc rgb "#ff7f0e" title "half-space, 30 MPa", \
     dir.'/hs.csv' using (0):3 with points pt 5 ps 2 lc rgb "#2ca02c" title "half-space, 50 MPa"
