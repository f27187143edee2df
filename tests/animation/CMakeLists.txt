# Animation (issue 12): curves, arc length and easing.
rasterpipe_add_unit_test(animation_tests
  SOURCES
    test_position_curve.cpp
    test_arc_length.cpp
    test_easing.cpp
    test_keyframe_sampler.cpp
    test_frame_plan.cpp
    test_json_tracks.cpp
  LIBS rasterpipe_animation rasterpipe_scene)

# Golden frames of the demonstration scenes (scenes/animation/, tools/make-animation-scenes),
# each at a time inside its animation.
set(anim_small --width 160 --height 120 --samples 1)
rasterpipe_add_golden_test(NAME anim_skin_t0_5 SCENE scenes/animation/skin.gltf RENDER_ARGS ${anim_small} --time 0.5)
rasterpipe_add_golden_test(NAME anim_morph_t1_5 SCENE scenes/animation/morph.gltf RENDER_ARGS ${anim_small} --time 1.5)
rasterpipe_add_golden_test(NAME anim_cubic_spline_t0_5 SCENE scenes/animation/cubic_spline.gltf RENDER_ARGS ${anim_small} --time 0.5)
rasterpipe_add_golden_test(NAME anim_gimbal_lock_epsilon SCENE scenes/animation/gimbal_lock_epsilon.json)
rasterpipe_add_golden_test(NAME anim_gimbal_lock_paths_t1 SCENE scenes/animation/gimbal_lock_paths.json RENDER_ARGS --time 1)
rasterpipe_add_golden_test(NAME anim_flythrough_t2 SCENE scenes/animation/flythrough.json RENDER_ARGS --width 240 --height 135 --time 2)

# animate: shards from every source render exactly the single-process frames.
add_test(NAME cli.animate_shards COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/animate_shards.sh
  $<TARGET_FILE:rasterpipe> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.animate_shards PROPERTIES LABELS cli)
add_test(NAME cli.drift_command COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/drift_command.sh $<TARGET_FILE:rasterpipe>)
set_tests_properties(cli.drift_command PROPERTIES LABELS cli)
# A real single-node Slurm cluster on loopback (munged, slurmctld, slurmd started by the
# script, in a temporary folder) runs a 4-task job array; skipped (77) only when the daemons
# cannot run here, with the reason.
add_test(NAME cli.slurm_array COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_array.sh
  $<TARGET_FILE:rasterpipe> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.slurm_array PROPERTIES LABELS "cli;slurm" SKIP_RETURN_CODE 77 TIMEOUT 420 RUN_SERIAL TRUE)
