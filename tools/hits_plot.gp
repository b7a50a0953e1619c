# Fig. 3-1 style plot of launch_scripts/musicworld_eval.sh: gnuplot -e "dir='D'; h=0.8"
set terminal pngcairo size 1000,480 noenhanced
set datafile separator ","
set output dir."/hits.png"
set key outside right
set grid
set xlabel "time (s)"
set ylabel "stick height (m)"
set xrange [0:4]
set yrange [h - 0.12:*]
set title "sounds scheduled 1/15 s ahead: true contacts (lines), sounds per method, cancelled (x)"
lo = h - 0.09
plot dir."/trace.csv" using 1:2 every ::1 with lines lw 1.5 lc rgb "gray30" title "stick tip z", \
     h with lines dt 2 lc rgb "gray60" title "drum head", \
     dir."/hits.csv" using 1:(h) every ::1 with impulses lw 2 lc rgb "black" title "true contact", \
     dir."/raw.csv" using 2:(lo + 0.00) every ::1 with points pt 7 ps 0.8 title "raw", \
     dir."/smooth_velocity.csv" using 2:(lo + 0.02) every ::1 with points pt 7 ps 0.8 title "smooth + velocity", \
     dir."/kalman.csv" using 2:(lo + 0.04) every ::1 with points pt 7 ps 0.8 title "kalman", \
     dir."/kalman_cancel.csv" using 2:($4 == 0 ? lo + 0.06 : 1/0) every ::1 with points pt 7 ps 0.8 title "kalman + cancel", \
     dir."/kalman_cancel.csv" using 2:($4 == 1 ? lo + 0.06 : 1/0) every ::1 with points pt 2 ps 1.2 lc rgb "red" title "cancelled"
