# Image tests of the path tracer (libhair/src/render): a lit swatch, path traced without VTK,
# compared through follicle_add_image_test (tests/vtk) with baselines that were looked at.
add_executable(follicle_path_trace_swatch path_trace_swatch.cpp)
target_link_libraries(follicle_path_trace_swatch PRIVATE Follicle::hair_render follicle_warnings)

# Blond scatters light through many fibres: it needs more samples to show more than sparks.
follicle_add_image_test(NAME render_path_swatch_melanin
  COMMAND follicle_path_trace_swatch @OUTPUT@ melanin 32 THRESHOLD 0.15 LABELS render)
follicle_add_image_test(NAME render_path_swatch_blond
  COMMAND follicle_path_trace_swatch @OUTPUT@ blond 64 THRESHOLD 0.15 LABELS render)
# vtkImageDifference forgives differences of up to 16 levels and two-pixel shifts: in dark,
# noisy hair it cannot tell brown from blond (error 0). That melanin darkens and tints is checked
# on numbers instead (PathTracer.MelaninDarkensAndReddens in hair_tests).
