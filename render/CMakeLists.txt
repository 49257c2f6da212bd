# Plots are drawn by gnuplot scripts in this folder (render/*.gp), called by `lgsim plot`.
