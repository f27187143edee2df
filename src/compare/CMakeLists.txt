# The verdict rule, without OpenImageIO: the `rasterpipe` executable checks compare's
# thresholds while parsing its command line, before it loads the OpenImageIO module.
add_library(rasterpipe_thresholds STATIC thresholds.cpp)
target_include_directories(rasterpipe_thresholds PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(rasterpipe_thresholds PUBLIC rasterpipe_io PRIVATE rasterpipe_warnings)

# rasterpipe_compare: golden-image comparison (rasterpipe compare, tools/update-golden). It
# runs inside the OpenImageIO module (src/oiio), hence position-independent code.
add_library(rasterpipe_compare STATIC
  compare_request.cpp
  image_comparison.cpp
  ssim.cpp
  display_image.cpp
  difference_picture.cpp
  side_by_side.cpp
  image_output.cpp
  base64.cpp
  summary.cpp
  folder_comparison.cpp
  html_report.cpp)
target_include_directories(rasterpipe_compare PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
# OpenImageIO's ImageBuf appears in the public headers; the atomic writer and InputError too.
# nlohmann_json is public because the JSON output (summary.hpp) is tested by parsing it.
target_link_libraries(rasterpipe_compare
  PUBLIC OpenImageIO::OpenImageIO rasterpipe_thresholds rasterpipe_io nlohmann_json::nlohmann_json
  PRIVATE rasterpipe_warnings)
set_target_properties(rasterpipe_thresholds rasterpipe_compare PROPERTIES POSITION_INDEPENDENT_CODE ON)
