# Plots are drawn by gnuplot scripts in this folder (render/*.gp), called by `lgsim plot`.
target_sources(lgsim_core PRIVATE
  plots.cpp
)
