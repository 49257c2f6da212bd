# Layer 5, render: plots drawn by gnuplot scripts in this folder (render/*.gp), called by `lgsim plot`.
add_library(lgsim_render STATIC
  plots.cpp
)
lgsim_layer(lgsim_render)
target_link_libraries(lgsim_render PUBLIC lgsim_laws)
