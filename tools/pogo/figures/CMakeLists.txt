# Figures and CSV series shared by `pogo sim`, `pogo sweep` and `pogo report` (gnuplot draws the PNGs).
add_library(pogo_figures STATIC src/plot.cpp src/series_csv.cpp)
target_include_directories(pogo_figures PUBLIC include)
target_link_libraries(pogo_figures PUBLIC pogo_sim)
