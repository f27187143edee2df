# Lit shading against formulas computed independently: the metallic-roughness BRDF (glTF 2.0
# Appendix B), KHR_lights_punctual's falloff and cone, image-based lighting, normal maps,
# emission, tone mapping (docs/shading.md).
rasterpipe_add_unit_test(shading_tests
  SOURCES test_analytic_shading.cpp test_lights_and_environment.cpp test_tone_mapping.cpp
  LIBS rasterpipe_scene rasterpipe_pipeline rasterpipe_image)
