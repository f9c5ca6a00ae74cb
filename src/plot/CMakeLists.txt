# Figures and the HTML viewer (stub: being written).
add_library(sentinel_plot STATIC plot_stub.cpp)
target_link_libraries(sentinel_plot PUBLIC sentinel_core PkgConfig::CAIRO)
