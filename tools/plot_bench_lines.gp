# The line-methods plot of `gooch bench` (harness/bench/bench_output.h): for
# the rows of the `silhouettes` knob, median frame time against the line
# coverage error (missed + extra line pixels against the truth's exact
# silhouettes, over the truth's) on the left and mean FLIP on the right, one
# colour a case, each point labelled with its method (exact, backface_lines,
# backface_offset).
#
# gooch runs it as
#   gnuplot -e "points='...'; output='...'; cases='a b'; ncases=2; title_text='...'" plot_bench_lines.gp
# and the defaults below let it run by hand inside a bench output folder.
if (!exists("points")) points = 'bench_line_methods.dat'
if (!exists("output")) output = 'bench_line_methods.png'
if (!exists("ncases")) ncases = 1
if (!exists("cases")) cases = 'case'
if (!exists("title_text")) title_text = 'gooch bench'

set terminal pngcairo size 1500,620 noenhanced font "DejaVu Sans,10"
set output output
set multiplot layout 1,2 title title_text." (silhouette methods: frame time against error from the exact lines' ground truth)"
set grid xtics ytics lc rgb "#dddddd"
set xlabel "median frame time (ms, render + resolve + readback)"
set key top right box opaque
set offsets graph 0.12, graph 0.25, graph 0.12, 0
set yrange [0:*]

set ylabel "line coverage error (missed + extra, over the truth's line pixels)"
plot for [i=0:ncases-1] points index i using 1:2 with points pt 7 ps 1.6 lc i+1 title word(cases, i+1), \
     for [i=0:ncases-1] points index i using 1:2:4 with labels left offset 0.8,0.5 font ",9" tc lt (i+1) notitle

set ylabel "mean FLIP against the ground truth"
plot for [i=0:ncases-1] points index i using 1:3 with points pt 7 ps 1.6 lc i+1 title word(cases, i+1), \
     for [i=0:ncases-1] points index i using 1:3:4 with labels left offset 0.8,0.5 font ",9" tc lt (i+1) notitle
unset multiplot
