# The example styles in data/styles are made by this program from regions defined on the
# prepared head (libcgal-demo's head.off), in (u, v) for the parametric surfaces, and on the bunny:
# `follicle-make-styles HEAD.off OUTPUT_DIR [BUNNY.off]`.
add_executable(follicle-make-styles generator/make_example_styles.cpp)
target_link_libraries(follicle-make-styles PRIVATE Follicle::hair follicle_warnings)

# The talking head of issue 20: frames of head.off with its jaw opening and closing and the head
# turning, for `follicle-cli grow --frames`, and with VTK shapes.vtp (those frames as displacement
# arrays, for blend shapes; linked in the top CMakeLists.txt, once VTK is found), made at test
# time, never committed:
# `follicle-make-talking-head HEAD.off OUTPUT_DIR [FRAMES]`.
add_executable(follicle-make-talking-head generator/make_talking_head.cpp)
target_link_libraries(follicle-make-talking-head PRIVATE Follicle::hair follicle_warnings)
