# render/: library pendular_render + executable pendular-render (headless PNG figures).
# Links VTK rendering, OSMesa, the run-file library (pendular_runfile) and CLI11; never the
# engine or OpenMP physics.

find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonColor FiltersCore FiltersSources
  RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation
  RenderingContext2D RenderingContextOpenGL2 ChartsCore IOImage)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
if(NOT TARGET CLI11::CLI11)
  find_package(CLI11 REQUIRED)
endif()

add_library(pendular_render STATIC
  headless/osmesa_window.cpp
  png_output.cpp
  runfile_reader.cpp
  csv_table.cpp
  quantity_labels.cpp
  colours.cpp
  ticks.cpp
  camera_presets.cpp
  network_scene.cpp
  chart_figure.cpp
  figure_curves.cpp
  stage_choice.cpp
  figure_table.cpp
  figure_mohr.cpp
)
target_include_directories(pendular_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# Order matters: libOSMesa must be a direct dependency of every executable, ahead of VTK,
# so that it precedes the libOpenGL/libGL that VTK pulls in and plain GL 1.1 symbols
# resolve to OSMesa (see headless/osmesa_window.cpp). --no-as-needed (scoped by
# push/pop-state) keeps it in DT_NEEDED whatever the toolchain's default.
target_link_libraries(pendular_render PUBLIC
  "-Wl,--push-state,--no-as-needed" PkgConfig::OSMESA "-Wl,--pop-state"
  ${VTK_LIBRARIES} pendular_runfile)
# Executables answer GLEW's GLX calls themselves (headless/osmesa_window.cpp): export the
# definitions so that libGLEW finds them before libGLX's.
target_link_options(pendular_render INTERFACE
  "LINKER:--export-dynamic-symbol=glXGetProcAddressARB"
  "LINKER:--export-dynamic-symbol=glXQueryVersion"
  "LINKER:--export-dynamic-symbol=glXGetClientString")
# Registers VTK's OpenGL object factories; without it VTK renders nothing, silently.
vtk_module_autoinit(TARGETS pendular_render MODULES ${VTK_LIBRARIES})

add_executable(pendular-render
  cli/main.cpp
  cli/figure_output.cpp
  cli/cmd_network.cpp
  cli/cmd_curves.cpp
  cli/cmd_table.cpp
  cli/cmd_mohr.cpp
)
target_link_libraries(pendular-render PRIVATE pendular_render pendular_build_info CLI11::CLI11)
