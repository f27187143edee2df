# Lit shading against formulas computed independently: the metallic-roughness BRDF (glTF 2.0
# Appendix B), KHR_lights_punctual's falloff and cone, image-based lighting, normal maps,
# emission, tone mapping (docs/shading.md).
rasterpipe_add_unit_test(shading_tests
  SOURCES test_analytic_shading.cpp test_lights_and_environment.cpp test_tone_mapping.cpp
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
