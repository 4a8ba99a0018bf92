# The allocator of fenyx's own executables. glslang and SPIRV-Tools make millions of small
# allocations a batch (a third of a material's instructions were glibc's malloc and free), and with
# glibc's single heap that the CLI reserves for huge pages (cli/main.cpp) two threads wait on its
# lock. tcmalloc (Debian libgoogle-perftools-dev, its minimal library: no heap profiler) gives each
# thread a cache over one page heap: a material costs about 20% less CPU in process, and a batch's
# threads scale (bench/README.md, "A third off a material"). Only executables link it; the libraries an
# engine embeds use the engine's allocator. The sanitizers bring their own.
if(FENYX_TCMALLOC AND NOT FENYX_SANITIZE)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(TCMALLOC REQUIRED IMPORTED_TARGET libtcmalloc_minimal)
endif()

function(fenyx_link_allocator target)
  if(TARGET PkgConfig::TCMALLOC)
    target_link_libraries(${target} PRIVATE PkgConfig::TCMALLOC)
    target_compile_definitions(${target} PRIVATE FENYX_TCMALLOC=1)
  endif()
endfunction()
