# glTF 2.0 loading, bad input, large-world precision, golden images of every feature, and the
# differential test against Mesa's llvmpipe (gl_reference/, built when EGL and GLES are found).
rasterpipe_add_unit_test(gltf_tests
  SOURCES test_gltf_loader.cpp test_gltf_errors.cpp test_large_world.cpp test_json_scene_format.cpp test_gltf_mutations.cpp test_gltf_animation.cpp
  LIBS rasterpipe_gltf rasterpipe_scene rasterpipe_pipeline rasterpipe_image rasterpipe_oiio_module_code)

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
    "gltf_large_world_far;large_world_far.gltf"
    "gltf_perspective_floor;perspective_floor.gltf")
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
# The three level-of-detail rules on strongly minified textures (scene/texture.hpp); the
# default is the llvmpipe rule.
rasterpipe_add_golden_test(NAME gltf_minification SCENE scenes/gltf/minification.gltf RENDER_ARGS ${gltf_small})
rasterpipe_add_golden_test(NAME gltf_minification_quad_lod SCENE scenes/gltf/minification.gltf
  RENDER_ARGS ${gltf_small} --texture-lod quad)
rasterpipe_add_golden_test(NAME gltf_minification_pixel_lod SCENE scenes/gltf/minification.gltf
  RENDER_ARGS ${gltf_small} --texture-lod pixel)
rasterpipe_add_golden_test(NAME gltf_blender_like SCENE scenes/gltf/blender_like.glb RENDER_ARGS ${gltf_small})
rasterpipe_add_golden_test(NAME gltf_auto_camera SCENE scenes/gltf/blender_like.glb RENDER_ARGS ${gltf_small} --scene 1)
rasterpipe_add_golden_test(NAME json_gltf_include SCENE scenes/gltf/gltf_include.json)
rasterpipe_add_golden_test(NAME json_handedness_left SCENE scenes/json/handedness_left.json)
rasterpipe_add_golden_test(NAME gltf_large_world_float SCENE scenes/gltf/large_world_far.gltf
  RENDER_ARGS ${gltf_small} --precision float)

# The differential test against Mesa's llvmpipe (tests/gltf/gl_reference/, drawing with the
# top-level gl_reference/ library): built when the EGL and OpenGL ES 3 development files are
# found (Debian: libegl-dev, libgles-dev, with Mesa's libegl-mesa0 and libgl1-mesa-dri at run
# time); otherwise one test says it is skipped.
# Each entry: name; scene file; camera (or empty). Every entry renders exactly as
# `rasterpipe render --samples 1` does by default (the llvmpipe texture LOD rule). Measured at 160×120 (docs/scene-format.md, "Agreement with OpenGL"): 100 % for
# every entry; with `--texture-lod pixel`, the specification's per-pixel formula, mipmapped
# minification parts (perspective_floor 92.5 %, minification 94.3 %), which is why it is not
# the default. Lit scenes (hierarchy, lights, large_world_*) are not in the list:
# gl_reference draws every material unlit.
set(gltf_differential_scenes
  "unlit;unlit.gltf;"
  "primitive_modes;primitive_modes.gltf;"
  "texture_transform;texture_transform.gltf;"
  "sampler_wrap;sampler_wrap.gltf;"
  "sampler_filters;sampler_filters.gltf;"
  "component_types;component_types.gltf;"
  "sparse;sparse.gltf;"
  "alpha_modes;alpha_modes.gltf;"
  "camera_perspective;cameras.gltf;perspective"
  "camera_orthographic;cameras.gltf;orthographic"
  "camera_infinite;cameras.gltf;infinite"
  "perspective_floor;perspective_floor.gltf;"
  "minification;minification.gltf;")
if(TARGET rasterpipe_gl_reference)
  add_executable(gl_reference gl_reference/gl_reference.cpp)
  target_link_libraries(gl_reference PRIVATE rasterpipe_gl_reference rasterpipe_gltf rasterpipe_image
    rasterpipe_oiio_module_code rasterpipe_warnings)
  file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/llvmpipe)
  set(index 0)
  list(LENGTH gltf_differential_scenes n)
  while(index LESS n)
    list(SUBLIST gltf_differential_scenes ${index} 3 entry)
    list(GET entry 0 name)
    list(GET entry 1 file)
    list(GET entry 2 camera)
    set(camera_define)
    if(NOT camera STREQUAL "")
      set(camera_define -DCAMERA=${camera})
    endif()
    add_test(NAME gltf.llvmpipe.${name}
      COMMAND ${CMAKE_COMMAND} -DRASTERPIPE=$<TARGET_FILE:rasterpipe> -DGL_REFERENCE=$<TARGET_FILE:gl_reference>
              -DSCENE=${PROJECT_SOURCE_DIR}/scenes/gltf/${file} -DOUTPUT=${PROJECT_BINARY_DIR}/llvmpipe/${name}
              ${camera_define} -P ${CMAKE_CURRENT_SOURCE_DIR}/gl_reference/differential-test.cmake)
    set_tests_properties(gltf.llvmpipe.${name} PROPERTIES LABELS "differential")
    math(EXPR index "${index} + 3")
  endwhile()
else()
  add_test(NAME gltf.llvmpipe.skipped
    COMMAND sh -c "echo 'skipped: EGL and OpenGL ES 3 development files (libegl-dev, libgles-dev) not found, so the llvmpipe differential test is not built'; exit 77")
  set_tests_properties(gltf.llvmpipe.skipped PROPERTIES SKIP_RETURN_CODE 77 LABELS "differential")
endif()

# docs/scene.schema.json against the loader: every scene the project ships is valid, and
# scenes the loader rejects are invalid (tools/check-scene-schema, standard-library Python).
find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_FOUND)
  file(GLOB gltf_valid_scenes ${PROJECT_SOURCE_DIR}/scenes/*.json ${PROJECT_SOURCE_DIR}/scenes/json/*.json ${PROJECT_SOURCE_DIR}/scenes/gltf/*.json
    ${PROJECT_SOURCE_DIR}/scenes/tests/*.json ${PROJECT_SOURCE_DIR}/scenes/animation/*.json)
  file(GLOB gltf_invalid_scenes ${CMAKE_CURRENT_SOURCE_DIR}/invalid_scenes/*.json)
  add_test(NAME gltf.scene_schema.valid
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/check-scene-schema
            ${PROJECT_SOURCE_DIR}/docs/scene.schema.json ${gltf_valid_scenes})
  add_test(NAME gltf.scene_schema.invalid
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/check-scene-schema --invalid
            ${PROJECT_SOURCE_DIR}/docs/scene.schema.json ${gltf_invalid_scenes})
  set_tests_properties(gltf.scene_schema.valid gltf.scene_schema.invalid PROPERTIES LABELS cli)
endif()
# The loader rejects the same scenes, with exit code 2 and nothing written.
file(GLOB gltf_bad_inputs ${PROJECT_SOURCE_DIR}/scenes/gltf/bad/* ${CMAKE_CURRENT_SOURCE_DIR}/invalid_scenes/*.json)
foreach(bad IN LISTS gltf_bad_inputs)
  get_filename_component(bad_name ${bad} NAME)
  add_test(NAME gltf.exit_code_2.${bad_name}
    COMMAND sh -c "out=\"$2/gltf-bad-$3.png\"; rm -f \"$out\"; \"$0\" render \"$1\" -o \"$out\"; rc=$?; [ $rc -eq 2 ] && [ ! -e \"$out\" ] || { echo \"expected exit code 2 and no output, got $rc\"; exit 1; }"
            $<TARGET_FILE:rasterpipe> ${bad} ${PROJECT_BINARY_DIR} ${bad_name})
  set_tests_properties(gltf.exit_code_2.${bad_name} PROPERTIES LABELS cli)
endforeach()

# Picture against picture through the command line (tests/gltf/compare-renders.cmake).
function(gltf_compare_renders name a b expect)
  cmake_parse_arguments(ARG "" "" "RENDER_ARGS;COMPARE_ARGS" ${ARGN})
  file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/compare-renders)
  add_test(NAME gltf.compare.${name}
    COMMAND ${CMAKE_COMMAND} -DRASTERPIPE=$<TARGET_FILE:rasterpipe> -DA=${PROJECT_SOURCE_DIR}/${a} -DB=${PROJECT_SOURCE_DIR}/${b}
            -DOUTPUT=${PROJECT_BINARY_DIR}/compare-renders/${name} -DEXPECT=${expect}
            "-DRENDER_ARGS=${ARG_RENDER_ARGS}" "-DCOMPARE_ARGS=${ARG_COMPARE_ARGS}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/compare-renders.cmake)
  set_tests_properties(gltf.compare.${name} PROPERTIES LABELS golden)
endfunction()
# The issue's large-world criterion: 1e7 from the origin, at most 0.1 % of pixels differ
# (by more than one 8-bit step) from the same scene at the origin; in float they must not.
gltf_compare_renders(large_world_double scenes/gltf/large_world_origin.gltf scenes/gltf/large_world_far.gltf same
  RENDER_ARGS --width 160 --height 120 --samples 1
  COMPARE_ARGS --fail 0.004 --failpercent 0.1 --warn 0.004 --warnpercent 0.1)
gltf_compare_renders(large_world_float_jitters scenes/gltf/large_world_origin.gltf scenes/gltf/large_world_far.gltf different
  RENDER_ARGS --width 160 --height 120 --samples 1 --precision float
  COMPARE_ARGS --fail 0.004 --failpercent 5 --warn 0.004 --warnpercent 5)
# A left-handed scene renders as its mirrored right-handed twin (one 8-bit step of rounding
# on at most 0.1 % of pixels: the twin's rotations are written, not mirrored).
gltf_compare_renders(handedness_twins scenes/json/handedness_left.json scenes/json/handedness_right.json same
  COMPARE_ARGS --fail 0.004 --failpercent 0 --warn 0.004 --warnpercent 0.1)
