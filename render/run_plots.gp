# Plots of one lgsim run: speed and distance, slip with the paper's band, brake pressure, gear loads.
# Called by `lgsim plot DIR` as: gnuplot -e "dir='DIR'" render/run_plots.gp ; writes DIR/plots.png.
set datafile separator ","
set terminal pngcairo size 1400,1000 font "DejaVu Sans,11" noenhanced
set output dir."/plots.png.tmp"
file = dir."/timeseries.csv"
set multiplot layout 2,2 title "lgsim run: ".dir
set grid
set xlabel "t [s]"

set title "Ground speed and distance"
set ylabel "v [m/s]"
set y2label "x [m]"
set y2tics
plot file using "t_s":"v_mps" with lines lw 2 title "v", \
     file using "t_s":"x_m" axes x1y2 with lines lw 2 title "x"
unset y2tics
unset y2label

set title "Braked-wheel slip (band [0.08, 0.12] shaded)"
set ylabel "slip [-]"
set yrange [0:*]
plot 0.12 with filledcurves y1=0.08 fs transparent solid 0.2 lc rgb "#2ca02c" title "band", \
     file using "t_s":"slip" with lines lw 1.5 lc rgb "#1f77b4" title "slip"
set yrange [*:*]

set title "Brake pressure"
set ylabel "P [MPa]"
plot file using "t_s":(column("command_pressure_Pa")/1e6) with steps lw 1 lc rgb "#aaaaaa" title "command", \
     file using "t_s":(column("brake_pressure_Pa")/1e6) with lines lw 2 lc rgb "#d62728" title "actuator"

set title "Vertical gear loads"
set ylabel "F_z [kN]"
plot file using "t_s":(column("Fz_main_N")/1e3) with lines lw 2 title "main (per wheel)", \
     file using "t_s":(column("Fz_nose_N")/1e3) with lines lw 2 title "nose"
unset multiplot
set output
system("mv '".dir."/plots.png.tmp' '".dir."/plots.png'")
