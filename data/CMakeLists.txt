# The example styles in data/styles are made by this program from regions defined on the
# prepared head (libcgal-demo's head.off), in (u, v) for the parametric surfaces, and on the bunny:
# `follicle-make-styles HEAD.off OUTPUT_DIR [BUNNY.off]`.
add_executable(follicle-make-styles generator/make_example_styles.cpp)
target_link_libraries(follicle-make-styles PRIVATE Follicle::hair follicle_warnings)
