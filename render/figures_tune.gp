# Figures of a tuning folder: convergence (lgsim tune: convergence.csv) and the two PSO algorithms with their
# spread over seeds (lgsim tune --compare-algorithms: algorithm_comparison.csv; the paper's Fig. 8).
# Variables from render/figures.cpp: dir, out, fmt, dir_gp, has_convergence, has_comparison.
set datafile separator ","
set grid lc rgb "#dddddd"
set key top right box opaque
set border lw 1.2
set xlabel "iteration"
set ylabel "fitness"
set logscale y

if (has_convergence) {
  name = "convergence"; load dir_gp."/figures_common.gp"
  set title "PSO convergence: global best and the swarm"
  file = dir."/convergence.csv"
  plot file using "iteration":"mean" with lines lw 1.2 dt 2 lc rgb "#999999" title "swarm mean", \
       file using "iteration":"best" with lines lw 1.2 lc rgb "#66a61e" title "swarm best", \
       file using "iteration":"global_best" with lines lw 2.5 lc rgb "#1b1b1b" title "global best"
  set output
}

if (has_comparison) {
  name = "algorithms"; load dir_gp."/figures_common.gp"
  set title "Standard and improved PSO: global best, mean and +-1 std over seeds (min-max dotted)"
  file = dir."/algorithm_comparison.csv"
  lo(m, s) = (m - s > 0 ? m - s : m * 0.5)
  plot file using "iteration":(lo(column("standard_mean"), column("standard_std"))):(column("standard_mean") + column("standard_std")) \
         with filledcurves fs transparent solid 0.2 noborder lc rgb "#d95f02" title "standard +-1 std", \
       file using "iteration":(lo(column("improved_mean"), column("improved_std"))):(column("improved_mean") + column("improved_std")) \
         with filledcurves fs transparent solid 0.2 noborder lc rgb "#1f78b4" title "improved +-1 std", \
       file using "iteration":"standard_mean" with lines lw 2.5 lc rgb "#d95f02" title "standard mean", \
       file using "iteration":"improved_mean" with lines lw 2.5 lc rgb "#1f78b4" title "improved mean", \
       file using "iteration":"standard_min" with lines lw 1 dt 3 lc rgb "#d95f02" notitle, \
       file using "iteration":"standard_max" with lines lw 1 dt 3 lc rgb "#d95f02" notitle, \
       file using "iteration":"improved_min" with lines lw 1 dt 3 lc rgb "#1f78b4" notitle, \
       file using "iteration":"improved_max" with lines lw 1 dt 3 lc rgb "#1f78b4" notitle
  set output
}
