# rasterpipe_drop_missing_include_directories(TARGET): removes from an imported target's
# interface include directories those that do not exist.
#
# Why: Debian 12's OpenImageIO config names /usr/include/opencv4 among its include directories,
# which exists only when libopencv-dev is installed (neither rasterpipe nor a program built
# against it needs it), and CMake refuses an imported target with a missing include directory.
# Used by the build (CMakeLists.txt) and by the installed package config (its `compare`
# component), so it is installed beside rasterpipeConfig.cmake.
# Does not: touch a target that is not imported, or any other property.
include_guard(GLOBAL)

function(rasterpipe_drop_missing_include_directories target)
  foreach(property INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
    get_target_property(directories ${target} ${property})
    if(directories)
      set(existing "")
      foreach(directory IN LISTS directories)
        if(EXISTS "${directory}")
          list(APPEND existing "${directory}")
        endif()
      endforeach()
      set_target_properties(${target} PROPERTIES ${property} "${existing}")
    endif()
  endforeach()
endfunction()
