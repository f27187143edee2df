# glTF 2.0 through tinygltf (a Debian shared library) with images decoded by OpenImageIO in
# the OpenImageIO module (src/oiio), loaded only when a file has images.
add_library(rasterpipe_gltf STATIC
  gltf_accessor.cpp
  gltf_animation.cpp
  gltf_animator.cpp
  gltf_deformation.cpp
  gltf_document_checks.cpp
  gltf_geometry.cpp
  gltf_images.cpp
  gltf_materials.cpp
  gltf_node_transform.cpp
  gltf_scene.cpp
  gltf_source.cpp)
target_link_libraries(rasterpipe_gltf
  PUBLIC rasterpipe_pipeline rasterpipe_io
  PRIVATE TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json rasterpipe_animation rasterpipe_oiio_loader rasterpipe_image rasterpipe_warnings)
