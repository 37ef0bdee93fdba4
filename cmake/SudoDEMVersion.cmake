# The VCS id stamped into the kernel and every plugin manifest.
find_package(Git QUIET)
set(SUDODEM_VCS_ID "unknown")
if(GIT_FOUND AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/.git)
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty --abbrev=12
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
    OUTPUT_VARIABLE _vcs OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE _rc)
  if(_rc EQUAL 0 AND _vcs)
    set(SUDODEM_VCS_ID "${_vcs}")
  endif()
endif()
