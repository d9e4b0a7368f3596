# One INTERFACE target carries the warning flags; every chanfrac target links it PRIVATE.
add_library(chanfrac_warnings INTERFACE)
target_compile_options(chanfrac_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Wnon-virtual-dtor
  -Wold-style-cast -Wcast-align -Woverloaded-virtual -Wnull-dereference -Wdouble-promotion
  -Wformat=2 -Wimplicit-fallthrough)
if(CHANFRAC_WERROR)
  target_compile_options(chanfrac_warnings INTERFACE -Werror)
endif()

add_library(chanfrac_options INTERFACE)
if(CHANFRAC_SANITIZE)
  target_compile_options(chanfrac_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(chanfrac_options INTERFACE -fsanitize=address,undefined)
endif()
if(CHANFRAC_FUZZ)
  # libFuzzer coverage instrumentation for every library; tests/fuzz links the fuzzer's main.
  target_compile_options(chanfrac_options INTERFACE -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  target_link_options(chanfrac_options INTERFACE -fsanitize=address,undefined)
endif()
if(CHANFRAC_NATIVE)
  target_compile_options(chanfrac_options INTERFACE -march=native)
endif()
