add_library(rasterpipe_scene STATIC camera_controls.cpp camera_framing.cpp json_animation.cpp json_reader.cpp json_scene.cpp
  model_orientation.cpp primitives.cpp scene_file.cpp)
target_link_libraries(rasterpipe_scene
  PUBLIC rasterpipe_pipeline rasterpipe_io rasterpipe_gltf nlohmann_json::nlohmann_json
  PRIVATE rasterpipe_orientation rasterpipe_animation rasterpipe_image rasterpipe_warnings)
