# One folder = one plugin = one shared library.
foreach(plugin dem-basic collider-sap recorder generators superquadric triaxial)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${plugin}/CMakeLists.txt)
    add_subdirectory(${plugin})
  endif()
endforeach()
