# Shared by render/figures_*.gp: the terminal of one figure. Called with `load`, after `name` is set.
# Variables from the caller (render/figures.cpp): fmt ('png' or 'svg'), out (the folder written to).
if (fmt eq "svg") {
  set terminal svg size 960,520 dynamic font "DejaVu Sans,13" noenhanced background rgb "white"
} else {
  set terminal pngcairo size 960,520 font "DejaVu Sans,12" noenhanced
}
set output out."/".name.".".fmt
