# The figures of Baker & King, "Interactive Modelling of Hair with Texture Maps", as image tests.
# Each grows a style from data/styles (made by follicle-make-styles, data/generator/) and renders
# it at 400 × 400 against tests/baselines/<test>.png, each on an X server of its own, and again
# with Marschner shading and self-shadowing against tests/baselines/<test>_marschner.png. Run them
# with `ctest --preset release -L figures`.
#
#   figure                          test                      style (data/styles/...)    surface / view
#   1 simple beard (placement +     fig1_simple_beard         simple-beard               head.off
#     colour maps, no comb)
#   2 comb map and its style        fig2_comb_none            uncombed-beard             head.off
#                                   fig2_comb_swept           swept-beard (same region,  head.off
#                                                             swirled, side-swept comb)
#   4 beard styles on one head      fig4_full_beard           full-beard                 head.off
#                                   fig4_goatee               goatee                     head.off
#                                   fig4_moustache            moustache                  head.off
#                                   fig4_mutton_chops         mutton-chops               head.off
#                                   fig4_chin_strap           chin-strap                 head.off
#   5 parametric volumes            fig5_sphere               sphere-hair                --surface sphere
#                                   fig5_ellipsoid_collision  ellipsoid-long-hair        --surface ellipsoid
#                                     (long hair draped over the exact fitted ellipsoid)
#                                   fig5_cylinder             cylinder-fur               --surface cylinder,
#                                                                                        its default view
#                                                                                        (oblique)
#   6 arbitrary meshes              fig6_torus                torus-fur                  --surface torus, top
#                                   fig6_bunny                bunny-fur (cylindrical     bunny00.off
#                                                             about +Y: distorted on
#                                                             the ears, as in the paper)
#   7 fine detail                   fig7_eyebrows             eyebrows                   head.off, zoom 1.6
#   8 growth over time              fig8_growth_t0/t1/t2      growing-beard              head.off, --time 0/1/2
#
# Fig. 3 is a screenshot of the interactive tool and has no test. The eyebrows are zoomed 1.6
# only: the camera frames the centre of the whole head, so a closer zoom crops the brows.
set(HEAD ${FOLLICLE_MESH_DIR}/head.off)
set(BUNNY ${FOLLICLE_MESH_DIR}/bunny00.off)
set(STYLES ${PROJECT_SOURCE_DIR}/data/styles)

# figure_test(NAME STYLE SURFACE_ARGS... [extra grow args]): follicle-cli grow, rendered.
function(figure_test name style)
  follicle_add_image_test(NAME ${name}
    COMMAND follicle-cli grow ${ARGN} --style ${STYLES}/${style}/style.json
      --render @OUTPUT@ --size 400x400 --quiet
    THRESHOLD 0.15 LABELS figures)
  # The same figure once more with Marschner shading and the hair's shadow on itself from the
  # key light (issue 18): <name>_marschner, beside the Kajiya-Kay baseline it keeps.
  follicle_add_image_test(NAME ${name}_marschner
    COMMAND follicle-cli grow ${ARGN} --style ${STYLES}/${style}/style.json
      --render @OUTPUT@ --size 400x400 --shading marschner --quiet
    THRESHOLD 0.15 LABELS figures)
endfunction()

figure_test(fig1_simple_beard simple-beard --mesh ${HEAD})

figure_test(fig2_comb_none uncombed-beard --mesh ${HEAD})
figure_test(fig2_comb_swept swept-beard --mesh ${HEAD})

figure_test(fig4_full_beard full-beard --mesh ${HEAD})
figure_test(fig4_goatee goatee --mesh ${HEAD})
figure_test(fig4_moustache moustache --mesh ${HEAD})
figure_test(fig4_mutton_chops mutton-chops --mesh ${HEAD})
figure_test(fig4_chin_strap chin-strap --mesh ${HEAD})

figure_test(fig5_sphere sphere-hair --surface sphere)
figure_test(fig5_ellipsoid_collision ellipsoid-long-hair --surface ellipsoid)
figure_test(fig5_cylinder cylinder-fur --surface cylinder)

figure_test(fig6_torus torus-fur --surface torus --view top)
figure_test(fig6_bunny bunny-fur --mesh ${BUNNY})

figure_test(fig7_eyebrows eyebrows --mesh ${HEAD} --view front --zoom 1.6)

figure_test(fig8_growth_t0 growing-beard --mesh ${HEAD} --time 0)
figure_test(fig8_growth_t1 growing-beard --mesh ${HEAD} --time 1)
figure_test(fig8_growth_t2 growing-beard --mesh ${HEAD} --time 2)
