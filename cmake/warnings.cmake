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
if(CHANFRAC_ARCH)
  if(NOT CHANFRAC_ARCH MATCHES "^x86-64(-v[234])?$")
    message(FATAL_ERROR "CHANFRAC_ARCH = '${CHANFRAC_ARCH}': use x86-64, x86-64-v2, x86-64-v3 or x86-64-v4")
  endif()
  # No fused multiply-adds by contraction: the build then rounds exactly as the generic one (same tables,
  # same bench states; docs/performance.md).
  target_compile_options(chanfrac_options INTERFACE -march=${CHANFRAC_ARCH} -ffp-contract=off)
endif()
if(CHANFRAC_NATIVE)
  target_compile_options(chanfrac_options INTERFACE -march=native)
endif()
