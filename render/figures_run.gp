# The figures of one run folder (lgsim run / lgsim plot), each as DIR/<name>.png or .svg:
#   mu_slip (paper Fig. 3), speeds (Fig. 11), slip (Fig. 12), brake_torque (Fig. 13), gear_loads,
#   and, for the multibody model, struts_pitch.
# Called by render/figures.cpp as gnuplot -e "dir=...; out=...; fmt=...; ..." render/figures_run.gp with
#   dir       the run folder (timeseries.csv)
#   r_main    the braked wheel's rolling radius [m] (summary.json drawing.wheel_radius_main_m)
#   switches  the times of the runway switches [s], space-separated (where the `runway` column changes)
#   switch_labels  "dry>wet" ... one word per switch
#   has_mb    1 when the multibody columns are present
#   dryB dryC dryD wetB ... iceD  the named conditions' coefficients (gear_dynamics/pacejka.cpp)
#   tabledir  optional: also write the plotted speed table there (gnuplot `set table`, read by the tests)
set datafile separator ","
file = dir."/timeseries.csv"
set grid lc rgb "#dddddd"
set key top right box opaque
set border lw 1.2

# Runway switches as dashed vertical lines, labelled.
mark_switches = "do for [i=1:words(switches)] { set arrow i from first word(switches,i)+0, graph 0 to first word(switches,i)+0, graph 1 nohead dt 2 lw 1.5 lc rgb '#555555' front; set label i word(switch_labels,i) at first word(switches,i)+0, graph 0.97 offset 0.5,0 left font ',10' front }"
clear_switches = "unset arrow; unset label"

# --- Figure 3: mu-slip of the three runways, peaks marked --------------------------------------------
name = "mu_slip"; load dir_gp."/figures_common.gp"
mu(s, B, C, D) = D * sin(C * atan(B * s))
peak(B, C) = tan(pi / (2.0 * C)) / B
set title "Tire-runway friction mu(slip) (Pacejka; peaks marked)"
set xlabel "slip [-]"
set ylabel "mu [-]"
set xrange [0:1]
set yrange [0:0.9]
set samples 400
set label 101 sprintf("dry peak %.3f at %.3f", dryD, peak(dryB,dryC)) at peak(dryB,dryC), dryD offset 1,0.8 font ",10"
set label 102 sprintf("wet peak %.3f at %.3f", wetD, peak(wetB,wetC)) at peak(wetB,wetC), wetD offset 1,0.8 font ",10"
set label 103 sprintf("ice peak %.3f at %.3f", iceD, peak(iceB,iceC)) at peak(iceB,iceC), iceD offset 1,0.8 font ",10"
set key top right
plot mu(x, dryB, dryC, dryD) lw 2.5 lc rgb "#d95f02" title "dry", \
     mu(x, wetB, wetC, wetD) lw 2.5 lc rgb "#1f78b4" title "wet", \
     mu(x, iceB, iceC, iceD) lw 2.5 lc rgb "#7fbfdf" title "ice", \
     "+" using (peak(dryB,dryC)):(dryD) every ::0::0 with points pt 7 ps 1.6 lc rgb "#d95f02" notitle, \
     "+" using (peak(wetB,wetC)):(wetD) every ::0::0 with points pt 7 ps 1.6 lc rgb "#1f78b4" notitle, \
     "+" using (peak(iceB,iceC)):(iceD) every ::0::0 with points pt 7 ps 1.6 lc rgb "#7fbfdf" notitle
unset label
set xrange [*:*]
set yrange [*:*]
set key top right
set output

# --- Figure 11: aircraft speed and wheel speed (omega r), both in m/s ---------------------------------
name = "speeds"; load dir_gp."/figures_common.gp"
set title "Aircraft speed and braked-wheel speed (omega r)"
set xlabel "t [s]"
set ylabel "speed [m/s]"
set yrange [0:*]
@mark_switches
plot file using "t_s":"v_mps" with lines lw 2.5 lc rgb "#1b1b1b" title "aircraft v", \
     file using "t_s":(column("wheel_omega_radps") * r_main) with lines lw 1.5 lc rgb "#e7298a" title "wheel omega r"
@clear_switches
set output
if (exists("tabledir")) {
  set table tabledir."/speeds.tab"
  plot file using "t_s":"v_mps" with lines, file using "t_s":(column("wheel_omega_radps") * r_main) with lines
  unset table
}
set yrange [*:*]

# --- Figure 12: slip, the paper's band shaded, runway switches marked ---------------------------------
name = "slip"; load dir_gp."/figures_common.gp"
set title "Braked-wheel slip (band [0.08, 0.12] shaded, runway switches dashed)"
set ylabel "slip [-]"
set yrange [0:0.5]
@mark_switches
plot 0.12 with filledcurves y1=0.08 fs transparent solid 0.25 noborder lc rgb "#2ca02c" title "band [0.08, 0.12]", \
     file using "t_s":"slip" with lines lw 1.5 lc rgb "#1f77b4" title "slip"
@clear_switches
set yrange [*:*]
set output

# --- Figure 13: brake torque ------------------------------------------------------------------------------
name = "brake_torque"; load dir_gp."/figures_common.gp"
set title "Brake torque on the braked wheel"
set ylabel "torque [kN m]"
@mark_switches
plot file using "t_s":(column("brake_torque_Nm") / 1e3) with lines lw 1.8 lc rgb "#d62728" title "brake torque"
@clear_switches
set output

# --- Gear loads (the quasi-static curve of Eqs. 2-3 is not drawn: render/README.md says why) ----------
name = "gear_loads"; load dir_gp."/figures_common.gp"
set title "Vertical gear loads"
set ylabel "F_z [kN]"
@mark_switches
plot file using "t_s":(column("Fz_main_N") / 1e3) with lines lw 2 lc rgb "#1b9e77" title "main (per braked wheel)", \
     file using "t_s":(column("Fz_nose_N") / 1e3) with lines lw 2 lc rgb "#7570b3" title "nose"
@clear_switches
set output

# --- Multibody: strut strokes and pitch -----------------------------------------------------------------
if (has_mb) {
  name = "struts_pitch"; load dir_gp."/figures_common.gp"
  set title "Strut strokes and fuselage pitch (multibody model)"
  set ylabel "stroke [mm]"
  set y2label "pitch [deg]"
  set y2tics
  set ytics nomirror
  @mark_switches
  plot file using "t_s":(column("strut_stroke_main_m") * 1e3) with lines lw 2 lc rgb "#1b9e77" title "main stroke", \
       file using "t_s":(column("strut_stroke_nose_m") * 1e3) with lines lw 2 lc rgb "#7570b3" title "nose stroke", \
       file using "t_s":"pitch_deg" axes x1y2 with lines lw 2 dt 3 lc rgb "#e6ab02" title "pitch (right axis)"
  @clear_switches
  unset y2tics
  unset y2label
  set ytics mirror
  set output
}
