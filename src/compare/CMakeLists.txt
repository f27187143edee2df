# rasterpipe_compare: golden-image comparison (rasterpipe compare, tools/update-golden).
add_library(rasterpipe_compare STATIC
  thresholds.cpp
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
target_include_directories(rasterpipe_compare PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../../include)
# OpenImageIO's ImageBuf appears in the public headers; the atomic writer and InputError too.
# nlohmann_json is public because `rasterpipe compare --dir --json` (src/cli) builds on it.
target_link_libraries(rasterpipe_compare
  PUBLIC OpenImageIO::OpenImageIO rasterpipe_io nlohmann_json::nlohmann_json
  PRIVATE rasterpipe_warnings)
