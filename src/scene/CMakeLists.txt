add_library(rasterpipe_scene STATIC json_reader.cpp json_scene.cpp primitives.cpp scene_file.cpp)
target_link_libraries(rasterpipe_scene
  PUBLIC rasterpipe_pipeline rasterpipe_io rasterpipe_gltf nlohmann_json::nlohmann_json
  PRIVATE rasterpipe_orientation rasterpipe_image rasterpipe_warnings)
