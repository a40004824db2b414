# Warnings and sanitizers for StampForge's own targets (never for third-party code).
function(stampforge_target_defaults target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow=local)
  if(STAMPFORGE_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
    # Instrumented inlining makes GCC 12 see "maybe uninitialized" values inside
    # OpenMesh's and the standard library's headers; the Release build has none.
    target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized)
  endif()
endfunction()
