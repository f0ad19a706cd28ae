# Post-processing: links the run-file library only, never the engine.
add_library(pendular_post STATIC stage_series.cpp peak.cpp mohr_coulomb.cpp scene_text.cpp
                                 run_summary.cpp tables.cpp campaign.cpp swcc.cpp
                                 accuracy.cpp)
target_include_directories(pendular_post PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(pendular_post PUBLIC pendular_runfile)

add_executable(pendular-post main.cpp)
target_link_libraries(pendular-post PRIVATE pendular_post pendular_build_info CLI11::CLI11)
