# Plots of a balance experiment (launch_scripts/balance_experiment.sh): gnuplot -e "dir='D'; ..."
set terminal pngcairo size 900,420 noenhanced
set datafile commentschars "#"
set key outside right
set grid
set xlabel "step"
set arrow from start, graph 0 to start, graph 1 nohead dt 2 lc rgb "gray40"
if (withload) set object 1 rect from lf, graph 0 to lu, graph 1 fc rgb "#f0e0e0" fs solid 0.5 noborder behind
set output dir."/objects.png"
set ylabel "objects"
set title "objects per node (dashed: rule on; shaded: outside load on node 1)"
plot for [k=1:3] dir."/series.dat" using 1:(column(1+k)) with steps lw 2 title sprintf("node %d", k)
set output dir."/iter.png"
set ylabel "T = work x speed factor (ms)"
set title "the balancer's iteration time T per node"
plot for [k=1:3] dir."/series.dat" using 1:(column(4+k)) with lines lw 2 title sprintf("node %d", k)
