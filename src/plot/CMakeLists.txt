# Figures (Cairo: SVG, PNG, PDF) and the self-contained HTML viewer of Sentinel results.
add_library(sentinel_plot STATIC
  result_view.cpp
  painter.cpp
  maps.cpp
  charts.cpp
  contour.cpp
  feasibility_figure.cpp
  render.cpp
  viewer.cpp
)
target_link_libraries(sentinel_plot PUBLIC sentinel_core PkgConfig::CAIRO)
target_precompile_headers(sentinel_plot PRIVATE ${SENTINEL_COMMON_PCH} <cairo.h>)
# The module's own headers are included as "plot/...".
target_include_directories(sentinel_plot PRIVATE ${PROJECT_SOURCE_DIR}/src)
