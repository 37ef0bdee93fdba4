# The installed SDK: the plugin headers (verbatim), the SudoDEM::core target and the CMake
# package that out-of-tree plugins find with find_package(SudoDEM):
#   <prefix>/include/sudodem/*.hpp
#   <prefix>/lib/cmake/SudoDEM/{SudoDEMConfig,SudoDEMConfigVersion,SudoDEMTargets,SudoDEMPlugin}.cmake
include(CMakePackageConfigHelpers)

set(SUDODEM_PACKAGE_INSTALL_DIR lib/cmake/SudoDEM)

install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/sudodem DESTINATION include)

install(EXPORT SudoDEMTargets NAMESPACE SudoDEM:: FILE SudoDEMTargets.cmake
  DESTINATION ${SUDODEM_PACKAGE_INSTALL_DIR})

# What a plugin must share with the kernel, recorded in SudoDEMConfig.cmake: the compiler
# family and major version and the Eigen version enter the build key the loader checks.
string(REGEX MATCH "^[0-9]+" SUDODEM_CXX_COMPILER_MAJOR "${CMAKE_CXX_COMPILER_VERSION}")
set(SUDODEM_CXX_COMPILER_ID ${CMAKE_CXX_COMPILER_ID})
set(SUDODEM_EIGEN3_VERSION ${Eigen3_VERSION})

configure_package_config_file(${CMAKE_CURRENT_SOURCE_DIR}/cmake/SudoDEMConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/SudoDEMConfig.cmake
  INSTALL_DESTINATION ${SUDODEM_PACKAGE_INSTALL_DIR}
  PATH_VARS SUDODEM_PLUGIN_INSTALL_DIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/SudoDEMConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES
  ${CMAKE_CURRENT_BINARY_DIR}/SudoDEMConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/SudoDEMConfigVersion.cmake
  ${CMAKE_CURRENT_SOURCE_DIR}/cmake/SudoDEMPlugin.cmake
  ${CMAKE_CURRENT_SOURCE_DIR}/cmake/SudoDEMConformance.cmake
  DESTINATION ${SUDODEM_PACKAGE_INSTALL_DIR})

# The conformance tests plugins get for free (needs GoogleTest, as the test suite does).
if(SUDODEM_BUILD_TESTS)
  add_subdirectory(testing)
endif()
