# The plot of `gooch bench --scale` (harness/bench/bench_scale.h): median time
# against size on log-log axes, one panel a sweep (triangles, pixels, cases),
# with the least-squares line of log(time) against log(size) and its slope
# (computed in C++, harness/bench/bench_output.cpp, and passed in).
#
# gooch runs it as
#   gnuplot -e "data_triangles='...'; data_pixels='...'; data_cases='...'; fit_triangles='SLOPE INTERCEPT'; ...; output='...'; title_text='...'" plot_scale.gp
# and the defaults below let it run by hand inside a scale output folder.
if (!exists("data_triangles")) data_triangles = 'scale_triangles.dat'
if (!exists("data_pixels")) data_pixels = 'scale_pixels.dat'
if (!exists("data_cases")) data_cases = 'scale_cases.dat'
if (!exists("fit_triangles")) fit_triangles = '1 0'
if (!exists("fit_pixels")) fit_pixels = '1 0'
if (!exists("fit_cases")) fit_cases = '1 0'
if (!exists("output")) output = 'scale.png'
if (!exists("title_text")) title_text = 'gooch bench --scale'

set terminal pngcairo size 1500,500 noenhanced font "DejaVu Sans,10"
set output output
set multiplot layout 1,3 title title_text." (median of the timed runs, crosses: minimum; dashed: least-squares fit in log-log)"
set logscale xy
set grid xtics ytics mxtics mytics lc rgb "#dddddd"
set key top left box opaque
set ylabel "time (ms)"

fit_line(f, x) = 10 ** (real(word(f, 2)) + real(word(f, 1)) * log10(x))
slope_text(f) = sprintf("fit: slope %.2f", real(word(f, 1)))

set title "frame time against triangles (icosphere, 512x512)"
set xlabel "triangles"
plot data_triangles using 1:2 with linespoints pt 7 ps 1.2 lc 1 title "median", \
     data_triangles using 1:3 with points pt 1 ps 1.2 lc 1 title "minimum", \
     fit_line(fit_triangles, x) with lines dt 2 lw 2 lc 8 title slope_text(fit_triangles)

set title "frame time against pixels (the case's mesh)"
set xlabel "pixels (width x height)"
plot data_pixels using 1:2 with linespoints pt 7 ps 1.2 lc 2 title "median", \
     data_pixels using 1:3 with points pt 1 ps 1.2 lc 2 title "minimum", \
     fit_line(fit_pixels, x) with lines dt 2 lw 2 lc 8 title slope_text(fit_pixels)

set title "run_suite (render, encode, write) against cases"
set xlabel "cases in the suite"
plot data_cases using 1:2 with linespoints pt 7 ps 1.2 lc 3 title "median", \
     data_cases using 1:3 with points pt 1 ps 1.2 lc 3 title "minimum", \
     fit_line(fit_cases, x) with lines dt 2 lw 2 lc 8 title slope_text(fit_cases)
unset multiplot
