# Overlays of the controllers run on one scenario by `lgsim compare` (each run in DIR/<scenario>__<controller>/).
# Writes compare_<scenario>_{speed,slip,brake_torque}.<fmt>.
# Variables from render/figures.cpp: dir, out, fmt, dir_gp, scenario, runs (sub-folder names, space-separated),
# labels (the controllers, same order).
set datafile separator ","
set grid lc rgb "#dddddd"
set key top right box opaque
set border lw 1.2
set xlabel "t [s]"
f(i) = dir."/".word(runs, i)."/timeseries.csv"

name = "compare_".scenario."_speed"; load dir_gp."/figures_common.gp"
set title "Aircraft speed, ".scenario.": controllers overlaid"
set ylabel "v [m/s]"
plot for [i=1:words(runs)] f(i) using "t_s":"v_mps" with lines lw 2 title word(labels, i)
set output

name = "compare_".scenario."_slip"; load dir_gp."/figures_common.gp"
set title "Braked-wheel slip, ".scenario." (band [0.08, 0.12] shaded)"
set ylabel "slip [-]"
set yrange [0:0.5]
plot 0.12 with filledcurves y1=0.08 fs transparent solid 0.2 noborder lc rgb "#2ca02c" title "band", \
     for [i=1:words(runs)] f(i) using "t_s":"slip" with lines lw 1.3 title word(labels, i)
set yrange [*:*]
set output

name = "compare_".scenario."_brake_torque"; load dir_gp."/figures_common.gp"
set title "Brake torque, ".scenario
set ylabel "torque [kN m]"
plot for [i=1:words(runs)] f(i) using "t_s":(column("brake_torque_Nm") / 1e3) with lines lw 1.3 title word(labels, i)
set output
