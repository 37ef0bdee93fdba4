# Warnings every target of the project shares; CI turns them into errors.
add_library(sudodem_warnings INTERFACE)
target_compile_options(sudodem_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wcast-align -Woverloaded-virtual
  -Wnull-dereference -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough)
if(SUDODEM_WERROR)
  target_compile_options(sudodem_warnings INTERFACE -Werror)
endif()
if(SUDODEM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
