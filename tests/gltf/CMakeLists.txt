# glTF 2.0 loading, bad input, large-world precision, golden images of every feature, and the
# differential test against Mesa's llvmpipe (gl_reference/, built when EGL and GLES are found).
rasterpipe_add_unit_test(gltf_tests
  SOURCES test_gltf_loader.cpp test_gltf_errors.cpp test_large_world.cpp
  LIBS rasterpipe_gltf rasterpipe_pipeline rasterpipe_image)

# One golden test per feature; 160×120, one sample: pixel-centre sampling, no coverage sums,
# so every test is an exact match (the defaults).
set(gltf_small --width 160 --height 120 --samples 1)
foreach(pair
    "gltf_primitive_modes;primitive_modes.gltf"
    "gltf_component_types;component_types.gltf"
    "gltf_sparse;sparse.gltf"
    "gltf_sampler_wrap;sampler_wrap.gltf"
    "gltf_sampler_filters;sampler_filters.gltf"
    "gltf_alpha_modes;alpha_modes.gltf"
    "gltf_double_sided;double_sided.gltf"
    "gltf_hierarchy;hierarchy.gltf"
    "gltf_unlit;unlit.gltf"
    "gltf_unlit_glb;unlit.glb"
    "gltf_texture_transform;texture_transform.gltf"
    "gltf_external_files;external_files.gltf"
    "gltf_missing_texture;missing_texture.gltf"
    "gltf_lights;lights.gltf"
    "gltf_large_world_far;large_world_far.gltf")
  list(GET pair 0 name)
  list(GET pair 1 file)
  rasterpipe_add_golden_test(NAME ${name} SCENE scenes/gltf/${file} RENDER_ARGS ${gltf_small})
endforeach()
rasterpipe_add_golden_test(NAME gltf_camera_perspective SCENE scenes/gltf/cameras.gltf
  RENDER_ARGS ${gltf_small} --camera perspective)
rasterpipe_add_golden_test(NAME gltf_camera_orthographic SCENE scenes/gltf/cameras.gltf
  RENDER_ARGS ${gltf_small} --camera orthographic)
rasterpipe_add_golden_test(NAME gltf_camera_infinite SCENE scenes/gltf/cameras.gltf
  RENDER_ARGS ${gltf_small} --camera 2)
rasterpipe_add_golden_test(NAME gltf_sampler_filters_large SCENE scenes/gltf/sampler_filters.gltf
  RENDER_ARGS --width 320 --height 240 --samples 1)
rasterpipe_add_golden_test(NAME gltf_large_world_float SCENE scenes/gltf/large_world_far.gltf
  RENDER_ARGS ${gltf_small} --precision float)
