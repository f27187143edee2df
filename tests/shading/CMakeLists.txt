# Lit shading against formulas computed independently: the metallic-roughness BRDF (glTF 2.0
# Appendix B), KHR_lights_punctual's falloff and cone, image-based lighting, normal maps,
# emission, tone mapping (docs/shading.md).
rasterpipe_add_unit_test(shading_tests
  SOURCES test_analytic_shading.cpp test_lights_and_environment.cpp test_tone_mapping.cpp test_debug_views.cpp
  LIBS rasterpipe_scene rasterpipe_pipeline rasterpipe_image)

# Golden images of the lit glTF scenes of tools/make-lit-test-scenes (scenes/gltf/lit/):
# 160×120, one sample (no coverage sums), so every test is an exact match (the defaults).
set(lit_small --width 160 --height 120 --samples 1)
rasterpipe_add_golden_test(NAME lit_spheres_directional SCENE scenes/gltf/lit/lit_spheres.gltf RENDER_ARGS ${lit_small})
rasterpipe_add_golden_test(NAME lit_spheres_studio SCENE scenes/gltf/lit/lit_spheres.gltf RENDER_ARGS ${lit_small} --lights default)
rasterpipe_add_golden_test(NAME lit_textured SCENE scenes/gltf/lit/lit_textured.gltf RENDER_ARGS ${lit_small})
rasterpipe_add_golden_test(NAME lit_lights SCENE scenes/gltf/lit/lit_lights.gltf RENDER_ARGS ${lit_small})
rasterpipe_add_golden_test(NAME lit_lights_lambert SCENE scenes/gltf/lit/lit_lights.gltf RENDER_ARGS ${lit_small} --shader lambert)
rasterpipe_add_golden_test(NAME lit_spheres_pbr_neutral SCENE scenes/gltf/lit/lit_spheres.gltf
  RENDER_ARGS ${lit_small} --lights default --tone-mapping pbr-neutral --exposure 1)
rasterpipe_add_golden_test(NAME lit_spheres_aces SCENE scenes/gltf/lit/lit_spheres.gltf
  RENDER_ARGS ${lit_small} --lights default --tone-mapping aces --exposure 1)
rasterpipe_add_golden_test(NAME lit_spheres_agx SCENE scenes/gltf/lit/lit_spheres.gltf
  RENDER_ARGS ${lit_small} --lights default --tone-mapping agx --exposure 1)

# Every other shader and debug view of --shader (docs/shading.md), on scenes that show what
# each is for: the classic models on the lit spheres and lights, normals and UVs on the
# normal-mapped textured scene, overdraw, depth and the wireframe (the clipper's new edges) on
# the room the clipper cuts by every plane, the clipped view on the lights' floor (cut by the
# near plane), mip levels on the minified textures, facing on the double-sided glTF.
rasterpipe_add_golden_test(NAME shader_flat SCENE scenes/gltf/lit/lit_spheres.gltf RENDER_ARGS ${lit_small} --shader flat)
rasterpipe_add_golden_test(NAME shader_gouraud SCENE scenes/gltf/lit/lit_spheres.gltf RENDER_ARGS ${lit_small} --shader gouraud)
rasterpipe_add_golden_test(NAME shader_blinn_phong SCENE scenes/gltf/lit/lit_lights.gltf RENDER_ARGS ${lit_small} --shader blinn-phong)
rasterpipe_add_golden_test(NAME view_normals SCENE scenes/gltf/lit/lit_textured.gltf RENDER_ARGS ${lit_small} --shader normals)
rasterpipe_add_golden_test(NAME view_uv SCENE scenes/gltf/lit/lit_textured.gltf RENDER_ARGS ${lit_small} --shader uv)
rasterpipe_add_golden_test(NAME view_depth SCENE scenes/foundation/room-clipped-by-every-plane.json RENDER_ARGS --shader depth)
rasterpipe_add_golden_test(NAME view_wireframe SCENE scenes/foundation/room-clipped-by-every-plane.json RENDER_ARGS --shader wireframe)
rasterpipe_add_golden_test(NAME view_overdraw SCENE scenes/foundation/room-clipped-by-every-plane.json RENDER_ARGS --shader overdraw)
rasterpipe_add_golden_test(NAME view_clipped SCENE scenes/gltf/lit/lit_lights.gltf RENDER_ARGS ${lit_small} --shader clipped)
rasterpipe_add_golden_test(NAME view_mip_level SCENE scenes/gltf/minification.gltf RENDER_ARGS ${lit_small} --shader mip-level)
rasterpipe_add_golden_test(NAME view_facing SCENE scenes/gltf/double_sided.gltf RENDER_ARGS ${lit_small} --shader facing)
